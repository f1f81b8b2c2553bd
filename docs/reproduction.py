#!/usr/bin/env python3
"""Numbers quoted in docs/REPRODUCTION.md, computed from `quadturn figures --out DIR` output.

    python3 docs/reproduction.py docs/figures
"""
import csv
import sys
from collections import defaultdict

d = sys.argv[1] if len(sys.argv) > 1 else "docs/figures"
# A sweep file's identity line ("# quadturn-sweep ...") is not a row.
rows = lambda f: list(csv.DictReader(line for line in open(f"{d}/{f}") if not line.startswith("#")))
num = lambda x: float(x) if x not in ("", None) else None


def steady(r):
    # The model's verdict (metrics::steady_curvature): stable, gait-locked, within the spread
    # rule, from a straight baseline. Read, not recomputed: one source of truth.
    return r["steady"] == "true"


print("## Confirmed maxima (maxima.csv): grid maximum -> confirmed and refined")
maxima = rows("maxima.csv")
for r in maxima:
    held = f"a = {r['axial_shift_held']} cm" if r["axial_shift_held"] else "a free"
    print(f"{r['figure']} {r['subject']} {r['band_lo']}-{r['band_hi']} cm/s, {held}: {float(r['grid_curvature']):.3f} -> {float(r['curvature']):.3f} "
          f"(settle x10 {float(r['settled_curvature']):.3f}) at {float(r['speed']):.1f} cm/s, F0 {float(r['propulsion']):.0f}, bending {float(r['bending']):.3f}, "
          f"lateral force {float(r['lateral_force']):.0f}, lateral shift {float(r['lateral_shift']):.3f}, a {float(r['axial_shift']):.2f}; "
          f"fore/hind ratio {float(r['duty_ratio_fore']):.2f}/{float(r['duty_ratio_hind']):.2f}; {r['rounds']} rounds, converged {r['converged']}")
best_single = {}
for r in maxima:
    if r["figure"] == "fig8":
        best_single[r["subject"]] = max(best_single.get(r["subject"], 0), float(r["curvature"]))
print(f"best single strategy (any band, refined): { {k: round(v, 3) for k, v in best_single.items()} }")
for r in maxima:
    if r["figure"] == "fig9":
        a, b = r["subject"].replace(" mixed", "").split("+")
        single = max(best_single.get(a, 0), best_single.get(b, 0))
        print(f"{r['subject']}: refined envelope peak {float(r['curvature']):.3f} vs the better of its singles {single:.3f}: "
              f"{'beats it' if float(r['curvature']) > single else 'does not beat it'} by {float(r['curvature']) - single:+.3f}")

print("\n## Steady cells (stable, gait-locked, within the spread rule, from a straight baseline)")
for f in ("fig6_cells.csv", "fig9_cells.csv"):
    rs = rows(f)
    stable = [r for r in rs if r["stable"] == "true"]
    locked = [r for r in stable if r["gait_locked"] == "true"]
    base = [r for r in stable if r["straight_baseline"] == "true"]
    st = [r for r in rs if steady(r)]
    print(f"{f}: {len(rs)} cells, {len(stable)} stable, {len(locked)} gait-locked, {len(base)} from a straight baseline, {len(st)} steady")


print("## Fig. 8: best strategy per speed bin (max steady curvature, 1/cm)")
f8 = defaultdict(dict)
for r in rows("fig8.csv"):
    f8[float(r["speed_bin_centre"])][r["strategy"]] = float(r["max_curvature"])
for lo, hi, name in [(0, 5, "low"), (5, 15, "medium"), (15, 40, "high")]:
    wins = defaultdict(int)
    for v, by in sorted(f8.items()):
        if lo <= v < hi and by:
            wins[max(by, key=by.get)] += 1
    best = {s: max((k for v, by in f8.items() if lo <= v < hi for t, k in by.items() if t == s), default=0) for s in ("Body bending", "Lateral force", "Lateral shift")}
    print(f"{name} ({lo}-{hi} cm/s): bins won {dict(wins)}; largest {({k: round(v, 3) for k, v in best.items()})}")

