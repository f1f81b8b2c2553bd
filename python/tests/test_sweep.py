"""quadturn.sweep: the CLI's CSV columns as numpy arrays, value for value."""

import csv
import io
import os
import subprocess
import sys

import numpy as np
import pytest

import quadturn


def cli_csv(cli, tmp_path, *flags):
    out = tmp_path / "cli.csv"
    cli("sweep", *flags, "--out", out)
    return out.read_text()


def assert_columns_equal_csv(result, text):
    """Every column of the CLI's CSV, value for value: numbers exactly, empty as NaN (or None
    in a text column), true/false as bool."""
    # The file's first line says which sweep and shard it holds (a comment, then the header).
    assert text.startswith("# quadturn-sweep version=")
    rows = list(csv.reader(io.StringIO(text.split("\n", 1)[1])))
    header, rows = rows[0], rows[1:]
    assert result.columns == header + ["steady_curvature"]
    assert result.n_cells == len(rows)
    for j, name in enumerate(header):
        column = result[name]
        for i, row in enumerate(rows):
            cell, got = row[j], column[i]
            if column.dtype == bool:
                assert cell in ("true", "false") and got == (cell == "true"), (name, i)
            elif column.dtype == np.int64:
                assert int(cell) == got, (name, i, cell, got)
            elif column.dtype == np.float64:
                assert (cell == "" and np.isnan(got)) or float(cell) == got, (name, i, cell, got)
            else:
                assert column.dtype == object and got == (cell or None), (name, i, cell, got)


def test_a_strategy_sweep_equals_the_cli_csv(cli, tmp_path):
    r = quadturn.sweep(strategy="lateral_force", propulsion=(34, 1350, 5), intensity=(0, 500, 4), axial_shift=[0.4, 1])
    text = cli_csv(cli, tmp_path, "--strategy", "lateral-force", "--propulsion", "34:1350:5", "--intensity", "0:500:4", "--axial-shift", "0.4,1")
    assert r.to_csv() == text, "the CLI's file, byte for byte"
    assert_columns_equal_csv(r, text)
    assert r.label == "lateral-force" and r.n_cells == 40
    # Both kinds of cell are in this grid, so the typed columns are tested on both.
    assert r["stable"].any() and not r["stable"].all()
    assert r["stable"].dtype == bool and r["failure"].dtype == object and r["speed"].dtype == np.float64
    assert r["cell"].dtype == np.int64 and r["strides_LF"].dtype == np.int64 and (r["cell"] == np.arange(40)).all()
    assert np.isnan(r["s"]).all(), "a strategy sweep has no s"


def test_pair_and_opposed_shards_equal_the_cli_csv(cli, tmp_path):
    for kind, flag in (("pair", "--pair"), ("opposed", "--opposed")):
        r = quadturn.sweep(**{kind: ("bending", "lateral-force")}, propulsion=(200, 900, 3), t=(0, 1, 3), s=(0, 1, 3), axial_shift=1, shard=(2, 3))
        text = cli_csv(cli, tmp_path, flag, "bending+lateral-force", "--propulsion", "200:900:3", "--t", "0:1:3", "--s", "0:1:3", "--axial-shift", "1", "--shard", "2/3")
        assert r.to_csv() == text
        assert_columns_equal_csv(r, text)
        assert (r["cell"] % 3 == 1).all()


def test_each_cell_is_its_own_run():
    r = quadturn.sweep(strategy="bending", propulsion=(150, 600, 2), intensity=(0, 1, 3), axial_shift=1)
    for i in range(r.n_cells):
        one = quadturn.run(r["propulsion"][i], bending=r["bending"][i], axial_shift=r["axial_shift"][i])
        assert r["stable"][i] == one["stable"]
        k = one["steady_curvature"]
        assert (k is None and np.isnan(r["steady_curvature"][i])) or r["steady_curvature"][i] == k
        assert (one["curvature"] is None and np.isnan(r["curvature"][i])) or r["curvature"][i] == one["curvature"]


def test_ranges_take_tuples_numbers_and_the_cli_text():
    a = quadturn.sweep(strategy="lateral-shift", propulsion=(600, 900, 2), intensity="0:0.5:2", axial_shift=0.4)
    b = quadturn.sweep(strategy="lateral_shift", propulsion=(600.0, 900, np.int64(2)), intensity=(0, 0.5, 2), axial_shift=[0.4])
    assert a.to_csv() == b.to_csv()
    one = quadturn.sweep(strategy="lateral_shift", propulsion=900, intensity=0.5, axial_shift=0.4)
    assert one.n_cells == 1 and one["propulsion"][0] == 900 and one["intensity"][0] == 0.5


