"""Shared fixtures: the CLI binary the Python results are compared with, bit for bit."""

import os
import pathlib
import subprocess
import threading
import time

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


def cli_path():
    """target/release/quadturn, or $QUADTURN_CLI."""
    path = pathlib.Path(os.environ.get("QUADTURN_CLI", REPO / "target" / "release" / "quadturn"))
    if not path.is_file():
        pytest.fail(f"the CLI {path} is missing: build it with `cargo build --release --bins` (or set QUADTURN_CLI)")
    return path


@pytest.fixture(scope="session")
def cli():
    """Run `quadturn ARGS...` (target/release/quadturn, or $QUADTURN_CLI); return its stdout."""
    path = cli_path()

    def call(*args):
        out = subprocess.run([str(path), *map(str, args)], capture_output=True, text=True)
        assert out.returncode == 0, f"quadturn {' '.join(map(str, args))} exited {out.returncode}: {out.stderr}"
        return out.stdout

    return call


@pytest.fixture(scope="session")
def cli_refusal():
    """Run `quadturn ARGS...` that must refuse its input (exit code 2, one line on stderr);
    return that line without the `quadturn: ` prefix."""
    path = cli_path()

    def call(*args):
        out = subprocess.run([str(path), *map(str, args)], capture_output=True, text=True)
        assert out.returncode == 2 and out.stdout == "", f"quadturn {' '.join(map(str, args))} exited {out.returncode}: {out.stderr}"
        lines = out.stderr.splitlines()
        assert len(lines) == 1 and lines[0].startswith("quadturn: "), out.stderr
        return lines[0][len("quadturn: ") :]

    return call


@pytest.fixture
def ticks_while():
    """Run `work()` in another thread; (ticks, seconds): how often this thread got a 1-ms turn
    meanwhile, and how long it took. A call that held the GIL would leave it no turn."""

    def call(work):
        thread = threading.Thread(target=work)
        start = time.perf_counter()
        thread.start()
        ticks = 0
        while thread.is_alive():
            ticks += 1
            time.sleep(0.001)
        thread.join()
        return ticks, time.perf_counter() - start

    return call
