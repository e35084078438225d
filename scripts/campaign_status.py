#!/usr/bin/env python3
"""The status table of a campaign's runs for docs/RESULTS.md, from the committed light files.

    python3 scripts/campaign_status.py [DIR]      (default results/full)

One row per run of every section that has run directories (SECTION/runs/run_NN, and adaptation's
SECTION/kK/run_NN, one group per damage level): best fitness (and its generation), heading,
velocity, whether it finished (stopped.json) or how far it got, the wall time of its generations, and
whether `segment_ID` is in the best genome and in how much of the last population (checkpoint.json). A
genome without `segment_ID` commands every joint alike (GenV's ADF is GenH's value at the same joint): at
best a rolling arc, never a wave along the body.

A finished run's checkpoint (4 MB, mostly its fitness cache) is not committed (scripts/commit_campaign.sh),
so the population figure is kept in DIR/population_census.csv, written whenever a checkpoint is read and
read where there is none (a fresh clone).
"""
import csv
import json
import os
import sys

root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "results", "full")
if not os.path.isdir(root):
    print(f"campaign_status: {root}: no such directory", file=sys.stderr)
    sys.exit(2)
census_path = os.path.join(root, "population_census.csv")
census = {}
if os.path.exists(census_path):
    census = {row["run"]: row for row in csv.DictReader(open(census_path))}


def run_groups(section_dir, section):
    """(label, directory of run_NN) of the section: its runs/, or one kK/ per damage level."""
    if os.path.isdir(os.path.join(section_dir, "runs")):
        yield section, os.path.join(section_dir, "runs")
    levels = [d for d in os.listdir(section_dir) if d[0] == "k" and d[1:].isdigit()]
    for level in sorted(levels, key=lambda d: int(d[1:])):
        yield f"{section} {level}", os.path.join(section_dir, level)


def status_row(label, key, d):
    """The table row of the run in `d`, or None before its first generation; updates the census."""
    if not os.path.exists(os.path.join(d, "history.csv")):
        return None  # started, no generation finished yet
    history = list(csv.DictReader(open(os.path.join(d, "history.csv"))))
    if not history or not os.path.exists(os.path.join(d, "best.json")):
        return None
    seconds = sum(float(row["seconds"]) for row in history)
    best = json.load(open(os.path.join(d, "best.json")))
    stopped = os.path.join(d, "stopped.json")
    if os.path.exists(stopped):
        state = json.load(open(stopped))["stop"]
    else:
        state = f"unfinished: generations 0–{history[-1]['generation']} done (checkpoint committed)"
    uses = "yes" if "segment_ID" in open(os.path.join(d, "best.xml")).read() else "no"
    if os.path.exists(os.path.join(d, "checkpoint.json")):
        checkpoint = json.load(open(os.path.join(d, "checkpoint.json")))
        census[key] = {"run": key, "generation": checkpoint["generation"],
                       "without_segment_id": sum("segment_ID" not in g for g in checkpoint["population"]),
                       "population": len(checkpoint["population"])}
    without = "n/a"
    if key in census:
        c = census[key]
        without = f"{100 * int(c['without_segment_id']) / int(c['population']):.0f} %"
    run = os.path.basename(d)
    return (f"| {label} | {run} | {best['fitness']:.2f} (generation {best['generation']}) | "
            f"{best['heading_deg']:.1f}° | {best['velocity']:.3f} | {state} | {seconds / 60:.0f} min | {uses} | {without} |")


print("| section | run | best fitness | heading | velocity (units/s, whole trial) | state | wall time of its generations "
      "| segment_ID in the best | last population without segment_ID |")
print("|---|---|---|---|---|---|---|---|---|")
for section in sorted(os.listdir(root)):
    if not os.path.isdir(os.path.join(root, section)):
        continue
    for label, runs in run_groups(os.path.join(root, section), section):
        for run in sorted(os.listdir(runs)):
            # The census key of a run of runs/ stays SECTION/run_NN, as the census already has it.
            key = os.path.relpath(os.path.join(runs, run), root).replace(os.sep + "runs" + os.sep, "/")
            row = status_row(label, key, os.path.join(runs, run))
            if row:
                print(row)

with open(census_path, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=["run", "generation", "without_segment_id", "population"])
    w.writeheader()
    for key in sorted(census):
        w.writerow(census[key])