print("\n## Fig. 6: largest curvature per axial shift, by speed range")
f6 = defaultdict(lambda: defaultdict(list))
for r in rows("fig6.csv"):
    f6[r["strategy"]][float(r["axial_shift"])].append((float(r["speed_bin_centre"]), float(r["max_curvature"])))
for s, by in f6.items():
    for lo, hi in [(0, 5), (5, 15), (15, 40), (0, 42)]:
        line = {a: round(max((k for v, k in pts if lo <= v < hi), default=0), 3) for a, pts in sorted(by.items())}
        print(f"{s} {lo}-{hi} cm/s: {line}")

print("\n## Fig. 9: pairs (envelope vs the pair's single strategies s = 1 and s = 0)")
f9 = defaultdict(lambda: defaultdict(list))
for r in rows("fig9.csv"):
    f9[r["pair"]][r["s"]].append((float(r["speed_bin_centre"]), float(r["max_curvature"])))
for p, by in f9.items():
    env = dict(by["envelope"])
    one, zero = dict(by["1"]), dict(by["0"])
    peak = max(env.items(), key=lambda x: x[1])
    single_peak = max(list(one.values()) + list(zero.values()))
    above = sum(1 for v, k in env.items() if k > max(one.get(v, 0), zero.get(v, 0)) + 1e-9)
    wide = lambda pts, thr: sorted(v for v, k in pts.items() if k >= thr)
    thr = 0.15
    print(f"{p}: envelope peak {peak[1]:.3f} at {peak[0]} cm/s; best single {single_peak:.3f}; bins where the pair beats both singles {above}/{len(env)}; "
          f"bins >= {thr}: pair {wide(env, thr)}, s=1 {wide(one, thr)}, s=0 {wide(zero, thr)}")

print("\n## Fig. 10: duty ratios against curvature")
f10 = defaultdict(list)
for r in rows("fig10.csv"):
    f10[r["strategy"]].append((float(r["curvature"]), float(r["duty_ratio_fore"]), float(r["duty_ratio_hind"])))
for s, pts in f10.items():
    n = len(pts)
    fore_above = sum(1 for k, f, h in pts if f > 1)
    def bucket(lo, hi):
        sel = [(f, h) for k, f, h in pts if lo <= k < hi]
        if not sel:
            return None
        sel.sort(key=lambda x: x[1])
        fm = sorted(f for f, h in sel)[len(sel) // 2]
        hm = sel[len(sel) // 2][1]
        return (len(sel), round(fm, 3), round(hm, 3))
    buckets = {f"{lo}-{hi}": bucket(lo, hi) for lo, hi in [(0.0, 0.025), (0.025, 0.05), (0.05, 0.1), (0.1, 0.15), (0.15, 0.25), (0.25, 0.5)]}
    hind_over_fore = sum(1 for k, f, h in pts if h > f and k > 0.08)
    print(f"{s}: {n} steady turns, fore ratio > 1 in {fore_above}; (count, median fore, median hind) by curvature {buckets}; hind > fore above 0.08/cm: {hind_over_fore}")

print("\n## Fig. 11 D: inner hind (LH) and inner fore (LF) swing overlap")
f11 = defaultdict(list)
for r in rows("fig11.csv"):
    f11[(r["panel"], r["limb"])].append((float(r["touchdown"]), float(r["liftoff"]) if r["liftoff"] else None))
for panel in "ABCD":
    def swings(limb):
        st = sorted(f11[(panel, limb)])
        return [(st[i][1], st[i + 1][0]) for i in range(len(st) - 1) if st[i][1] is not None]
    lh, lf = swings("LH"), swings("LF")
    overlap = sum(max(0.0, min(b1, b2) - max(a1, a2)) for a1, b1 in lh for a2, b2 in lf)
    swing = sum(b - a for a, b in lh)
    print(f"panel {panel}: LH swing {swing:.3f} s, overlapping LF swing {overlap:.3f} s ({100 * overlap / swing if swing else 0:.0f}% of LH swing)")
