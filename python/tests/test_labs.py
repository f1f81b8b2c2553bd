"""The package as a lab uses it: results as tables (pandas, numpy), shards run on executors and
merged with the CLI's checks, the `quadturn` command of the wheel, the stubs checked by mypy."""

import concurrent.futures
import importlib.metadata
import multiprocessing
import os
import pathlib
import pickle
import shutil
import subprocess
import sys

import numpy as np
import pytest

import quadturn

GRID = dict(strategy="lateral_force", propulsion=(300, 700, 3), intensity=(0, 200, 2), axial_shift=[0.4, 1])


@pytest.fixture(scope="module")
def whole():
    return quadturn.sweep(**GRID)


def test_a_sweep_result_is_a_mapping_of_columns_and_a_table():
    pandas = pytest.importorskip("pandas")
    r = quadturn.sweep(strategy="bending", propulsion=(300, 600, 2), intensity=(0, 0.5, 2), axial_shift=1)
    from collections.abc import Mapping

    assert isinstance(r, Mapping) and list(r) == r.columns and len(r) == len(r.columns)
    df = pandas.DataFrame(r)
    assert df.shape == (4, 35) and list(df.columns) == r.columns
    assert df["cell"].dtype == np.int64 and df["strides_RH"].dtype == np.int64 and df["stable"].dtype == bool
    rows = np.asarray(r)
    assert rows.shape == (4,) and rows.dtype.names == tuple(r.columns)
    assert (rows["propulsion"] == r["propulsion"]).all() and rows["cell"].dtype == np.int64
    with pytest.raises(KeyError, match="no column 'speeed': the columns are cell, propulsion"):
        r["speeed"]
    back = pickle.loads(pickle.dumps(r))
    assert type(back) is quadturn.SweepResult and back.to_csv() == r.to_csv() and back.label == r.label


def test_shards_merge_back_to_the_whole_sweep_with_the_clis_checks(whole, tmp_path):
    parts = [quadturn.sweep(**GRID, shard=(k, 3)) for k in (1, 2, 3)]
    merged = quadturn.merge(reversed(parts))
    assert merged.to_csv() == whole.to_csv(), "byte for byte the unsharded file"
    assert merged.label == whole.label and all(np.array_equal(merged[c], whole[c], equal_nan=merged[c].dtype == np.float64) for c in whole)
    # From files too, as `quadturn sweep --shard` or to_csv(path) wrote them; and to a file.
    paths = [tmp_path / f"s{k}.csv" for k in (1, 2, 3)]
    for p, part in zip(paths, parts):
        part.to_csv(p)
    out = tmp_path / "merged.csv"
    assert quadturn.merge(paths, out=out).to_csv() == out.read_text() == whole.to_csv()
    # A missing shard, a shard twice, another sweep's shard: refused, naming it.
    with pytest.raises(ValueError, match=r"missing shard 2/3 of the sweep"):
        quadturn.merge([parts[0], parts[2]])
    with pytest.raises(ValueError, match=r"shards\[2\]: shard 1/3 given twice"):
        quadturn.merge([parts[0], parts[1], parts[0]])
    other = quadturn.sweep(**{**GRID, "axial_shift": [0.4, 0.8]}, shard=(2, 3))
    with pytest.raises(ValueError, match=r"shards\[1\]: a shard of another sweep"):
        quadturn.merge([parts[0], other, parts[2]])
    # An edited file, as a hand concatenation of rows would make.
    text = paths[1].read_text().splitlines(keepends=True)
    paths[1].write_text("".join(text[:-1]))
    with pytest.raises(ValueError, match=r"s2.csv: truncated: \d+ rows where its identity line says \d+"):
        quadturn.merge(paths)
    with pytest.raises(ValueError, match=r"missing shards"):
        quadturn.merge([])


def test_shards_run_on_a_process_pool_and_come_back_merged(whole):
    # The spawn start method: safe with any library's threads (and the default on macOS).
    with concurrent.futures.ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("spawn")) as pool:
        merged = quadturn.sweep(**GRID, shards=3, executor=pool)
    assert merged.to_csv() == whole.to_csv()
    with pytest.raises(ValueError, match=r"^invalid shards = 0: valid range is a whole number from 1 to 100000$"):
        quadturn.sweep(**GRID, shards=0, executor=concurrent.futures.ThreadPoolExecutor(1))
    with pytest.raises(ValueError, match=r"^invalid executor = None: valid range is an object with submit"):
        quadturn.sweep(**GRID, shards=2)


def test_the_shards_example_runs():
    example = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python" / "shards.py"
    out = subprocess.run([sys.executable, str(example), "--grid", "3", "--shards", "2"], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("process pool: 9 cells in 2 shards, ")


def test_shards_run_on_a_dask_cluster_when_dask_is_installed(whole):
    distributed = pytest.importorskip("distributed")
    with distributed.Client(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as client:
        merged = quadturn.sweep(**GRID, shards=3, executor=client)
    assert merged.to_csv() == whole.to_csv()


def test_the_wheel_installs_the_quadturn_command(cli):
    script = pathlib.Path(sys.executable).with_name("quadturn.exe" if os.name == "nt" else "quadturn")
    assert script.exists() or shutil.which("quadturn"), "the console script of the wheel"
    command = str(script) if script.exists() else "quadturn"
    out = subprocess.run([command, "--version"], capture_output=True, text=True)
    assert (out.returncode, out.stdout) == (0, f"quadturn {quadturn.__version__}\n")
    # The same command line as the native binary: its help and a run's JSON, byte for byte.
    assert subprocess.run([command, "--help"], capture_output=True, text=True).stdout == cli("--help")
    args = ["run", "--propulsion", "330", "--lateral-force", "100", "--axial-shift", "1", "--json"]
    assert subprocess.run([command, *args], capture_output=True, text=True).stdout == cli(*args)
    bad = subprocess.run([sys.executable, "-m", "quadturn", "run", "--propulsoin", "330"], capture_output=True, text=True)
    assert bad.returncode == 2 and "did you mean --propulsion?" in bad.stderr


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="manylinux is Linux's")
def test_the_installed_wheel_is_portable():
    # ./build.sh test installs the wheel ./build.sh wheel builds: abi3 for CPython 3.9 on, and
    # manylinux2014 (glibc 2.17), not this machine's linux_x86_64.
    wheel = importlib.metadata.distribution("quadturn").read_text("WHEEL") or ""
    tags = {line.split(": ", 1)[1] for line in wheel.splitlines() if line.startswith("Tag: ")}
    assert tags and all(t.startswith("cp39-abi3-manylinux") for t in tags), tags
    assert any("manylinux_2_17" in t or "manylinux2014" in t for t in tags), tags


def test_the_stubs_pass_mypy_stubtest(tmp_path):
    pytest.importorskip("mypy")
    out = subprocess.run([sys.executable, "-m", "mypy.stubtest", "quadturn"], capture_output=True, text=True, cwd=tmp_path)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "Success: no issues found" in out.stdout
