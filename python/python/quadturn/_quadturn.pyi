"""Type stubs of quadturn's native core (python/src/*.rs). Use it through the `quadturn` package.

Units are CGS: cm, g, s, dyn, rad.
"""

from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, final

import numpy as np

__all__ = [
    "Simulation",
    "merge_files",
    "run_sweep",
    "write_file",
    "cli",
    "parameters",
    "strategies",
    "run",
    "MAX_PUSH",
    "CONTROL_PERIOD",
    "FIGURE_PROPULSION",
    "FIGURE_AXIAL_SHIFTS",
    "FIGURE_SPEED_BIN",
]

#: Largest push impulse magnitude (g cm/s): 40 cm/s of velocity change for the default 25 g body.
MAX_PUSH: float
#: Interval (s) at which the protocol of ``run`` updates its ramped controls.
CONTROL_PERIOD: float
#: Propulsion range of the regenerated figures' heatmaps (dyn): about 1 to 40 cm/s.
FIGURE_PROPULSION: Tuple[float, float]
#: Axial shifts of Figs. 6 and 8 (cm).
FIGURE_AXIAL_SHIFTS: List[float]
#: Width of the speed bins of Figs. 6, 8 and 9 (cm/s).
FIGURE_SPEED_BIN: float

def parameters() -> List[Dict[str, Any]]: ...
def strategies() -> List[Dict[str, Any]]: ...
def run(values: Optional[Mapping[str, Any]] = None, duration: Optional[Any] = None, footfalls: bool = True) -> Dict[str, Any]:
    """One run of the protocol: ``values`` are parameters, readings and the phases in strides
    (``settle_strides`` ...) by name."""
def merge_files(files: Sequence[Tuple[str, str]], json: bool) -> Tuple[str, Dict[str, np.ndarray], str, str, Dict[str, float]]:
    """Shards as (name, text) merged with the CLI's checks: label, columns, CSV, merged file,
    the phases in strides (warmup, ramp, settle, measure)."""
def write_file(path: str, text: str) -> None:
    """Write a file as the CLI does: whole or not at all, links followed, streams in place."""
def cli(argv: Sequence[str]) -> int:
    """The ``quadturn`` command line with these arguments: its exit code."""
def run_sweep(
    *,
    strategy: Any = None,
    pair: Any = None,
    opposed: Any = None,
    propulsion: Any = None,
    intensity: Any = None,
    t: Any = None,
    s: Any = None,
    axial_shift: Any = None,
    shard: Any = None,
    options: Optional[Mapping[str, Any]] = None,
) -> Tuple[str, Dict[str, np.ndarray], str, Dict[str, float]]:
    """A sweep: label, columns, CSV, the phases in strides (``options`` may set them as
    ``settle_strides`` ...)."""

@final
class Simulation:
    """The model stepping under your control (world frame; cm, g, s, dyn, rad).

    ``Simulation(*, warm_up=False, **parameters)``: parameters by name as in
    ``quadturn.parameters()`` (either spelling) and the readings; defaults from the table.
    ``warm_up=True`` first walks straight through the protocol's warm-up (8 strides), then
    applies the turning controls given.
    """

    def __new__(cls, *, warm_up: bool = False, **parameters: Any) -> Simulation: ...
    def advance(self, seconds: float) -> None:
        """Advance by ``seconds`` of simulated time (s, 0 to 100000); stops at a fall."""
    def step(self) -> None:
        """Advance by one integration step of ``dt`` seconds."""
    def set_control(self, name: str, value: float) -> None:
        """Set one control at once (propulsion dyn, bending rad, lateral_force dyn,
        lateral_shift cm, axial_shift cm)."""
    def set_controls(self, **controls: float) -> None:
        """Set several controls at once, together; the others keep their values."""
    def push(self, jx: float, jy: float) -> None:
        """A horizontal impulse (g cm/s, world frame): the COM velocity jumps by (jx, jy) / m;
        its magnitude is at most MAX_PUSH."""
    @property
    def time(self) -> float:
        """Simulated time (s)."""
    @property
    def dt(self) -> float:
        """Integration step (s)."""
    @property
    def controls(self) -> Dict[str, float]:
        """The controls in force: propulsion (dyn), bending (rad), lateral_force (dyn),
        lateral_shift (cm), axial_shift (cm)."""
    @property
    def params(self) -> Dict[str, Any]:
        """Every parameter in force: body, controls, variant, numerics."""
    @property
    def state(self) -> Dict[str, float]:
        """t (s), x, y (COM, cm), yaw (rad), vx, vy (cm/s), omega (rad/s), path (cm)."""
    @property
    def phases(self) -> Dict[str, str]:
        """Each limb's phase ("stance" or "swing") by limb: LF, RF, LH, RH."""
    def snapshot(self) -> Dict[str, Any]:
        """The full state for drawing or inspection (paws, loads, forces, support polygon...)."""
    def footfalls(self, start: int = 0) -> Dict[str, np.ndarray]:
        """The footfall record from event number ``start`` on, as numpy columns: limb, kind, t,
        paw_x, paw_y, com_x, com_y, path."""
    @property
    def failure(self) -> Optional[Dict[str, Any]]:
        """None while standing; after a fall: time (s), reason, stance_limbs, text."""
    def copy(self) -> "Simulation":
        """An independent copy at this instant."""
    def __copy__(self) -> "Simulation": ...
    def __deepcopy__(self, memo: Any) -> "Simulation": ...
