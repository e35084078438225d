#!/usr/bin/env python3
"""Sets GP configurations side by side at an equal number of trials (issue 16, docs/RESULTS.md "GP against
the human design").

    python3 bench/compare_gp.py [--at N] NAME=DIR [NAME=DIR ...]

Each DIR is a `snakebot experiment sidewinding` directory (its runs.csv and runs/run_*/history.csv). For
each configuration it prints one Markdown row: the runs, the mean and range of the best-of-run fitness,
the same re-checked at the fine step (runs.csv fitness_fine_step: 40 sub-steps, or 4x the run's if finer), the sidewinders
(heading >= 60 deg) and how many of them are travelling waves rather than rolling arcs (joint_spread_rad >= 0.05,
experiment/runs.h kUnisonSpread), the trials a run spent (history.csv `evaluations`, which counts the local search's
trials too, docs/GP.md "Beyond Table 1"), and the mean best so far once a run has spent N trials (--at;
default: the fewest trials any run of any configuration spent), so that configurations that spend extra
trials per generation are compared at the same cost.
"""
import argparse
import csv
import os
import statistics
import sys


UNISON_SPREAD = 0.05  # rad: experiment/runs.h kUnisonSpread, below which a gait is a rolling arc


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def curve(history):
    """(cumulative trials, best so far) after each generation."""
    spent, best, points = 0, 0.0, []
    for row in history:
        spent += int(row["evaluations"])
        best = max(best, float(row["best"]))
        points.append((spent, best))
    return points


def best_at(points, trials):
    best = 0.0
    for spent, b in points:
        if spent > trials:
            break
        best = b
    return best


def mean_range(values, digits=2):
    if not values:
        return "n/a"
    if len(values) == 1:
        return f"{values[0]:.{digits}f}"
    return f"{statistics.mean(values):.{digits}f} ({min(values):.{digits}f}–{max(values):.{digits}f})"


def load(directory):
    runs = read_csv(os.path.join(directory, "runs.csv"))
    out = []
    for r in runs:
        history = read_csv(os.path.join(directory, r["run"], "history.csv"))
        out.append({
            "best": float(r["best_fitness"]),
            "fine": float(r["fitness_fine_step"]) if r.get("fitness_fine_step") else None,
            "sidewinds": r["sidewinding"] == "yes",
            "wave": r["sidewinding"] == "yes" and float(r.get("joint_spread_rad") or 0) >= UNISON_SPREAD,
            "curve": curve(history),
        })
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--at", type=int, default=None, help="compare the best so far at this many trials")
    parser.add_argument("configs", nargs="+", metavar="NAME=DIR")
    args = parser.parse_args()
    loaded = []
    for spec in args.configs:
        if "=" not in spec:
            sys.exit(f"compare_gp: {spec}: expected NAME=DIR")
        name, directory = spec.split("=", 1)
        try:
            loaded.append((name, load(directory)))
        except (OSError, KeyError, ValueError) as e:
            sys.exit(f"compare_gp: {directory}: {e}")
    at = args.at or min(run["curve"][-1][0] for _, runs in loaded for run in runs)
    print(f"| configuration | runs | best-of-run, mean (range) | at the fine step | sideways (waves / rolling arcs) |"
          f" trials per run | best so far at {at} trials |")
    print("|---|---|---|---|---|---|---|")
    for name, runs in loaded:
        fine = [r["fine"] for r in runs if r["fine"] is not None]
        trials = [r["curve"][-1][0] for r in runs]
        print(f"| {name} | {len(runs)} | {mean_range([r['best'] for r in runs])} | {mean_range(fine)} |"
              f" {sum(r['sidewinds'] for r in runs)}/{len(runs)} ({sum(r['wave'] for r in runs)} /"
              f" {sum(r['sidewinds'] and not r['wave'] for r in runs)}) | {mean_range(trials, 0)} |"
              f" {mean_range([best_at(r['curve'], at) for r in runs])} |")


if __name__ == "__main__":
    main()
