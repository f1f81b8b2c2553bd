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

``run`` and ``sweep`` take the protocol's phase lengths in strides, as the CLI's
``--warmup-strides`` ... do: ``warmup_strides``, ``ramp_strides``, ``settle_strides`` and
``measure_strides`` (default 8, 6, 4 and 8). ``settle_strides=40``, ten times the settle with
the ramp unchanged, checks a cell the way the figures confirm a maximum.

Sweeps run on every core. ``RAYON_NUM_THREADS`` (read at each sweep) caps the number of
threads, e.g. ``RAYON_NUM_THREADS=1`` on a shared machine. Each sweep has a thread pool of its
own, so a process forked after one (``multiprocessing`` with the fork start method, Linux's
default up to Python 3.13) sweeps too; the ``spawn`` start method is safe everywhere and what
the examples use. ``run``, ``sweep`` and long ``Simulation.advance`` calls stop at Ctrl-C
(``KeyboardInterrupt``, within a second).
"""

from __future__ import annotations

import os
from typing import Any, Dict, Iterable, List, Optional, Protocol, Sequence, Tuple, Union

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
    "merge",
    "parameters",
    "run",
    "stances",
    "strategies",
    "sweep",
]

__version__ = "0.1.0"

Number = Union[float, int]
#: A grid axis: a tuple ``(a, b, n)`` is n values from a to b inclusive (n from 2 to 1000, or 1
#: when a = b); a list or array is its values as given (``[10, 50, 100]``, 1 to 1000 of them);
#: one number is that value alone; the CLI's text ``"a:b:n"`` or ``"a,b,c"`` is accepted too.
Grid = Union[Tuple[Number, Number, int], Sequence[Number], "np.ndarray[Any, Any]", Number, str]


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
    footfalls: bool = True,
    *,
    warmup_strides: Optional[Number] = None,
    ramp_strides: Optional[Number] = None,
    settle_strides: Optional[Number] = None,
    measure_strides: Optional[Number] = None,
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
            for 26 strides at this speed (warm-up, ramp, settle, measure: 8, 6, 4, 8). Given,
            it scales every phase by the same factor.
        footfalls: return the footfall record (as numpy columns, a few dozen bytes an event);
            False leaves it out (``None``).
        warmup_strides, ramp_strides, settle_strides, measure_strides: the protocol's phases
            in strides of the straight walk, as the CLI's ``--warmup-strides`` ...: straight
            walking with the axial shift on (default 8), the turning asymmetry ramped in (6),
            full asymmetry not yet measured (4), and measured (8). Each in [0, 10000] strides,
            the measured one in [3, 10000]; fractions allowed; None means the default.
            ``settle_strides=40`` is the figures' confirmation: ten times the settle, the ramp
            (and so its rate) unchanged. ``protocol`` in the result gives the phases in s.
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
        ``protocol`` (phase lengths, s: warmup, ramp, settle, measure; the strides above times
        the straight walk's stride period), ``params`` (every parameter used), and any field the
        model adds later; plus ``steady_curvature`` (the curvature if the run is stable and
        steady, else None: the model's verdict) and ``footfalls``: every touchdown and liftoff,
        in time order, as a dict of numpy columns of one row per event: ``limb`` (LF, RF, LH,
        RH), ``kind`` (touchdown, liftoff_unloaded, liftoff_extended), ``t`` (s), ``paw_x``,
        ``paw_y``, ``com_x``, ``com_y`` (world positions, cm) and ``path`` (distance the COM has
        travelled, cm); ``pandas.DataFrame(r["footfalls"])`` is the table and
        ``stances(r["footfalls"])`` the footfall diagram's bars. Measured values are None when
        the run fell or measured too few strides. A fall is a result (``stable`` False), not
        an error.

    Raises:
        ValueError: a parameter out of its range, not a number, or unknown.
        KeyboardInterrupt: Ctrl-C, within a second; nothing is returned.
    """
    values: Dict[str, Any] = {
        "propulsion": propulsion,
        "bending": bending,
        "lateral_force": lateral_force,
        "lateral_shift": lateral_shift,
        "axial_shift": axial_shift,
        "warmup_strides": warmup_strides,
        "ramp_strides": ramp_strides,
        "settle_strides": settle_strides,
        "measure_strides": measure_strides,
    }
    values.update(options)
    if not isinstance(footfalls, bool):
        raise ValueError(f"invalid footfalls = {footfalls!r}: valid range is True or False")
    return _quadturn.run(values, duration, footfalls)


