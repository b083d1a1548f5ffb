#!/usr/bin/env python3
"""Markdown table of a scripts/campaigns.sh folder: one row per campaign and sensor, the paper's
columns (success, average and peak speed, flight time, compute per cycle) beside the paper's
numbers, and the failures by cause. Reads only the `loong sim --json` files."""
import json
import os
import sys

PAPER = {  # LOONG paper, Tables II and III (success, avg speed, avg peak, flight time)
    "super_fmax33": "10/10, 26.89 / 42.77 m/s, 3.72 s",
    "super_fmax25": "10/10, 22.10 / 33.15 m/s, 4.64 s",
    "forest_high_speed": "6/10, 13.63 m/s",
    "forest_dense": "10/10, 6.94 m/s",
}
ROWS = ["empty_frontend", "empty_straight", "super_fmax33", "super_fmax25",
        "forest_high_speed", "forest_dense", "time_critical"]


def trials_of(path):
    if os.path.isdir(path):
        out = []
        for name in sorted(os.listdir(path)):
            if name.endswith(".json"):
                with open(os.path.join(path, name)) as f:
                    d = json.load(f)
                out += [(t, d) for t in d["per_trial"]]
        return out
    if os.path.exists(path + ".json"):
        with open(path + ".json") as f:
            d = json.load(f)
        return [(t, d) for t in d["per_trial"]]
    return []


def mean(xs):
    return sum(xs) / len(xs) if xs else float("nan")


def main():
    out, sensors = sys.argv[1], sys.argv[2:]
    print("| campaign | sensor | success | avg / peak speed [m/s] | flight time [s] | "
          "compute mean / p99 [ms] | min clearance [m] | corridor-outside cycles | failures | paper |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for row in ROWS:
        for sensor in sensors:
            ts = trials_of(os.path.join(out, sensor, row))
            if not ts:
                continue
            ok = [t for t, _ in ts if t["success"]]
            fails = {}
            for t, _ in ts:
                if not t["success"]:
                    key = (t.get("failure") or {}).get("cause") or t["outcome"]
                    fails[key] = fails.get(key, 0) + 1
            clear = [t["min_clearance"] for t, _ in ts if t.get("min_clearance") is not None]
            print("| {} | {} | {}/{} | {:.2f} / {:.2f} | {:.2f} | {:.2f} / {:.2f} | {} | {} | {} | {} |".format(
                row, sensor, len(ok), len(ts),
                mean([t["avg_speed"] for t in ok]), mean([t["peak_speed"] for t in ok]),
                mean([t["flight_time"] for t in ok]),
                mean([t["compute_ms_mean"] for t, _ in ts]), max(t["compute_ms_p99"] for t, _ in ts),
                "{:.3f}".format(min(clear)) if clear else "-",
                sum(t["corridor_violations"] for t, _ in ts),
                ", ".join("{} {}".format(k, v) for k, v in sorted(fails.items())) or "-",
                PAPER.get(row, "-")))


def empty_unseen(out, sensors):
    """Front end vs straight reference on the empty_unseen missions: flight-time ratios."""
    for sensor in sensors:
        d = os.path.join(out, sensor, "empty_unseen")
        if not os.path.isdir(d):
            continue
        print()
        print("| empty-world mission ({}) | front end [s] | straight [s] | ratio |".format(sensor))
        print("|---|---|---|---|")
        i = 0
        while os.path.exists(os.path.join(d, "frontend_{}.json".format(i))):
            f = trials_of(os.path.join(d, "frontend_{}".format(i)))[0][0]
            s = trials_of(os.path.join(d, "straight_{}".format(i)))[0][0]
            ok = f["success"] and s["success"]
            print("| {} | {:.2f}{} | {:.2f} | {} |".format(
                i, f["flight_time"], "" if f["success"] else " ({})".format(f["outcome"]),
                s["flight_time"], "{:.3f}".format(f["flight_time"] / s["flight_time"]) if ok else "-"))
            i += 1


if __name__ == "__main__":
    main()
    empty_unseen(sys.argv[1], sys.argv[2:])
