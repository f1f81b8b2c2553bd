"""quadturn.run: the fields of `quadturn run --json`, bit for bit, plus the footfall record."""

import doctest
import json
import math

import numpy as np
import pytest

import quadturn

# (Python keyword arguments, the same run as CLI flags)
CASES = [
    (dict(propulsion=330, lateral_force=100, axial_shift=1), ["--propulsion", 330, "--lateral-force", 100, "--axial-shift", 1]),
    # An antagonistic configuration turning right, so RF is the reference limb.
    (dict(propulsion=850, lateral_force=100, lateral_shift=-0.3, axial_shift=1), ["--propulsion", 850, "--lateral-force", 100, "--lateral-shift", -0.3, "--axial-shift", 1]),
    # Straight walking without axial shift falls at low speed: a fall is a result.
    (dict(propulsion=100), ["--propulsion", 100]),
    # Body, step, duration and the readings, in both spellings.
    (
        {"propulsion": 500, "bending": -0.4, "axial_shift": 0.4, "length": 12, "half-width": 1.2, "dt": 0.001, "duration": 9.5, "bending_frame": "body", "displacement-reference": "nominal-target"},
        ["--propulsion", 500, "--bending", -0.4, "--axial-shift", 0.4, "--length", 12, "--half-width", 1.2, "--dt", 0.001, "--duration", 9.5, "--bending-frame", "body", "--displacement-reference", "nominal-target"],
    ),
]


@pytest.mark.parametrize("kwargs,flags", CASES)
def test_run_equals_the_cli_json_bit_for_bit(cli, kwargs, flags):
    expected = json.loads(cli("run", *flags, "--json"))
    got = quadturn.run(**kwargs)
    # Every field of the CLI's JSON, equal value for value (floats exactly: JSON holds the
    # shortest text that reads back as the same double).
    assert {k: got[k] for k in expected} == expected
    assert set(got) - set(expected) == {"footfalls", "steady_curvature"}


def test_a_fall_is_a_result():
    r = quadturn.run(propulsion=100)
    assert r["stable"] is False
    assert r["failure_stage"] == "warmup" and r["failure_detail"]["reason"] == "support_lost"
    assert r["curvature"] is None and r["steady_curvature"] is None
    assert len(r["footfalls"]["t"]) > 0, "the record up to the fall"


def test_footfalls_are_the_record_the_measures_come_from():
    r = quadturn.run(propulsion=330, lateral_force=100, axial_shift=1)
    f = r["footfalls"]
    assert list(f) == ["limb", "kind", "t", "paw_x", "paw_y", "com_x", "com_y", "path"]
    assert len({len(c) for c in f.values()}) == 1, "columns of one length"
    assert f["t"].dtype == np.float64 and f["limb"].dtype == object
    assert (np.diff(f["t"]) >= 0).all(), "in time order"
    assert set(f["kind"]) == {"touchdown", "liftoff_unloaded", "liftoff_extended"}
    assert set(f["limb"]) == {"LF", "RF", "LH", "RH"}
    for limb in ("LF", "RF", "LH", "RH"):
        down = f["kind"][f["limb"] == limb] == "touchdown"
        assert (down[1:] != down[:-1]).all(), f"{limb} alternates touchdown and liftoff"
    assert (f["path"] >= 0).all()
    # The measured window's LF touchdowns give the stride frequency and the speed, exactly as
    # the model computes them.
    p = r["protocol"]
    t0 = p["warmup"] + p["ramp"] + p["settle"]
    t1 = p["warmup"] + p["ramp"] + p["settle"] + p["measure"]
    lf = (f["limb"] == "LF") & (f["kind"] == "touchdown") & (f["t"] >= t0) & (f["t"] <= t1)
    t, path = f["t"][lf].tolist(), f["path"][lf].tolist()
    span = t[-1] - t[0]
    assert len(t) - 1 == r["strides_measured"]
    assert (len(t) - 1) / span == r["stride_frequency"]
    assert (path[-1] - path[0]) / span == r["speed"]
    # The footfall diagram's bars: every stance from its touchdown to its liftoff.
    bars = quadturn.stances(f)
    assert list(bars) == ["limb", "touchdown", "liftoff", "liftoff_kind"]
    done = ~np.isnan(bars["liftoff"])
    assert (bars["liftoff"][done] > bars["touchdown"][done]).all() and (~done).sum() <= 4
    assert len(bars["limb"]) == (f["kind"] == "touchdown").sum()
    assert set(bars["liftoff_kind"][done]) <= {"liftoff_unloaded", "liftoff_extended"}