def test_a_list_or_array_is_its_values_never_a_range(cli, tmp_path):
    # Three values, not 100 values from 10 to 50; two and four values are values too.
    r = quadturn.sweep(strategy="bending", propulsion=[330, 500, 700], intensity=np.array([0.0, 0.25, 0.5, 1.0]), axial_shift=[0.4, 1])
    assert sorted(set(r["propulsion"])) == [330, 500, 700] and sorted(set(r["intensity"])) == [0, 0.25, 0.5, 1]
    assert r.n_cells == 3 * 4 * 2
    assert quadturn.sweep(strategy="bending", propulsion=[330, 700], intensity=[0, 1], axial_shift=1).n_cells == 4
    # The CLI takes the same values as a comma list, and writes the same file.
    text = cli_csv(cli, tmp_path, "--strategy", "bending", "--propulsion", "330,500,700", "--intensity", "0,0.25,0.5,1", "--axial-shift", "0.4,1")
    assert r.to_csv() == text
    assert "propulsion=330,500,700 intensity=0,0.25,0.5,1 axial-shift=0.4,1" in text.split("\n", 1)[0]


def test_to_pandas_gives_the_columns_or_says_what_it_needs():
    r = quadturn.sweep(strategy="bending", propulsion=(300, 600, 2), intensity=(0, 0.5, 2), axial_shift=1)
    try:
        import pandas
    except ImportError:
        with pytest.raises(ImportError, match="needs pandas"):
            r.to_pandas()
        return
    df = r.to_pandas()
    assert list(df.columns) == r.columns and len(df) == r.n_cells
    for name in r.columns:
        if r[name].dtype == object:
            # pandas keeps text as its string dtype, missing values as its NA.
            missing = np.array([v is None for v in r[name]])
            assert (df[name].isna().to_numpy() == missing).all()
            assert list(df[name][~missing]) == list(r[name][~missing])
        else:
            np.testing.assert_array_equal(df[name].to_numpy(), r[name])
            assert df[name].dtype == r[name].dtype
    assert isinstance(df, pandas.DataFrame)


def test_the_gil_is_released_while_a_sweep_runs(ticks_while):
    result = {}

    def work():
        result["r"] = quadturn.sweep(strategy="lateral_force", propulsion=(34, 60, 4), intensity=(0, 500, 4), axial_shift=[0.5, 1])

    ticks, elapsed = ticks_while(work)
    assert elapsed > 0.05, "the sweep is long enough to tell"
    # Holding the GIL, the sweep would leave this thread no turn until it ends.
    assert ticks > 10, (ticks, elapsed)
    assert result["r"].n_cells == 32


def test_the_thread_count_does_not_change_a_bit(tmp_path):
    code = (
        "import quadturn, sys\n"
        "sys.stdout.write(quadturn.sweep(strategy='lateral_force', propulsion=(300, 700, 3), intensity=(0, 300, 3), axial_shift=1).to_csv())\n"
    )
    runs = [subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env={**os.environ, "RAYON_NUM_THREADS": n}, check=True).stdout for n in ("1", "2")]
    # The identity line, the header, nine rows.
    assert runs[0] == runs[1] and runs[0].count("\n") == 11


# The forms of a grid axis, as every grid error states them.
GRID = "(A, B, N): N values from A to B inclusive (N from 2 to 1000, or 1 when A = B); a list or array of 1 to 1000 values; one number; or the CLI's text 'A:B:N' or 'A,B,...'"

