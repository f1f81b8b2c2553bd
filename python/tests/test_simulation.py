"""quadturn.Simulation: the model stepped from Python."""

import copy
import math

import numpy as np
import pytest

import quadturn


def test_stepping_as_the_protocol_does_gives_its_footfalls_bit_for_bit():
    # Straight walking: the protocol's ramp changes nothing, so a run is the model advanced tick
    # by tick to the protocol's end, which a Python loop can do too.
    r = quadturn.run(propulsion=330, axial_shift=1)
    sim = quadturn.Simulation(propulsion=330, axial_shift=1)
    p = r["protocol"]
    total = p["warmup"] + p["ramp"] + p["settle"] + p["measure"]
    for k in range(math.ceil(total / quadturn.CONTROL_PERIOD)):
        sim.advance(min((k + 1) * quadturn.CONTROL_PERIOD, total) - sim.time)
    mine, theirs = sim.footfalls(), r["footfalls"]
    assert list(mine) == list(theirs) and all(np.array_equal(mine[c], theirs[c]) for c in mine)
    assert sim.time == r["duration"]
    assert sim.params == r["params"]


def test_state_phases_snapshot_and_footfalls():
    sim = quadturn.Simulation(propulsion=330, lateral_force=100, axial_shift=1)
    assert sim.time == 0 and sim.dt == 0.002
    sim.advance(2.0)
    s = sim.state
    assert set(s) == {"t", "x", "y", "yaw", "vx", "vy", "omega", "path"}
    assert abs(s["t"] - 2.0) < 1e-9 and s["x"] > 10 and s["path"] >= s["x"]
    assert set(sim.phases) == {"LF", "RF", "LH", "RH"} and set(sim.phases.values()) <= {"stance", "swing"}
    snap = sim.snapshot()
    assert snap["t"] == sim.time and len(snap["limbs"]) == 4 and len(snap["support"]) >= 2
    assert [l["phase"] for l in snap["limbs"]] == list(sim.phases.values())
    events = sim.footfalls()
    n = len(events["t"])
    assert n > 0 and events["t"][-1] <= sim.time
    last = sim.footfalls(n - 1)
    assert all(list(last[c]) == list(events[c][-1:]) for c in events)
    assert all(len(c) == 0 for c in sim.footfalls(10**6).values())
    before = sim.time
    sim.step()
    assert sim.time == before + sim.dt
    assert sim.failure is None


def test_controls_change_at_once_and_read_back():
    sim = quadturn.Simulation(propulsion=330, axial_shift=1)
    sim.advance(1.0)
    sim.set_control("lateral_force", 100)
    sim.set_controls(**{"bending": 0.2, "axial-shift": 0.8})
    assert sim.controls == {"propulsion": 330, "bending": 0.2, "lateral_force": 100, "lateral_shift": 0, "axial_shift": 0.8}
    yaw = sim.state["yaw"]
    sim.advance(3.0)
    assert sim.state["yaw"] > yaw + 0.5, "a left turn"


@pytest.mark.parametrize(
    "call,message",
    [
        (lambda s: s.set_control("lateral_force", 900), "invalid lateral_force = 900: valid range is [-500, 500] dyn"),
        (lambda s: s.set_control("lateral-shift", 1.0), "invalid lateral-shift = 1.0: valid range is (-1, 1) cm"),
        (lambda s: s.set_control("bending", "left"), "invalid bending = 'left': valid range is a number in [-2, 2] rad"),
        (lambda s: s.set_control("mass", 30), "'mass' is not a control: the body, dt and the readings are fixed when a Simulation is made: valid names are propulsion, bending, lateral_force, lateral_shift, axial_shift"),
        (lambda s: s.set_controls(steer=1), "unknown parameter 'steer': valid names are propulsion, bending, lateral_force, lateral_shift, axial_shift"),
        (lambda s: s.advance(-1), "invalid seconds = -1: valid range is [0, 100000] s"),
        (lambda s: s.advance(float("nan")), "invalid seconds = nan: valid range is [0, 100000] s"),
        (lambda s: s.push(float("inf"), 0), "invalid jx = inf: valid range is [-1000, 1000] g cm/s"),
        (lambda s: s.push(800, 800), "invalid impulse = 1131.370849898476: valid range is [0, 1000] g cm/s (its magnitude)"),
    ],
)
def test_bad_input_names_parameter_value_and_range(call, message):
    sim = quadturn.Simulation(propulsion=330, half_width=1.0)
    with pytest.raises(ValueError) as e:
        call(sim)
    assert str(e.value) == message
    assert sim.controls["lateral_force"] == 0, "a refused change changes nothing"


def test_constructor_errors():
    with pytest.raises(ValueError, match=r"^invalid propulsion = 5: valid range is \[10, 2000\] dyn$"):
        quadturn.Simulation(propulsion=5)
    with pytest.raises(TypeError):
        quadturn.Simulation(330)


def test_a_push_changes_the_velocity_by_impulse_over_mass():
    sim = quadturn.Simulation(propulsion=330, axial_shift=1, mass=30)
    sim.advance(1.5)
    before = sim.state
    sim.push(0, 120)
    after = sim.state
    assert after["vy"] == before["vy"] + 120 * (1 / 30)
    assert after["vx"] == before["vx"] and after["x"] == before["x"]


def test_warm_up_starts_from_steady_straight_walking():
    sim = quadturn.Simulation(warm_up=True, propulsion=330, lateral_force=100, axial_shift=1)
    run = quadturn.run(propulsion=330, lateral_force=100, axial_shift=1)
    assert abs(sim.time - run["protocol"]["warmup"]) < 1e-9
    assert sim.controls["lateral_force"] == 100 and sim.failure is None
    # The protocol's warm-up, stepped in one piece rather than in its control ticks: the same
    # footfalls to rounding.
    f = run["footfalls"]
    warm = f["t"] <= run["protocol"]["warmup"]
    mine = sim.footfalls()
    assert list(zip(mine["limb"], mine["kind"])) == list(zip(f["limb"][warm], f["kind"][warm]))
    assert np.abs(mine["t"] - f["t"][warm]).max() < 1e-9
    assert np.hypot(mine["com_x"] - f["com_x"][warm], mine["com_y"] - f["com_y"][warm]).max() < 1e-9
    yaw = sim.state["yaw"]
    sim.advance(3.0)
    assert sim.state["yaw"] > yaw + 0.3 and sim.failure is None


def test_a_fall_stops_time_and_says_why():
    sim = quadturn.Simulation(propulsion=100)
    sim.advance(60)
    f = sim.failure
    assert f is not None and f["reason"] == "support_lost" and f["time"] == sim.time < 60
    assert "support lost" in f["text"]
    t = sim.time
    sim.advance(1)
    assert sim.time == t
    assert "fell" in repr(sim)


def test_copies_are_independent():
    sim = quadturn.Simulation(propulsion=330, axial_shift=1)
    sim.advance(1)
    fork = sim.copy()
    other = copy.deepcopy(sim)
    fork.set_control("bending", 0.5)
    fork.advance(1)
    assert sim.time == 1 or abs(sim.time - 1) < 1e-9
    assert sim.controls["bending"] == 0 and other.controls["bending"] == 0
    other.advance(1)
    assert other.state != fork.state and other.time == fork.time


def test_the_gil_is_released_while_advancing(ticks_while):
    sim = quadturn.Simulation(propulsion=330, axial_shift=1)
    ticks, elapsed = ticks_while(lambda: sim.advance(2000))
    assert elapsed > 0.05
    assert ticks > 10
