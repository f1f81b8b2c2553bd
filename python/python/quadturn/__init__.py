"""quadturn: the neuromechanical model of mouse walking and turning, from Python.

A planar rigid body (x, y, yaw) on four limbs, each a stance/swing state machine switched by
load, extension and loss-of-balance feedback, with the paper's three turning strategies (body
bending, lateral force, lateral shift) and the axial-shift stride control. This package is a
thin front door over the Rust model: the same parameter table, validation, protocol, sweeps
and numbers as the ``quadturn`` command line, bit for bit.

Units are the paper's CGS: cm, g, s, dyn (g cm/s^2), rad. Positive bending, lateral force and
lateral shift turn left; positive curvature is a left turn.

    >>> import quadturn
    >>> r = quadturn.run(propulsion=330, lateral_force=100, axial_shift=1)
    >>> r["stable"], round(r["curvature"], 4)
    (True, 0.0685)

- ``parameters()``: the parameter table (name, symbol, unit, default, range, meaning).
- ``run(...)``: one run of the paper's protocol, as ``quadturn run --json`` plus the footfalls.
- ``sweep(...)``: the protocol on every cell of a grid, as numpy columns of the CLI's CSV.
- ``Simulation``: the model stepping under a controller written in Python.

Parameters are named as in Python (``lateral_force``); the CLI's names (``lateral-force``)
are accepted too, e.g. ``run(**{"lateral-force": 100, "propulsion": 330})``. Bad input raises
``ValueError`` naming the parameter, the value as given and the valid range.

Sweeps run on every core. ``RAYON_NUM_THREADS`` (read once, at the first sweep of the
process) caps the number of threads, e.g. ``RAYON_NUM_THREADS=1`` on a shared machine.
"""

from __future__ import annotations

from typing import Any, Dict, Iterator, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _quadturn
from ._quadturn import (
    CONTROL_PERIOD,
    FIGURE_AXIAL_SHIFTS,
    FIGURE_PROPULSION,
    FIGURE_SPEED_BIN,
    MAX_PUSH,
    Simulation,
)

__all__ = [
    "CONTROL_PERIOD",
    "FIGURE_AXIAL_SHIFTS",
    "FIGURE_PROPULSION",
    "FIGURE_SPEED_BIN",
    "MAX_PUSH",
    "Simulation",
    "SweepResult",
    "parameters",
    "run",
    "strategies",
    "sweep",
]

__version__ = "0.1.0"

Number = Union[float, int]
#: A grid axis: ``(a, b, n)`` is n values from a to b inclusive (n from 1 to 1000), one number
#: is that value alone, and the CLI's text ``"a:b:n"`` is accepted too.
Grid = Union[Tuple[Number, Number, int], Number, str]


def parameters() -> List[Dict[str, Any]]:
    """The parameter table, one dict per parameter.

    Keys: ``name`` (Python's spelling, e.g. ``lateral_force``), ``cli_name``
    (``lateral-force``), ``symbol`` (the paper's, e.g. ``F_lat``), ``unit``, ``default``,
    ``range`` (text such as ``[-500, 500] dyn``; ``(`` and ``)`` exclude the bound),
    ``meaning``, ``min``, ``max``, ``min_exclusive``, ``max_exclusive``, ``step`` (a suggested
    slider step) and ``group`` (``controls``, ``body`` (Table 1 of the paper) or ``numerics``).
    ``pandas.DataFrame(quadturn.parameters())`` shows it as a table.
    """
    return _quadturn.parameters()


def strategies() -> List[Dict[str, Any]]:
    """The paper's three turning strategies, in its order: bending, lateral_force, lateral_shift.

    Keys: ``name``, ``cli_name``, ``title`` (e.g. "Body bending"), ``unit`` (rad, dyn, cm) and
    ``max``: the maximum magnitude of the paper's pair sweeps (2 rad, 500 dyn, 0.99 cm; lateral
    shift stops short of the 1 cm half width), so ``intensity=(0, s["max"], n)`` spans it.
    """
    return _quadturn.strategies()