BAD = [
    (dict(strategy="twist"), "invalid strategy = 'twist': valid range is one of bending, lateral_force, lateral_shift"),
    (dict(pair="bending+bending", t=(0, 1, 2), s=(0, 1, 2)), "invalid pair = 'bending+bending': valid range is two different strategies joined by + (bending+lateral_force), or a pair of names"),
    (dict(opposed=("bending",), t=(0, 1, 2), s=(0, 1, 2)), "invalid opposed = ('bending',): valid range is two different strategies joined by + (bending+lateral_force), or a pair of names"),
    (dict(strategy="bending", pair="bending+lateral_force"), "give one of strategy, pair and opposed, not several"),
    (dict(), "missing strategy, pair or opposed: valid range is one of bending, lateral_force, lateral_shift, or two joined by + such as bending+lateral_force"),
    (dict(strategy="bending", propulsion=(34, 1350, 0)), f"invalid propulsion = (34, 1350, 0): valid range is {GRID}"),
    (dict(strategy="bending", propulsion=(34, float("nan"), 3)), f"invalid propulsion = (34, nan, 3): valid range is {GRID}"),
    (dict(strategy="bending", propulsion=(34, 1350, 3.5)), f"invalid propulsion = (34, 1350, 3.5): valid range is {GRID}"),
    (dict(strategy="bending", propulsion=(100, 200, 1)), f"invalid propulsion = (100, 200, 1): valid range is {GRID}"),
    (dict(strategy="bending", propulsion=(100, 200)), f"invalid propulsion = (100, 200): valid range is {GRID}"),
    (dict(strategy="bending", propulsion=[]), f"invalid propulsion = []: valid range is {GRID}"),
    (dict(strategy="bending", propulsion=[300, "400"]), f"invalid propulsion = [300, '400']: valid range is {GRID}"),
    (dict(strategy="bending", propulsion=[300, float("inf")]), f"invalid propulsion = [300, inf]: valid range is {GRID}"),
    (dict(strategy="bending", propulsion="34:1350"), f"invalid propulsion = '34:1350': valid range is {GRID}"),
    (dict(strategy="bending", propulsion=(1, 100, 3)), "invalid propulsion = (1, 100, 3): valid range is [10, 2000] dyn (1 is outside)"),
    (dict(strategy="bending", propulsion=[10, 50, 5000]), "invalid propulsion = [10, 50, 5000]: valid range is [10, 2000] dyn (5000 is outside)"),
    (dict(strategy="bending", intensity=(0, 3, 2)), "invalid intensity = (0, 3, 2): valid range is [-2, 2] rad for bending (3 is outside)"),
    (dict(strategy="lateral_force", intensity=(0, 600, 8)), "invalid intensity = (0, 600, 8): valid range is [-500, 500] dyn for lateral_force (514.2857142857143 is outside)"),
    (dict(strategy="lateral_force", intensity=600), "invalid intensity = 600: valid range is [-500, 500] dyn for lateral_force"),
    (dict(strategy="bending", t=(0, 1, 2)), "t = (0, 1, 2) is for pair and opposed sweeps; a strategy sweep takes intensity"),
    (dict(pair="bending+lateral_force", intensity=(0, 1, 2)), "intensity = (0, 1, 2) is for strategy sweeps; a pair or opposed sweep takes t and s"),
    (dict(pair="bending+lateral_force", t=(0, 1.5, 2), s=(0, 1, 2)), "invalid t = 1.5: valid range is [0, 1]"),
    (dict(strategy="bending", axial_shift=None), "missing axial_shift: valid range is one number, a list of numbers in [0, 2] cm, or (A, B, N)"),
    (dict(strategy="bending", axial_shift=[0, 3]), "invalid axial_shift = [0, 3]: valid range is [0, 2] cm (3 is outside)"),
    (dict(strategy="bending", axial_shift=[]), "invalid axial_shift = []: valid range is one number, a list of numbers in [0, 2] cm, or (A, B, N)"),
    (dict(strategy="bending", shard=(3, 2)), "invalid shard = (3, 2): valid range is (K, N) or 'K/N' with 1 <= K <= N"),
    (dict(strategy="bending", shard=(0, 2)), "invalid shard = (0, 2): valid range is (K, N) or 'K/N' with 1 <= K <= N"),
    (dict(strategy="bending", shard="0/2"), "invalid shard = '0/2': valid range is (K, N) or 'K/N' with 1 <= K <= N"),
    (dict(strategy="bending", shard=(1, 0)), "invalid shard = (1, 0): valid range is (K, N) or 'K/N' with 1 <= K <= N"),
    (dict(strategy="bending", shard="1of2"), "invalid shard = '1of2': valid range is (K, N) or 'K/N' with 1 <= K <= N"),
    (dict(strategy="bending", mass=9000), "invalid mass = 9000: valid range is [5, 5000] g"),
]


@pytest.mark.parametrize("kwargs,message", BAD)
def test_bad_input_names_parameter_value_and_range(kwargs, message):
    grid = dict(propulsion=(300, 600, 2), intensity=(0, 1, 2), axial_shift=1)
    grid = {k: v for k, v in grid.items() if not (k == "intensity" and ("pair" in kwargs or "opposed" in kwargs))}
    with pytest.raises(ValueError) as e:
        quadturn.sweep(**{**grid, **kwargs})
    assert str(e.value) == message


def test_controls_are_swept_not_options():
    with pytest.raises(ValueError, match=r"^'bending' is a control, set by the sweep itself: valid names are length, height, .*, bending_com, warmup_strides, ramp_strides, settle_strides, measure_strides$"):
        quadturn.sweep(strategy="lateral_force", propulsion=(300, 600, 2), intensity=(0, 100, 2), axial_shift=1, bending=0.5)
