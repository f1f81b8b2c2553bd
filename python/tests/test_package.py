"""The package itself: the parameter table, the stubs, the Fig. 8 example."""

import ast
import csv
import pathlib
import subprocess
import sys

import pytest

import quadturn
from quadturn import _quadturn

REPO = pathlib.Path(__file__).resolve().parents[2]
PACKAGE = pathlib.Path(quadturn.__file__).parent


def test_the_parameter_table_is_the_clis(cli):
    help_text = cli("--help")
    rows = quadturn.parameters()
    assert [p["name"] for p in rows][:5] == ["propulsion", "bending", "lateral_force", "lateral_shift", "axial_shift"]
    for p in rows:
        assert p["name"] == p["cli_name"].replace("-", "_")
        assert {"symbol", "unit", "default", "range", "meaning", "min", "max", "group"} <= set(p)
        line = next(l for l in help_text.splitlines() if l.startswith(f"  --{p['cli_name']} "))
        assert p["meaning"] in line and f"({p['symbol']}), range {p['range']}," in line, line
    # Every default is a valid value.
    quadturn.run(**{p["name"]: p["default"] for p in rows})


def test_strategies_carry_the_papers_maxima():
    assert [(s["name"], s["max"], s["unit"]) for s in quadturn.strategies()] == [("bending", 2, "rad"), ("lateral_force", 500, "dyn"), ("lateral_shift", 0.99, "cm")]


def stub_names(tree):
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
    return names


def test_the_stubs_describe_the_native_module():
    tree = ast.parse((PACKAGE / "_quadturn.pyi").read_text())
    native = {n for n in dir(_quadturn) if not n.startswith("_")}
    assert stub_names(tree) == native
    cls = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "Simulation")
    stubbed = {n.name for n in cls.body if isinstance(n, ast.FunctionDef) and not n.name.startswith("_")}
    assert stubbed == {n for n in dir(quadturn.Simulation) if not n.startswith("_")}
    assert (PACKAGE / "py.typed").exists()
    assert set(quadturn.__all__) <= set(dir(quadturn))


def test_reproduce_fig8_gives_the_clis_fig8(cli, tmp_path):
    # `quadturn figures --grid 4` sweeps Fig. 6's cells (a 4 x 4 grid per strategy and axial
    # shift, every cell in fig6_cells.csv); the example's envelope of them is the CLI's, value for
    # value. (The CLI's fig8.csv further keeps only points that hold with every protocol phase
    # doubled, its confirmed maxima.)
    cli("figures", "--out", tmp_path / "cli", "--grid", 4)
    out = subprocess.run(
        [sys.executable, str(REPO / "examples" / "python" / "reproduce_fig8.py"), "--grid", "4", "--out", str(tmp_path / "py")],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stderr
    titles = {s["cli_name"]: s["title"] for s in quadturn.strategies()}
    best = {}
    # The figures' files start with their run's identity line, a comment.
    for r in csv.DictReader(l for l in open(tmp_path / "cli" / "fig6_cells.csv") if not l.startswith("#")):
        if r["steady"] != "true" or float(r["curvature"]) <= 0:
            continue
        key = (titles[r["strategy"]], (int(float(r["speed"]) // quadturn.FIGURE_SPEED_BIN) + 0.5) * quadturn.FIGURE_SPEED_BIN)
        best[key] = max(best.get(key, 0.0), float(r["curvature"]))
    expected = sorted((t, "best axial shift", v, k) for (t, v), k in best.items())
    got = sorted((r["strategy"], r["axial_shift"], float(r["speed_bin_centre"]), float(r["max_curvature"])) for r in csv.DictReader(open(tmp_path / "py" / "fig8.csv")))
    assert got == expected and len(expected) > 10
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        assert "wrote the CSV only" in out.stdout and not (tmp_path / "py" / "fig8.png").exists()
    else:
        assert (tmp_path / "py" / "fig8.png").stat().st_size > 10_000


def test_the_readme_examples_run(capsys):
    text = (REPO / "README.md").read_text()
    section = text.split("\n## Python\n", 1)[1].split("\n## ", 1)[0]
    blocks = [b.split("```", 1)[0] for b in section.split("```python\n")[1:]]
    assert len(blocks) == 2
    scope = {}
    for block in blocks:
        exec(compile(block, "README.md", "exec"), scope)
    printed = capsys.readouterr().out.splitlines()
    # The first line printed is the one the README shows.
    assert printed[0] == section.split("print(", 1)[1].split("# ", 1)[1].split("\n", 1)[0].strip()
    sim = scope["sim"]
    assert sim.failure is None and abs(sim.state["yaw"] - 0.5) < 0.05