def run(
    propulsion: Number,
    bending: Optional[Number] = None,
    lateral_force: Optional[Number] = None,
    lateral_shift: Optional[Number] = None,
    axial_shift: Optional[Number] = None,
    duration: Optional[Number] = None,
    **options: Any,
) -> Dict[str, Any]:
    """One run of the paper's protocol: steady straight walking at ``propulsion``, the turning
    asymmetry ramped in over several strides, a settling phase, then the measurement.

    Args:
        propulsion: propulsion force F0 of each stance limb (dyn), [10, 2000]; sets the speed
            (about 0.03 cm/s per dyn).
        bending: body bending delta (rad), [-2, 2]; default 0.
        lateral_force: lateral force F_lat on each stance forelimb (dyn), [-500, 500]; default 0.
        lateral_shift: lateral shift s of touchdown (cm), (-1, 1), |s| below the half width h;
            default 0.
        axial_shift: posterior shift a of every touchdown (cm), [0, 2]; default 0.
        duration: total simulated time (s), (0, 100000]; default: the protocol's, long enough
            for 26 strides at this speed (warm-up, ramp, settle, measure: 8, 6, 4, 8).
        **options: the body of Table 1 (``length``, ``height``, ``half_width``,
            ``max_displacement``, ``mass``, ``friction``, ``gravity``), the step ``dt`` (s),
            and the readings ``displacement_reference`` (touchdown | nominal_target),
            ``bending_frame`` (segment | body), ``bending_com`` (mass_centre | apex). See
            ``parameters()`` for units and ranges. None means the default.

    Returns:
        A dict with the fields of ``quadturn run --json``: ``stable``, ``failure`` (text) and
        ``failure_detail`` / ``failure_stage``, ``speed`` (cm/s, measured window),
        ``straight_speed`` (cm/s, end of warm-up), ``curvature`` (1/cm, Menger curvature of
        consecutive LF touchdowns, RF for right turns), ``curvature_spread`` (1/cm),
        ``stride_frequency`` (Hz), ``duty_factors`` (LF, RF, LH, RH), ``duty_ratio_fore`` and
        ``duty_ratio_hind`` (inner over outer), ``strides_measured``, ``duration`` (s),
        ``protocol`` (phase lengths, s), ``params`` (every parameter used), and any field the
        model adds later; plus ``steady_curvature`` (the curvature if the run is stable and
        steady, else None: the model's verdict) and ``footfalls``: every touchdown and liftoff,
        in time order, each a dict of ``limb`` (LF, RF, LH, RH), ``kind`` (touchdown,
        liftoff_unloaded, liftoff_extended), ``t`` (s), ``paw`` and ``com`` ((x, y) world
        positions, cm) and ``path`` (distance the COM has travelled, cm). Measured values are
        None when the run fell or measured too few strides. A fall is a result
        (``stable`` False), not an error.

    Raises:
        ValueError: a parameter out of its range, not a number, or unknown.
    """
    values: Dict[str, Any] = {
        "propulsion": propulsion,
        "bending": bending,
        "lateral_force": lateral_force,
        "lateral_shift": lateral_shift,
        "axial_shift": axial_shift,
    }
    values.update(options)
    return _quadturn.run(values, duration)


