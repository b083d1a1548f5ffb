#!/usr/bin/env python3
"""Tables of `loong sim --profile` CSVs: per-phase median / p99 / mean over all cycles, and the
cycles at or above the campaign's p99 of compute_ms by cause (the phase with the largest share).
  python3 scripts/cycle_profile_table.py PROFILE.csv [PROFILE.csv ...]   (pooled)"""
import csv
import sys

GROUPS = {  # cause -> phases; the front-end modules are kept apart, the rest grouped
    "map insert": ["map_insert"],
    "observed rays": ["ray_queue", "ray_trace"],
    "A*": ["astar"],
    "shorten": ["shorten"],
    "corridors": ["corridors"],
    "waypoints+MLP+MINCO+ref": ["waypoints", "allocation", "minco", "reference"],
    "observed length": ["observed"],
    "QP prepare": ["qp_prepare"],
    "QP feedback": ["qp_feedback"],
    "other": ["other"],
}


def pct(v, q):
    v = sorted(v)
    if not v:
        return 0.0
    i = q * (len(v) - 1)
    lo = int(i)
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (v[hi] - v[lo]) * (i - lo)


def main(paths):
    rows = []
    for p in paths:
        with open(p) as f:
            rows += [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    c = [r["compute_ms"] for r in rows]
    p99 = pct(c, 0.99)
    frames = [r for r in rows if r["frame"]]
    print(f"cycles {len(rows)} (with a LiDAR frame {len(frames)}), compute mean "
          f"{sum(c) / len(c):.3f} ms, median {pct(c, 0.5):.3f}, p99 {p99:.3f}, max {max(c):.3f}")
    print(f"frame cycles: mean {sum(r['compute_ms'] for r in frames) / max(1, len(frames)):.3f} ms;"
          f" other cycles mean "
          f"{sum(r['compute_ms'] for r in rows if not r['frame']) / max(1, len(rows) - len(frames)):.3f}")
    print("\n| component | median [ms] | p99 [ms] | mean [ms] | mean in p99 cycles [ms] |")
    print("|---|---|---|---|---|")
    top = [r for r in rows if r["compute_ms"] >= p99]
    for g, ph in GROUPS.items():
        v = [sum(r[x] for x in ph) for r in rows]
        t = [sum(r[x] for x in ph) for r in top]
        print(f"| {g} | {pct(v, 0.5):.3f} | {pct(v, 0.99):.3f} | {sum(v) / len(v):.3f} | "
              f"{sum(t) / max(1, len(t)):.3f} |")
    for k in ["qp_iterations", "astar_expansions", "rays_traced", "corridors_built"]:
        v = [r[k] for r in rows]
        t = [r[k] for r in top]
        print(f"| {k} (count) | {pct(v, 0.5):.0f} | {pct(v, 0.99):.0f} | {sum(v) / len(v):.1f} | "
              f"{sum(t) / max(1, len(t)):.1f} |")
    print(f"\ncycles >= p99 ({p99:.3f} ms): {len(top)}, with a frame "
          f"{sum(1 for r in top if r['frame'])}")
    causes = {}
    for r in top:
        g = max(GROUPS, key=lambda g: sum(r[x] for x in GROUPS[g]))
        causes[g] = causes.get(g, 0) + 1
    print("| dominant component | share of p99 cycles |")
    print("|---|---|")
    for g, n in sorted(causes.items(), key=lambda x: -x[1]):
        print(f"| {g} | {100.0 * n / len(top):.0f} % ({n}) |")


if __name__ == "__main__":
    main(sys.argv[1:])
