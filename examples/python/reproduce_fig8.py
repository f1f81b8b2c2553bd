#!/usr/bin/env python3
"""Regenerate the paper's Fig. 8 from Python: no turning strategy is best at every speed.

For each strategy (body bending, lateral force, lateral shift), sweep propulsion x intensity
(0 to the paper's maximum) x the eight axial shifts of Fig. 6, then take the largest steady
left-turn curvature in 2 cm/s bins of measured speed, over every axial shift (the best one at
each speed). Steadiness is the model's verdict (the sweep's ``steady_curvature`` column).

    pip install ./python            # once, from the repository root
    python examples/python/reproduce_fig8.py [--grid N] [--out DIR]

Writes DIR/fig8.csv (strategy, axial_shift, speed_bin_centre, max_curvature: the columns of
``quadturn figures``' fig8.csv) and, when matplotlib is installed, DIR/fig8.png. The default
grid, 20 x 20 cells per strategy and axial shift, is that of ``quadturn figures`` (whose Fig. 8
uses half its --grid of 40), and its envelope of the same cells (fig6_cells.csv) value for value.
``quadturn figures`` then keeps only the points that hold with every protocol phase doubled (its
confirmed maxima, docs/MODEL.md), so its fig8.csv can have fewer. It takes a few seconds on two
cores (RAYON_NUM_THREADS caps the threads).
"""

import argparse
import csv
import math
import os
import sys
import time

import quadturn


def envelope(result):
    """Largest steady left-turn curvature (1/cm) per speed bin, as {bin centre (cm/s): value}."""
    width = quadturn.FIGURE_SPEED_BIN
    best = {}
    for v, k in zip(result["speed"].tolist(), result["steady_curvature"].tolist()):
        if math.isnan(v) or math.isnan(k) or k <= 0:
            continue
        b = math.floor(v / width)
        if k > best.get(b, -math.inf):
            best[b] = k
    return {(b + 0.5) * width: best[b] for b in sorted(best)}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--grid", type=int, default=20, help="propulsion and intensity values per strategy and axial shift (default 20)")
    parser.add_argument("--out", default=".", help="directory for fig8.csv and fig8.png (default: here)")
    args = parser.parse_args(argv)
    if not 2 <= args.grid <= 1000:
        parser.error(f"invalid grid = {args.grid}: valid range is [2, 1000]")
    os.makedirs(args.out, exist_ok=True)

    lo, hi = quadturn.FIGURE_PROPULSION
    curves = {}
    start = time.perf_counter()
    for s in quadturn.strategies():
        result = quadturn.sweep(
            strategy=s["name"],
            propulsion=(lo, hi, args.grid),
            intensity=(0, s["max"], args.grid),
            axial_shift=quadturn.FIGURE_AXIAL_SHIFTS,
        )
        curves[s["title"]] = envelope(result)
        print(f"{s['title']}: {len(result)} cells, {int(result['stable'].sum())} stable", file=sys.stderr)
    print(f"swept in {time.perf_counter() - start:.1f} s", file=sys.stderr)

    csv_path = os.path.join(args.out, "fig8.csv")
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["strategy", "axial_shift", "speed_bin_centre", "max_curvature"])
        for title, points in curves.items():
            for speed, k in points.items():
                w.writerow([title, "best axial shift", repr(speed), repr(k)])
    print(f"wrote {csv_path}")

    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed (pip install matplotlib): wrote the CSV only")
        return 0
    fig, ax = plt.subplots(figsize=(8, 5))
    for title, points in curves.items():
        ax.plot(list(points), list(points.values()), marker="o", linewidth=2, label=title)
    ax.set_xlabel("speed (cm/s)")
    ax.set_ylabel("max steady curvature (1/cm)")
    ax.set_title("Fig. 8 (regenerated from Python): no strategy is best at every speed")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend()
    png_path = os.path.join(args.out, "fig8.png")
    fig.savefig(png_path, dpi=120, bbox_inches="tight")
    print(f"wrote {png_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
