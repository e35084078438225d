#!/usr/bin/env python3
"""Sets GP configurations and the serpenoid optimizer side by side at an equal number of trials (issue 16,
docs/RESULTS.md "GP against the human design").

    python3 bench/compare_gp.py [--at N] [--level F] [--plot FILE.svg] NAME=DIR[,DIR...] [NAME=DIR ...]

Several directories joined by commas are one configuration, their runs pooled (e.g. optimizer seeds run as
separate experiments, `--seed K --optimizer-seeds 1`). Each DIR is a `snakebot experiment sidewinding`
directory (its runs.csv and runs/run_*/history.csv) or a
`snakebot experiment serpenoid --search optimizer|both` one (optimizer_seeds.csv, optimizer_curve.csv: each
optimizer seed counts as a run, its trials one by one). An experiment still in progress has no runs.csv; then
its finished runs (runs/run_*/stopped.json) are read from their best.json and history.csv, without the
fine-step re-check, which only the finished experiment's runs.csv holds.

For each configuration it prints one Markdown row: the runs, the mean and range of the best-of-run fitness,
the same re-checked at the fine step (runs.csv fitness_fine_step: 40 sub-steps, or 4x the run's if finer), the sidewinders
(heading >= 60 deg) and how many of them are travelling waves rather than rolling arcs (joint_spread_rad >= 0.05,
experiment/runs.h kUnisonSpread; a serpenoid is always a wave; "?" where runs.csv is not written yet), the trials a
run spent (history.csv `evaluations`, which counts the local search's trials too, docs/GP.md "Beyond Table 1"),
and the mean best so far once a run has spent N trials (--at; default: the fewest trials any run of any
configuration spent), so that configurations that spend extra trials per generation are compared at the same
cost. With --level F (e.g. the tuned serpenoid's fitness) a last column gives the trials a run spent until its
best so far first reached F: the mean over the runs that reached it, and how many did.

With --plot FILE.svg it also draws the curves (gnuplot, Debian gnuplot-nox): for each configuration the mean
over its runs of the best so far against the trials spent, a run that stopped holding its last best (it spends
no more trials and finds nothing more), drawn as far as its longest run went.
"""
import argparse
import bisect
import csv
import json
import os
import statistics
import subprocess
import sys


UNISON_SPREAD = 0.05  # rad: experiment/runs.h kUnisonSpread, below which a gait is a rolling arc
SIDEWINDING_HEADING = 60  # deg: experiment/runs.h kSidewindingHeading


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
    """The best so far once `trials` have been spent (0 before the first point); points in increasing trials."""
    k = bisect.bisect_right([spent for spent, _ in points], trials)
    return points[k - 1][1] if k else 0.0


def mean_curve(runs):
    """(trials, mean over the runs of the best so far) at every trial count where some run's best so far
    changes, up to the longest run; a run that ended holds its last best."""
    spents = [[spent for spent, _ in r["curve"]] for r in runs]
    xs = sorted({spent for s in spents for spent in s})
    out = []
    for x in xs:
        total = 0.0
        for r, s in zip(runs, spents):
            k = bisect.bisect_right(s, x)
            total += r["curve"][k - 1][1] if k else 0.0
        out.append((x, total / len(runs)))
    # Only the points where the mean changes, and the last: the same step line with far fewer points.
    kept = [p for i, p in enumerate(out) if i == 0 or i == len(out) - 1 or p[1] != out[i - 1][1]]
    return kept


def gnuplot_quote(text):
    return "'" + text.replace("'", "''") + "'"


def plot_script(loaded, svg_path):
    """The gnuplot script of the curves: one step line per configuration, data inline."""
    lines = [
        "set terminal svg size 820,560 noenhanced font 'Helvetica,12' background rgb 'white'",
        f"set output {gnuplot_quote(svg_path)}",
        "set xlabel 'trials spent (a run of Table 1: up to 6,200)'",
        "set ylabel 'best fitness so far, mean over the runs'",
        "set key below box",
        "set bmargin 11",  # the key under the x label (gnuplot underestimates its height in SVG)
        "set grid ytics lc rgb '#dddddd'",
        "set yrange [0:*]",
        "set xrange [0:*]",
    ]
    plots = []
    for i, (name, runs) in enumerate(loaded):
        lines.append(f"$c{i} << EOD")
        lines += [f"{x} {y:.6g}" for x, y in mean_curve(runs)]
        lines.append("EOD")
        plots.append(f"$c{i} using 1:2 with steps lw 2 title {gnuplot_quote(f'{name} ({len(runs)} runs)')}")
    lines.append("plot " + ", \\\n     ".join(plots))
    return "\n".join(lines) + "\n"


def gnuplot_message(stderr):
    """gnuplot's complaint on one line: without its echo of the script line and the caret under it."""
    lines = [line.strip() for line in stderr.splitlines()]
    kept = [line for line in lines if line and not line.startswith("gnuplot>") and line != "^"]
    return "; ".join(" ".join(line.split()) for line in kept) or "no message"