def stances(footfalls: Dict[str, np.ndarray]) -> Dict[str, np.ndarray]:
    """The stance phases of a footfall record (``run(...)["footfalls"]`` or
    ``Simulation.footfalls()``), the bars of a footfall diagram: a dict of numpy columns, one row
    per stance in order of touchdown: ``limb``, ``touchdown`` and ``liftoff`` (s; NaN for a
    stance still on at the record's end) and ``liftoff_kind`` (liftoff_unloaded,
    liftoff_extended, or None)."""
    limb, kind, t = footfalls["limb"], footfalls["kind"], footfalls["t"]
    rows: List[Tuple[str, float, float, Optional[str]]] = []
    open_at: Dict[str, int] = {}
    for i in range(len(t)):
        name = limb[i]
        if kind[i] == "touchdown":
            open_at[name] = len(rows)
            rows.append((name, float(t[i]), float("nan"), None))
        elif name in open_at:
            j = open_at.pop(name)
            rows[j] = (rows[j][0], rows[j][1], float(t[i]), kind[i])
    return {
        "limb": np.array([r[0] for r in rows], dtype=object),
        "touchdown": np.array([r[1] for r in rows], dtype=np.float64),
        "liftoff": np.array([r[2] for r in rows], dtype=np.float64),
        "liftoff_kind": np.array([r[3] for r in rows], dtype=object),
    }


class SweepResult(Dict[str, np.ndarray]):
    """The cells of a sweep as columns: a dict (so a ``collections.abc.Mapping``) of numpy
    arrays, exactly the CLI's CSV columns (``quadturn sweep``) in the CLI's order, plus
    ``steady_curvature``. ``pandas.DataFrame(result)`` (or polars') is the table, one row per
    cell, and ``np.asarray(result)`` a structured array of the rows.

    Columns: ``cell`` (index in the sweep's order), ``propulsion`` (dyn), ``bending`` (rad),
    ``lateral_force`` (dyn), ``lateral_shift`` (cm), ``axial_shift`` (cm), ``intensity`` (the
    strategy's unit; t for pairs), ``s`` (pairs), ``stable``, ``failure``, ``failure_time``
    (s), ``speed`` (cm/s), ``straight_speed`` (cm/s), ``curvature`` (1/cm),
    ``curvature_spread`` (1/cm), ``stride_frequency`` (Hz), ``duty_LF`` ... ``duty_RH``,
    ``duty_ratio_fore``, ``duty_ratio_hind``, ``stride_frequency_LF`` ... ``_RH`` (Hz),
    ``strides_LF`` ... ``_RH``, ``gait_locked``, ``straight_curvature``, ``straight_baseline``,
    ``steady``; and any column the CLI's CSV gains later. Each has the schema's type: whole
    numbers (``cell``, ``strides_*``) int64, true/false bool, names (``failure``) str with None
    where empty, the other numbers float64 with NaN where the CSV is empty.
    ``steady_curvature`` (1/cm) is the curvature of a stable, steady turn (stride-to-stride
    spread at most 0.2 |k| + 0.005 /cm), NaN otherwise: the model's verdict, computed in Rust.

    ``len(result)`` is the number of columns, as for any mapping; ``result.n_cells`` the number
    of cells; ``result.strides`` the protocol's phases the cells ran with. ``to_csv()`` gives
    the CLI's file, byte for byte, and ``merge`` puts shards back together.
    """

    label: str
    """The sweep's kind as the CLI names it: a strategy, ``a+b`` (pair), ``a-vs-b`` (opposed)."""

    strides: Dict[str, float]
    """The protocol's phases in strides every cell ran with: ``warmup``, ``ramp``, ``settle``,
    ``measure`` (``sweep(settle_strides=...)`` and the like; default 8, 6, 4, 8). The CSV's
    identity line records them too (``strides=8,6,40,8``) when they are not the default, so that
    only shards of the same protocol merge."""

    def __init__(self, label: str, columns: Dict[str, np.ndarray], csv: str, strides: Dict[str, float]) -> None:
        super().__init__(columns)
        self.label = label
        self.strides = dict(strides)
        self._csv = csv

    def __missing__(self, name: str) -> np.ndarray:
        raise KeyError(f"no column {name!r}: the columns are {', '.join(self)}")

    @property
    def columns(self) -> List[str]:
        """Column names, in order."""
        return list(self)

    @property
    def n_cells(self) -> int:
        """The number of cells (rows)."""
        return len(dict.get(self, "cell", ()))

    def __repr__(self) -> str:
        stable = int(np.sum(dict.get(self, "stable", 0)))
        return f"SweepResult({self.label}: {self.n_cells} cells, {stable} stable; columns {', '.join(self)})"

    def __array__(self, dtype: Any = None, copy: Any = None) -> np.ndarray:
        rows = np.empty(self.n_cells, dtype=[(name, column.dtype) for name, column in self.items()])
        for name, column in self.items():
            rows[name] = column
        return rows if dtype is None else rows.astype(dtype)

    def to_dict(self) -> Dict[str, np.ndarray]:
        """The columns as a plain dict of numpy arrays (the arrays themselves, not copies)."""
        return dict(self)

    def to_pandas(self) -> Any:
        """The columns as a pandas DataFrame, one row per cell (needs pandas)."""
        try:
            import pandas  # type: ignore[import-untyped, unused-ignore]
        except ImportError as e:
            raise ImportError("SweepResult.to_pandas() needs pandas: pip install pandas") from e
        return pandas.DataFrame(dict(self))

    def to_csv(self, path: Optional[Union[str, "os.PathLike[str]"]] = None) -> str:
        """The CLI's CSV text for these cells (``quadturn sweep --out FILE.csv`` writes the same
        bytes): the identity line (``# quadturn-sweep ... shard=K/N ... digest=... kind=...``,
        which says which sweep and shard the rows are, so that shards merge with ``merge``), the
        header, one row per cell, without ``steady_curvature``; written to ``path`` too if given,
        as the CLI writes (whole or not at all, a symbolic link followed to its target).
        ``pandas.read_csv(path, comment="#")`` reads it."""
        if path is not None:
            _quadturn.write_file(os.fspath(path), self._csv)
        return self._csv

    def __reduce__(self) -> Any:
        # Pickled as what it is made of, for a result coming back from another process.
        return (SweepResult, (self.label, dict(self), self._csv, self.strides))


