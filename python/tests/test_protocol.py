"""The protocol's phase lengths as arguments of `run` and `sweep`, as the CLI's
`--warmup-strides`, `--ramp-strides`, `--settle-strides` and `--measure-strides`: the same runs,
the same files and the same refusals."""

import concurrent.futures
import json
import pickle

import numpy as np
import pytest

import quadturn

DEFAULT = {"warmup": 8, "ramp": 6, "settle": 4, "measure": 8}
PHASES = ["warmup_strides", "ramp_strides", "settle_strides", "measure_strides"]

# A known transient (docs/TESTING.md, `experiments::confirm`'s test): a sharp turn with the
# default settle that does not survive a ten times longer one.
TRANSIENT = dict(propulsion=588.1, lateral_force=473.7, axial_shift=1.133)
# A turn that holds the long settle.
HOLDING = dict(propulsion=330, lateral_force=100, axial_shift=1)


def flags(kwargs):
    return [x for k, v in kwargs.items() for x in (f"--{k.replace('_', '-')}", v)]


def cli_run(cli, kwargs):
    return json.loads(cli("run", *flags(kwargs), "--json"))


def same_as_cli(cli, kwargs):
    """`run(**kwargs)` and `quadturn run --json` with the same options: every field equal."""
    expected = cli_run(cli, kwargs)
    got = quadturn.run(**kwargs, footfalls=False)
    assert {k: got[k] for k in expected} == expected
    return got


def test_a_ten_times_settle_gives_the_clis_verdict(cli):
    # The transient: steady with the default settle, not with ten times that settle.
    short = same_as_cli(cli, TRANSIENT)
    long = same_as_cli(cli, {**TRANSIENT, "settle_strides": 40})
    assert short["steady"] and short["steady_curvature"] > 0.2, short["steady_curvature"]
    assert not long["steady"] and long["steady_curvature"] is None
    # The turn that holds: steady again, within the confirmation's 2%.
    short = same_as_cli(cli, HOLDING)
    long = same_as_cli(cli, {**HOLDING, "settle_strides": 40})
    assert short["steady"] and long["steady"]
    assert abs(long["steady_curvature"] - short["steady_curvature"]) <= 0.02 * short["steady_curvature"]
    assert long["steady_curvature"] != short["steady_curvature"], "a different run, not the same one"
    # The result records the phases, in s: the settle ten times as long, the rest as they were.
    p, q = short["protocol"], long["protocol"]
    assert q["settle"] == pytest.approx(10 * p["settle"], rel=1e-12)
    assert (q["warmup"], q["ramp"], q["measure"]) == (p["warmup"], p["ramp"], p["measure"])
    assert long["duration"] == pytest.approx(p["warmup"] + p["ramp"] + 10 * p["settle"] + p["measure"], rel=1e-12)


def test_every_phase_and_a_duration_as_the_cli_takes_them(cli):
    kwargs = dict(propulsion=500, bending=0.4, axial_shift=0.8, warmup_strides=10, ramp_strides=2.5, settle_strides=0, measure_strides=12)
    r = same_as_cli(cli, kwargs)
    p = r["protocol"]
    stride = p["warmup"] / 10
    assert p["ramp"] == pytest.approx(2.5 * stride) and p["settle"] == 0 and p["measure"] == pytest.approx(12 * stride)
    # A duration scales those phases, as `--duration` does.
    scaled = same_as_cli(cli, {**kwargs, "duration": 30})
    q = scaled["protocol"]
    assert q["warmup"] + q["ramp"] + q["settle"] + q["measure"] == pytest.approx(30)
    assert q["measure"] / q["warmup"] == pytest.approx(1.2)
    # The CLI's spelling is taken too; None is the default.
    assert quadturn.run(**{**HOLDING, "settle-strides": 40}, footfalls=False)["protocol"] == quadturn.run(**HOLDING, settle_strides=40, footfalls=False)["protocol"]
    assert quadturn.run(**HOLDING, settle_strides=None, footfalls=False)["protocol"] == quadturn.run(**HOLDING, footfalls=False)["protocol"]


LONG = dict(strategy="lateral_force", propulsion=(330, 900, 3), intensity=(0, 450, 3), axial_shift=[0.4, 1.133], settle_strides=40)


@pytest.fixture(scope="module")
def long_sweep():
    return quadturn.sweep(**LONG)