def plot(loaded, svg_path):
    """Draws the curves into svg_path, whole or not at all (gnuplot writes a temporary file, renamed when it
    succeeds); gnuplot's own message on failure."""
    partial = svg_path + ".partial"
    try:
        done = subprocess.run(["gnuplot"], input=plot_script(loaded, partial), text=True, capture_output=True)
    except OSError as e:
        raise RuntimeError(f"gnuplot cannot be started ({e}); Debian: gnuplot-nox") from e
    if done.returncode != 0 or not os.path.exists(partial):
        if os.path.exists(partial):
            os.remove(partial)
        raise RuntimeError(f"gnuplot failed: {gnuplot_message(done.stderr)}")
    os.replace(partial, svg_path)


def mean_range(values, digits=2):
    if not values:
        return "n/a"
    if len(values) == 1:
        return f"{values[0]:.{digits}f}"
    return f"{statistics.mean(values):.{digits}f} ({min(values):.{digits}f}–{max(values):.{digits}f})"


def load_optimizer(directory):
    """Each optimizer seed as a run: its fittest trial, re-checked at the fine step, and its curve."""
    curves = {}
    for row in read_csv(os.path.join(directory, "optimizer_curve.csv")):
        curves.setdefault(row["seed"], []).append((int(row["trial"]), float(row["best_so_far"])))
    return [{
        "best": float(r["best_fitness"]),
        "fine": float(r["fitness_fine_step"]),
        "sidewinds": float(r["heading_deg"]) >= SIDEWINDING_HEADING,
        "wave": float(r["heading_deg"]) >= SIDEWINDING_HEADING,
        "curve": curves[r["seed"]],
    } for r in read_csv(os.path.join(directory, "optimizer_seeds.csv"))]


def load_finished_runs(directory):
    """The finished runs of an experiment still in progress (no runs.csv yet), from their own files."""
    runs_dir = os.path.join(directory, "runs")
    out = []
    for name in sorted(os.listdir(runs_dir)):
        run = os.path.join(runs_dir, name)
        if not os.path.exists(os.path.join(run, "stopped.json")):
            continue
        with open(os.path.join(run, "best.json")) as f:
            best = json.load(f)
        out.append({
            "best": float(best["fitness"]),
            "fine": None,
            "sidewinds": float(best["heading_deg"]) >= SIDEWINDING_HEADING,
            "wave": None,
            "curve": curve(read_csv(os.path.join(run, "history.csv"))),
        })
    if not out:
        raise ValueError("no runs.csv and no finished run yet")
    return out


def load(directory):
    if os.path.exists(os.path.join(directory, "optimizer_seeds.csv")):
        return load_optimizer(directory)
    if not os.path.exists(os.path.join(directory, "runs.csv")):
        return load_finished_runs(directory)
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


def trials_to_reach(points, level):
    """The trials spent when the best so far first reached `level`, or None."""
    for spent, best in points:
        if best >= level:
            return spent
    return None


def waves_text(runs):
    if any(r["wave"] is None for r in runs):
        return "?"
    return f"{sum(r['wave'] for r in runs)} / {sum(r['sidewinds'] and not r['wave'] for r in runs)}"


def fail(message):
    """A user error: one line on stderr, exit status 2 (the project's rule for bad input)."""
    print(f"compare_gp: {message}", file=sys.stderr)
    sys.exit(2)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--at", type=int, default=None, help="compare the best so far at this many trials")
    parser.add_argument("--level", type=float, default=None, help="also give the trials to reach this fitness")
    parser.add_argument("--plot", default=None, metavar="FILE.svg", help="also draw the curves into this file")
    parser.add_argument("configs", nargs="+", metavar="NAME=DIR[,DIR...]")
    args = parser.parse_args()
    loaded = []
    for spec in args.configs:
        if "=" not in spec:
            fail(f"{spec}: expected NAME=DIR")
        name, directories = spec.split("=", 1)
        runs = []
        for directory in directories.split(","):
            try:
                runs += load(directory)
            except (OSError, KeyError, ValueError) as e:
                fail(f"{directory}: {e}")
        loaded.append((name, runs))
    at = args.at or min(run["curve"][-1][0] for _, runs in loaded for run in runs)
    level_head = f" trials to reach {args.level:g} |" if args.level is not None else ""
    print(f"| configuration | runs | best-of-run, mean (range) | at the fine step | sideways (waves / rolling arcs) |"
          f" trials per run | best so far at {at} trials |{level_head}")
    print("|---|---|---|---|---|---|---|" + ("---|" if args.level is not None else ""))
    for name, runs in loaded:
        fine = [r["fine"] for r in runs if r["fine"] is not None]
        trials = [r["curve"][-1][0] for r in runs]
        level_cell = ""
        if args.level is not None:
            reached = [t for t in (trials_to_reach(r["curve"], args.level) for r in runs) if t is not None]
            level_cell = f" {mean_range(reached, 0)} ({len(reached)}/{len(runs)} reached) |"
        print(f"| {name} | {len(runs)} | {mean_range([r['best'] for r in runs])} | {mean_range(fine)} |"
              f" {sum(r['sidewinds'] for r in runs)}/{len(runs)} ({waves_text(runs)}) | {mean_range(trials, 0)} |"
              f" {mean_range([best_at(r['curve'], at) for r in runs])} |{level_cell}")
    if args.plot:
        try:
            plot(loaded, args.plot)
        except RuntimeError as e:
            fail(f"{args.plot}: {e}")


if __name__ == "__main__":
    main()
