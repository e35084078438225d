#!/usr/bin/python3
"""The seed's figures of one trial from snakebot.record's arrays, in a few lines of matplotlib each:
the body from above with the centre of mass's trail (seed Fig. 3b/c), the central segment's path around
the centre of mass (Fig. 4a), the ground contacts' traces (Fig. 4b), and the joint angles over time.

    PYTHONPATH=build/python /usr/bin/python3 examples/figures.py genomes/sidewinding.xml --out figures/

`snakebot replay` draws the first three as SVG (docs/REPORT.md); these are the same data, for your own plots.
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt
import numpy as np
import snakebot


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("genome")
    parser.add_argument("--out", default="figures")
    parser.add_argument("--world", default=None)
    parser.add_argument("--steps", type=int, default=None, help="control steps (default: the trial's 180)")
    args = parser.parse_args()
    config = snakebot.Config()
    if args.steps:
        config.set("trial.steps", args.steps)
    rec = snakebot.record(snakebot.Genome.from_file(args.genome), config, world=args.world)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    pos, com, contacts, t = rec["positions"], rec["com"], rec["contacts"], rec["time"]

    # Fig. 3b/c: the body from above every 30 steps, the centre of mass's trail every 10.
    fig, ax = plt.subplots(figsize=(6, 6))
    for k in range(0, len(pos), 30):
        ax.plot(pos[k, :, 0], pos[k, :, 1], "o-", ms=4, alpha=0.3 + 0.7 * k / len(pos), color="tab:green")
    ax.plot(com[::10, 0], com[::10, 1], "k.", label="centre of mass")
    ax.set(aspect="equal", xlabel="x", ylabel="y", title=f"top view, fitness {rec['result']['fitness']:.1f}")
    ax.legend()
    fig.savefig(out / "top_view.png", dpi=100)

    # Fig. 4a: the central segment around the centre of mass, in the vertical plane across the travel.
    travel = com[-1, :2] - com[0, :2]
    across = np.array([-travel[1], travel[0]]) / max(np.linalg.norm(travel), 1e-9)
    rel = pos[:, len(pos[0]) // 2] - com
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.plot(rel[:, :2] @ across, rel[:, 2], "-", color="tab:blue")
    ax.set(aspect="equal", xlabel="across the travel", ylabel="height", title="central segment around the COM")
    fig.savefig(out / "cs_around_cm.png", dpi=100)

    # Fig. 4b: where the segments touched the ground, step by step (the tracks a sidewinder leaves).
    fig, ax = plt.subplots(figsize=(6, 6))
    k, i = np.nonzero(contacts[1:])
    ax.scatter(pos[k + 1, i, 0], pos[k + 1, i, 1], s=3, c=t[k + 1], cmap="viridis")
    ax.set(aspect="equal", xlabel="x", ylabel="y", title="ground contacts (colour: time)")
    fig.savefig(out / "ground_contacts.png", dpi=100)

    # The joints as commanded by GenH / GenV and followed by the servos.
    fig, axes = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    for ax, name in zip(axes, ("angle_h", "angle_v")):
        image = ax.imshow(np.degrees(rec[name].T), aspect="auto", origin="lower", cmap="coolwarm",
                          extent=(t[0], t[-1], -0.5, rec[name].shape[1] - 0.5), vmin=-50, vmax=50)
        ax.set(ylabel=f"{name}: joint")
    axes[-1].set(xlabel="time (s)")
    fig.colorbar(image, ax=axes, label="degrees")
    fig.savefig(out / "joint_angles.png", dpi=100)
    print(f"wrote {', '.join(p.name for p in sorted(out.glob('*.png')))} into {out}")


if __name__ == "__main__":
    main()
