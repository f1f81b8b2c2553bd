"""quadturn.run: the fields of `quadturn run --json`, bit for bit, plus the footfall record."""

import doctest
import json
import math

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
    assert r["footfalls"], "the record up to the fall"


def test_footfalls_are_the_record_the_measures_come_from():
    r = quadturn.run(propulsion=330, lateral_force=100, axial_shift=1)
    events = r["footfalls"]
    assert [e["t"] for e in events] == sorted(e["t"] for e in events)
    assert {e["kind"] for e in events} == {"touchdown", "liftoff_unloaded", "liftoff_extended"}
    for limb in ("LF", "RF", "LH", "RH"):
        kinds = [e["kind"] == "touchdown" for e in events if e["limb"] == limb]
        assert all(a != b for a, b in zip(kinds, kinds[1:])), f"{limb} alternates touchdown and liftoff"
    for e in events:
        assert len(e["paw"]) == 2 and len(e["com"]) == 2 and e["path"] >= 0
    # The measured window's LF touchdowns give the stride frequency and the speed, exactly as
    # the model computes them.
    p = r["protocol"]
    t0 = p["warmup"] + p["ramp"] + p["settle"]
    t1 = p["warmup"] + p["ramp"] + p["settle"] + p["measure"]
    lf = [e for e in events if e["limb"] == "LF" and e["kind"] == "touchdown" and t0 <= e["t"] <= t1]
    span = lf[-1]["t"] - lf[0]["t"]
    assert len(lf) - 1 == r["strides_measured"]
    assert (len(lf) - 1) / span == r["stride_frequency"]
    assert (lf[-1]["path"] - lf[0]["path"]) / span == r["speed"]


def test_steadiness_is_the_model_verdict():
    r = quadturn.run(propulsion=330, lateral_force=100, axial_shift=1)
    assert r["steady_curvature"] == r["curvature"] > 0.05


def test_cli_names_are_accepted():
    a = quadturn.run(**{"propulsion": 330, "lateral-force": 100, "axial-shift": 1})
    b = quadturn.run(330, lateral_force=100, axial_shift=1)
    assert a == b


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
    (dict(propulsion=330, bending_frame="twist"), "invalid bending_frame = 'twist': valid range is one of segment, body"),
    (dict(propulsion=330, bending_com=1), "invalid bending_com = 1: valid range is one of mass_centre, apex"),
    ({"propulsion": 330, "lateral_force": 10, "lateral-force": 20}, "lateral_force given twice (as lateral_force and lateral-force): give each parameter once"),
]


@pytest.mark.parametrize("kwargs,message", BAD)
def test_bad_input_names_parameter_value_and_range(kwargs, message):
    with pytest.raises(ValueError) as e:
        quadturn.run(**kwargs)
    assert str(e.value) == message


def test_unknown_names_list_the_valid_ones():
    with pytest.raises(ValueError, match=r"^unknown parameter 'lateral': valid names are propulsion, bending, lateral_force, .*, dt, displacement_reference, bending_frame, bending_com$"):
        quadturn.run(propulsion=330, lateral=1)


def test_the_package_docstring_example_holds():
    failures, tried = doctest.testmod(quadturn, verbose=False)
    assert tried >= 2 and failures == 0


def test_none_means_the_default():
    r = quadturn.run(330, bending=None, mass=None)
    assert r["params"]["controls"]["bending"] == 0 and r["params"]["body"]["mass"] == 25
    assert math.isfinite(r["straight_speed"])