def test_a_long_settle_sweep_is_the_clis_file(cli, tmp_path, long_sweep):
    out = tmp_path / "long.csv"
    cli("sweep", "--strategy", "lateral-force", "--propulsion", "330:900:3", "--intensity", "0:450:3", "--axial-shift", "0.4,1.133", "--settle-strides", 40, "--out", out)
    assert long_sweep.to_csv() == out.read_text(), "the CLI's file, byte for byte"
    assert " strides=8,6,40,8" in long_sweep.to_csv().split("\n", 1)[0]
    assert long_sweep.strides == {**DEFAULT, "settle": 40}
    # Each cell is its own long-settle run; the default sweep is a different one.
    for i in range(long_sweep.n_cells):
        one = quadturn.run(long_sweep["propulsion"][i], lateral_force=long_sweep["lateral_force"][i], axial_shift=long_sweep["axial_shift"][i], settle_strides=40, footfalls=False)
        assert long_sweep["stable"][i] == one["stable"] and long_sweep["steady"][i] == one["steady"]
        k = one["curvature"]
        assert (k is None and np.isnan(long_sweep["curvature"][i])) or long_sweep["curvature"][i] == k
    plain = quadturn.sweep(**{k: v for k, v in LONG.items() if k != "settle_strides"})
    assert plain.strides == DEFAULT and " strides=" not in plain.to_csv().split("\n", 1)[0]
    assert not np.array_equal(plain["curvature"], long_sweep["curvature"], equal_nan=True)


def test_a_long_settle_sweep_in_shards_merges_to_the_whole(long_sweep):
    parts = [quadturn.sweep(**LONG, shard=(k, 3)) for k in (1, 2, 3)]
    assert all(p.strides == long_sweep.strides for p in parts)
    merged = quadturn.merge(parts)
    assert merged.to_csv() == long_sweep.to_csv() and merged.strides == long_sweep.strides
    # On an executor, every shard gets the phases (a thread pool here; the process pool's
    # pickling is the SweepResult's, which keeps them).
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        assert quadturn.sweep(**LONG, shards=3, executor=pool).to_csv() == long_sweep.to_csv()
    back = pickle.loads(pickle.dumps(parts[1]))
    assert back.strides == parts[1].strides and back.to_csv() == parts[1].to_csv()
    # A shard of the default protocol is another sweep.
    default = quadturn.sweep(**{k: v for k, v in LONG.items() if k != "settle_strides"}, shard=(2, 3))
    with pytest.raises(ValueError, match=r"shards\[1\]: a shard of another sweep"):
        quadturn.merge([parts[0], default, parts[2]])


# (argument, value as Python takes it, the same value as the CLI's text)
BAD = [
    ("settle_strides", -1, "-1"),
    ("measure_strides", 2, "2"),
    ("measure_strides", 2.5, "2.5"),
    ("warmup_strides", 20000, "20000"),
    ("ramp_strides", float("nan"), "nan"),
    ("settle_strides", float("inf"), "inf"),
    ("ramp_strides", "x", "x"),
]


@pytest.mark.parametrize("name,value,text", BAD)
def test_a_bad_phase_is_refused_as_the_cli_refuses_it(cli_refusal, name, value, text):
    flag = name.replace("_", "-")
    wanted = cli_refusal("run", "--propulsion", 330, f"--{flag}", text).replace(f"invalid {flag} = ", f"invalid {name} = ", 1)
    assert wanted.startswith(f"invalid {name} = ") and "strides" in wanted, wanted
    with pytest.raises(ValueError) as e:
        quadturn.run(propulsion=330, **{name: value})
    assert str(e.value) == wanted
    with pytest.raises(ValueError) as e:
        quadturn.sweep(strategy="bending", propulsion=330, intensity=0.5, axial_shift=1, **{name: value})
    assert str(e.value) == wanted


def test_other_bad_phases_name_the_argument():
    for kwargs, message in [
        (dict(settle_strides=True), "invalid settle_strides = True: valid range is a number in [0, 10000] strides"),
        (dict(measure_strides=[8]), "invalid measure_strides = [8]: valid range is a number in [3, 10000] strides"),
        ({"settle_strides": 40, "settle-strides": 40}, "settle_strides given twice (as settle_strides and settle-strides): give each parameter once"),
        ({"settle-strides": -2}, "invalid settle-strides = -2: valid range is [0, 10000] strides"),
    ]:
        with pytest.raises(ValueError) as e:
            quadturn.run(propulsion=330, **kwargs)
        assert str(e.value) == message
    with pytest.raises(ValueError, match=r"^unknown parameter 'settle_stride' \(did you mean settle_strides\?\): valid names are .*, bending_com, warmup_strides, ramp_strides, settle_strides, measure_strides$"):
        quadturn.run(propulsion=330, settle_stride=40)
    # A Simulation runs no protocol.
    with pytest.raises(ValueError, match=r"^unknown parameter 'settle_strides': valid names are .*, bending_com$"):
        quadturn.Simulation(propulsion=330, settle_strides=40)
