"""The ``quadturn`` command of the wheel: the same command line as the native binary
(``quadturn --help``), run by the package's native module."""

import signal
import sys
from typing import List, Optional

from . import _quadturn


def main(argv: Optional[List[str]] = None) -> None:
    """Run ``quadturn ARGS`` and exit with its code. Ctrl-C ends it at once, as it ends the native
    binary (Python's own handler would wait for the work to return)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    sys.exit(_quadturn.cli(sys.argv[1:] if argv is None else argv))