class Executor(Protocol):
    """What ``sweep(shards=..., executor=...)`` needs: ``submit(fn, *args, **kwargs)``
    returning a future with ``result()``, as ``concurrent.futures`` executors and
    ``dask.distributed.Client`` have."""

    def submit(self, fn: Any, /, *args: Any, **kwargs: Any) -> Any: ...


def merge(
    shards: Iterable[Union[SweepResult, str, "os.PathLike[str]"]],
    out: Optional[Union[str, "os.PathLike[str]"]] = None,
) -> SweepResult:
    """Put the shards of a sweep back together, with ``quadturn merge``'s checks: every row read
    against the schema and on the sweep's grid, the digest of each shard's rows, no shard
    missing, given twice, truncated or from another sweep. The result is the unsharded sweep's,
    byte for byte (``to_csv()``).

    Args:
        shards: ``SweepResult`` objects (``sweep(..., shard=(k, n))``), or paths of the files
            ``quadturn sweep --shard K/N`` or ``to_csv(path)`` wrote (CSV, or all JSON).
        out: also write the merged file there (JSON if it ends in ``.json``, else CSV).

    Raises:
        ValueError: a broken set of shards, naming the shard and what is wrong.
    """
    files: List[Tuple[str, str]] = []
    for k, part in enumerate(shards):
        if isinstance(part, SweepResult):
            files.append((f"shards[{k}]", part.to_csv()))
        elif isinstance(part, (str, os.PathLike)):
            with open(part, encoding="utf-8", newline="") as f:
                files.append((os.fspath(part), f.read()))
        else:
            raise ValueError(f"invalid shards[{k}] = {part!r}: valid range is a SweepResult or a file path")
    if not files:
        raise ValueError("missing shards: give the results of sweep(..., shard=(k, n)) for every k, or their files")
    if out is not None:
        as_json = os.fspath(out).lower().endswith(".json")
    else:
        as_json = all(text.lstrip("\ufeff \t\r\n").startswith("{") for _, text in files)
    label, columns, csv, merged, strides = _quadturn.merge_files(files, as_json)
    if out is not None:
        _quadturn.write_file(os.fspath(out), merged)
    return SweepResult(label, columns, csv, strides)