class SweepResult:
    """The cells of a sweep as columns: exactly the CLI's CSV columns (``quadturn sweep``),
    one numpy array each, in the CLI's order, plus ``steady_curvature``.

    Columns: ``cell`` (index in the sweep's order), ``propulsion`` (dyn), ``bending`` (rad),
    ``lateral_force`` (dyn), ``lateral_shift`` (cm), ``axial_shift`` (cm), ``intensity`` (the
    strategy's unit; t for pairs), ``s`` (pairs), ``stable``, ``failure``, ``failure_time``
    (s), ``speed`` (cm/s), ``straight_speed`` (cm/s), ``curvature`` (1/cm),
    ``curvature_spread`` (1/cm), ``stride_frequency`` (Hz), ``duty_LF`` ... ``duty_RH``,
    ``duty_ratio_fore``, ``duty_ratio_hind``; and any column the CLI's CSV gains later. A
    column of true/false is bool; one of numbers is float64 with NaN where the CSV is empty
    (``cell`` too; a column that is empty in every cell, such as ``failure`` when no cell
    fell, is all NaN, as pandas reads the CSV); one of text (``failure``) holds str, None
    where empty. ``steady_curvature`` (1/cm) is the curvature of a stable, steady turn
    (stride-to-stride spread at most 0.2 |k| + 0.005 /cm), NaN otherwise: the model's verdict,
    computed in Rust.

    ``result["curvature"]`` is a column, ``result.columns`` their names, ``len(result)`` the
    number of cells; ``dict(result)`` and ``to_pandas()`` convert it; ``to_csv()`` gives the
    CLI's file, byte for byte.
    """

    def __init__(self, label: str, columns: Dict[str, np.ndarray], csv: str) -> None:
        self.label: str = label
        """The sweep's kind as the CLI names it: a strategy, ``a+b`` (pair), ``a-vs-b`` (opposed)."""
        self._columns = columns
        self._csv = csv

    @property
    def columns(self) -> List[str]:
        """Column names, in order."""
        return list(self._columns)

    def keys(self) -> List[str]:
        return self.columns

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self._columns[name]
        except KeyError:
            raise KeyError(f"no column {name!r}: the columns are {', '.join(self._columns)}") from None

    def __contains__(self, name: object) -> bool:
        return name in self._columns

    def __iter__(self) -> Iterator[str]:
        return iter(self._columns)

    def __len__(self) -> int:
        return len(self._columns["cell"]) if "cell" in self._columns else 0

    def __repr__(self) -> str:
        stable = int(np.sum(self._columns["stable"])) if "stable" in self._columns else 0
        return f"SweepResult({self.label}: {len(self)} cells, {stable} stable; columns {', '.join(self._columns)})"

    def to_dict(self) -> Dict[str, np.ndarray]:
        """The columns as a dict of numpy arrays (the arrays themselves, not copies)."""
        return dict(self._columns)

    def to_pandas(self) -> Any:
        """The columns as a pandas DataFrame, one row per cell (needs pandas)."""
        try:
            import pandas
        except ImportError as e:
            raise ImportError("SweepResult.to_pandas() needs pandas: pip install pandas") from e
        return pandas.DataFrame(self._columns)

    def to_csv(self, path: Optional[str] = None) -> str:
        """The CLI's CSV text for these cells (``quadturn sweep --out FILE.csv`` writes the same
        bytes): the identity line (``# quadturn-sweep ... shard=K/N ...``, so shards merge with
        ``quadturn merge``), the header, one row per cell, without ``steady_curvature``; written
        to ``path`` too if given. ``pandas.read_csv(path, comment="#")`` reads it."""
        if path is not None:
            with open(path, "w", encoding="utf-8", newline="") as f:
                f.write(self._csv)
        return self._csv


def sweep(
    strategy: Optional[str] = None,
    pair: Optional[Union[str, Sequence[str]]] = None,
    opposed: Optional[Union[str, Sequence[str]]] = None,
    *,
    propulsion: Grid,
    intensity: Optional[Grid] = None,
    t: Optional[Grid] = None,
    s: Optional[Grid] = None,
    axial_shift: Union[Number, Sequence[Number]],
    shard: Optional[Union[Tuple[int, int], str]] = None,
    **options: Any,
) -> SweepResult:
    """Run the paper's protocol on every cell of a grid, on every core (the GIL is released;
    ``RAYON_NUM_THREADS`` caps the threads). Cells that share propulsion and axial shift share
    their warm-up, which is identical for them, so each cell equals its own ``run`` bit for bit.

    Give one of:
        strategy: one strategy, ``"bending"``, ``"lateral_force"`` or ``"lateral_shift"``,
            swept over ``intensity`` in its unit (rad, dyn, cm).
        pair: two strategies (``"bending+lateral_force"`` or ``("bending", "lateral_force")``),
            the first at t s Max1 and the second at t (1 - s) Max2 (the paper's Fig. 9; maxima
            in ``strategies()``), over ``t`` and ``s``.
        opposed: two strategies against each other: the first at +t s Max1 (left), the second
            at -t (1 - s) Max2 (right), over ``t`` and ``s``.

    Args:
        propulsion: the propulsion values (dyn), e.g. ``(34, 1350, 40)``: 40 values from 34 to
            1350 inclusive.
        intensity: the strategy's values, e.g. ``(0, 500, 40)`` (strategy sweeps).
        t, s: the values of t and s in [0, 1] (pair and opposed sweeps).
        axial_shift: one axial shift (cm) or several, e.g. ``[0.4, 1]``.
        shard: ``(k, n)`` or ``"k/n"``: only every n-th cell from the k-th (1-based), as the
            CLI's ``--shard``.
        **options: body, ``dt`` and readings, as for ``run``.

    Returns:
        A ``SweepResult``: the CLI's CSV columns as numpy arrays, cells in the sweep's order
        (axial shift, propulsion, s, intensity innermost), plus ``steady_curvature``.

    Raises:
        ValueError: bad grid or parameter, naming it, the value as given and the valid range.
    """
    label, columns, csv = _quadturn.run_sweep(
        strategy=strategy,
        pair=pair,
        opposed=opposed,
        propulsion=propulsion,
        intensity=intensity,
        t=t,
        s=s,
        axial_shift=axial_shift,
        shard=shard,
        options=options,
    )
    return SweepResult(label, columns, csv)
