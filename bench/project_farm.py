#!/usr/bin/env python3
"""Projected wall time of one Table 1 run and of the campaign's 38 GP runs farmed over P cores
(docs/CLUSTER.md "Projected"), from the per-generation history.csv files of a one-machine campaign.

    python3 bench/project_farm.py [--campaign results/full] [--cores-then 2] [--occupancy 0.97]
                                  [--serial 0.3] [--longest 3] [P ...]        (default P: 8 32 128)

Per generation g of every run: its job time C_g = cores-then x its wall seconds (the machine's cores were
busy with its trials throughout), its J_g new genomes (jobs, `evaluations`), a mean job t_g = C_g / J_g and
a longest job of --longest x t_g (a first trial and its confirming trial at twice the sub-steps). On P slots
fed one job at a time (the farm's hand-out, greedy list scheduling) the generation's batch takes at least
max(C_g / (eta P), t_g) and at most C_g / (eta P) + longest (Graham's bound), eta = --occupancy, the share of
slot time the farm keeps busy (measured: scripts/bench_farm.sh); every generation adds --serial seconds of
rank 0's own work (breeding, checkpoint, files). The runs follow each other, as `experiment paper` runs them.
"""
import argparse
import csv
import glob
import os


def runs(campaign):
    pick = lambda pattern, n=None: sorted(glob.glob(os.path.join(campaign, pattern)))[:n]
    table1 = pick("sidewinding/runs/run_*/history.csv")
    # The 38 runs of docs/RESULTS.md "The campaign": forward's first 4 (its 5th was under way).
    all38 = (table1 + pick("adaptation/*/run_*/history.csv") + pick("forward/runs/run_*/history.csv", 4)
             + pick("tunnel/runs/run_*/history.csv") + pick("head/runs/run_*/history.csv"))
    return table1, all38


def project(files, p, a):
    low = high = 0.0
    for f in files:
        for row in csv.DictReader(open(f)):
            jobs, core_s = int(row["evaluations"]), a.cores_then * float(row["seconds"])
            low += a.serial
            high += a.serial
            if jobs == 0:
                continue
            mean = core_s / jobs
            low += max(core_s / (a.occupancy * p), mean)
            high += core_s / (a.occupancy * p) + a.longest * mean
    return low, high


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--campaign", default="results/full")
    ap.add_argument("--cores-then", type=float, default=2)
    ap.add_argument("--occupancy", type=float, default=0.97)
    ap.add_argument("--serial", type=float, default=0.3)
    ap.add_argument("--longest", type=float, default=3)
    ap.add_argument("cores", type=int, nargs="*", default=[8, 32, 128])
    a = ap.parse_args()
    table1, all38 = runs(a.campaign)
    wall = lambda files: sum(float(r["seconds"]) for f in files for r in csv.DictReader(open(f)))
    print(f"measured, {a.cores_then:g} cores: one Table 1 run {wall(table1) / len(table1) / 60:.0f} min (mean of "
          f"{len(table1)}), the {len(all38)} GP runs {wall(all38) / 3600:.1f} h")
    for p in a.cores:
        lo, hi = project(table1, p, a)
        clo, chi = project(all38, p, a)
        print(f"{p:4d} cores: one Table 1 run {lo / len(table1) / 60:.1f}-{hi / len(table1) / 60:.1f} min, "
              f"the {len(all38)} GP runs {clo / 3600:.2f}-{chi / 3600:.2f} h")


if __name__ == "__main__":
    main()