def sweep(
    strategy: Optional[str] = None,
    pair: Optional[Union[str, Sequence[str]]] = None,
    opposed: Optional[Union[str, Sequence[str]]] = None,
    *,
    propulsion: Grid,
    intensity: Optional[Grid] = None,
    t: Optional[Grid] = None,
    s: Optional[Grid] = None,
    axial_shift: Grid,
    shard: Optional[Union[Tuple[int, int], str]] = None,
    shards: Optional[int] = None,
    executor: Optional[Executor] = None,
    warmup_strides: Optional[Number] = None,
    ramp_strides: Optional[Number] = None,
    settle_strides: Optional[Number] = None,
    measure_strides: Optional[Number] = None,
    **options: Any,
) -> SweepResult:
    """Run the paper's protocol on every cell of a grid, on every core (the GIL is released;
    ``RAYON_NUM_THREADS`` caps the threads; Ctrl-C stops it). Cells that share propulsion and
    axial shift share their warm-up, which is identical for them, so each cell equals its own
    ``run`` bit for bit.

    Give one of:
        strategy: one strategy, ``"bending"``, ``"lateral_force"`` or ``"lateral_shift"``,
            swept over ``intensity`` in its unit (rad, dyn, cm).
        pair: two strategies (``"bending+lateral_force"`` or ``("bending", "lateral_force")``),
            the first at t s Max1 and the second at t (1 - s) Max2 (the paper's Fig. 9; maxima
            in ``strategies()``), over ``t`` and ``s``.
        opposed: two strategies against each other: the first at +t s Max1 (left), the second
            at -t (1 - s) Max2 (right), over ``t`` and ``s``.

    Every grid axis is a tuple ``(a, b, n)``, n values from a to b inclusive, or a list or array
    of values as given (``[10, 50, 100]``), or one number.

    Args:
        propulsion: the propulsion values (dyn), e.g. ``(34, 1350, 40)``: 40 values from 34 to
            1350 inclusive.
        intensity: the strategy's values, e.g. ``(0, 500, 40)`` (strategy sweeps).
        t, s: the values of t and s in [0, 1] (pair and opposed sweeps).
        axial_shift: one axial shift (cm) or several, e.g. ``[0.4, 1]``.
        shard: ``(k, n)`` or ``"k/n"``: only every n-th cell from the k-th (1-based), as the
            CLI's ``--shard``; ``merge`` puts the n results back together.
        shards, executor: run the sweep as ``shards`` shards, each ``executor.submit(sweep, ...,
            shard=(k, shards))``, and merge them: a ``concurrent.futures.ProcessPoolExecutor``
            (with the ``spawn`` context), a ``dask.distributed.Client``, or anything with that
            ``submit``. Every shard runs with the same protocol phases and options.
        warmup_strides, ramp_strides, settle_strides, measure_strides: the protocol's phases in
            strides, as for ``run`` and the CLI's ``--warmup-strides`` ...; the result's
            ``strides`` and its CSV identity line record them.
        **options: body, ``dt`` and readings, as for ``run``.

    Returns:
        A ``SweepResult``: the CLI's CSV columns as numpy arrays, cells in the sweep's order
        (axial shift, propulsion, s, intensity innermost), plus ``steady_curvature``.

    Raises:
        ValueError: bad grid or parameter, naming it, the value as given and the valid range.
        KeyboardInterrupt: Ctrl-C, within a second; nothing is returned.
    """
    phases = dict(warmup_strides=warmup_strides, ramp_strides=ramp_strides, settle_strides=settle_strides, measure_strides=measure_strides)
    if shards is not None or executor is not None:
        if shard is not None:
            raise ValueError(f"shard = {shard!r} is for one shard; shards and executor run them all")
        if executor is None or not hasattr(executor, "submit"):
            raise ValueError(f"invalid executor = {executor!r}: valid range is an object with submit(fn, *args, **kwargs), such as a ProcessPoolExecutor")
        if isinstance(shards, bool) or not isinstance(shards, int) or not 1 <= shards <= 100000:
            raise ValueError(f"invalid shards = {shards!r}: valid range is a whole number from 1 to 100000")
        grid = dict(strategy=strategy, pair=pair, opposed=opposed, propulsion=propulsion, intensity=intensity, t=t, s=s, axial_shift=axial_shift)
        futures = [executor.submit(sweep, **grid, shard=(k, shards), **phases, **options) for k in range(1, shards + 1)]
        return merge([f.result() for f in futures])
    label, columns, csv, strides = _quadturn.run_sweep(
        strategy=strategy,
        pair=pair,
        opposed=opposed,
        propulsion=propulsion,
        intensity=intensity,
        t=t,
        s=s,
        axial_shift=axial_shift,
        shard=shard,
        options={**phases, **options},
    )
    return SweepResult(label, columns, csv, strides)