def test_footfalls_can_be_left_out():
    with_record = quadturn.run(propulsion=330, axial_shift=1)
    without = quadturn.run(propulsion=330, axial_shift=1, footfalls=False)
    assert without["footfalls"] is None
    assert {k: v for k, v in without.items() if k != "footfalls"} == {k: v for k, v in with_record.items() if k != "footfalls"}
    with pytest.raises(ValueError, match=r"^invalid footfalls = 'no': valid range is True or False$"):
        quadturn.run(propulsion=330, footfalls="no")


def test_steadiness_is_the_model_verdict():
    r = quadturn.run(propulsion=330, lateral_force=100, axial_shift=1)
    assert r["steady_curvature"] == r["curvature"] > 0.05


def test_cli_names_are_accepted():
    a = quadturn.run(**{"propulsion": 330, "lateral-force": 100, "axial-shift": 1})
    b = quadturn.run(330, lateral_force=100, axial_shift=1)
    assert {k: v for k, v in a.items() if k != "footfalls"} == {k: v for k, v in b.items() if k != "footfalls"}
    assert all((a["footfalls"][c] == b["footfalls"][c]).all() for c in a["footfalls"])


BAD = [
    (dict(propulsion=-5), "invalid propulsion = -5: valid range is [10, 2000] dyn"),
    (dict(propulsion=float("nan")), "invalid propulsion = nan: valid range is [10, 2000] dyn"),
    (dict(propulsion=float("inf")), "invalid propulsion = inf: valid range is [10, 2000] dyn"),
    (dict(propulsion="330"), "invalid propulsion = '330': valid range is a number in [10, 2000] dyn"),
    (dict(propulsion=True), "invalid propulsion = True: valid range is a number in [10, 2000] dyn"),
    (dict(propulsion=None), "missing propulsion: valid range is [10, 2000] dyn"),
    (dict(propulsion=330, lateral_force=600), "invalid lateral_force = 600: valid range is [-500, 500] dyn"),
    ({"propulsion": 330, "lateral-force": 600.5}, "invalid lateral-force = 600.5: valid range is [-500, 500] dyn"),
    (dict(propulsion=330, lateral_shift=1), "invalid lateral_shift = 1: valid range is (-1, 1) cm"),
    (
        dict(propulsion=330, lateral_shift=0.6, half_width=0.5),
        "invalid lateral_shift = 0.6: valid range is (-0.5, 0.5) cm (for this body's half width)",
    ),
    (dict(propulsion=330, dt=0.1), "invalid dt = 0.1: valid range is [1e-5, 0.01] s"),
    (dict(propulsion=330, duration=0), "invalid duration = 0: valid range is (0, 100000] s"),
    (dict(propulsion=330, duration="long"), "invalid duration = 'long': valid range is a number in (0, 100000] s"),
    (dict(propulsion=330, bending_frame="twist"), "invalid bending_frame = 'twist': valid range is a share from 0 (body) to 1 (segment), or one of segment, body"),
    (dict(propulsion=330, bending_com=1), "invalid bending_com = 1: valid range is one of mass_centre, apex"),
    ({"propulsion": 330, "lateral_force": 10, "lateral-force": 20}, "lateral_force given twice (as lateral_force and lateral-force): give each parameter once"),
]


@pytest.mark.parametrize("kwargs,message", BAD)
def test_bad_input_names_parameter_value_and_range(kwargs, message):
    with pytest.raises(ValueError) as e:
        quadturn.run(**kwargs)
    assert str(e.value) == message


def test_unknown_names_list_the_valid_ones():
    with pytest.raises(ValueError, match=r"^unknown parameter 'lateral': valid names are propulsion, bending, lateral_force, .*, dt, displacement_reference, bending_frame, bending_com, warmup_strides, ramp_strides, settle_strides, measure_strides$"):
        quadturn.run(propulsion=330, lateral=1)


def test_a_near_miss_is_named_and_a_long_value_shortened():
    with pytest.raises(ValueError, match=r"^unknown parameter 'lateral_forc' \(did you mean lateral_force\?\): valid names are propulsion,"):
        quadturn.run(propulsion=330, lateral_forc=100)
    with pytest.raises(ValueError) as e:
        quadturn.run(propulsion="x" * 5000)
    assert str(e.value) == f"invalid propulsion = '{'x' * 24}...xxxxxxxx (5000 characters)': valid range is a number in [10, 2000] dyn"


def test_the_package_docstring_example_holds():
    failures, tried = doctest.testmod(quadturn, verbose=False)
    assert tried >= 2 and failures == 0


def test_none_means_the_default():
    r = quadturn.run(330, bending=None, mass=None)
    assert r["params"]["controls"]["bending"] == 0 and r["params"]["body"]["mass"] == 25
    assert math.isfinite(r["straight_speed"])
