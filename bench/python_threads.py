#!/usr/bin/env python3
"""How much faster two Python threads score a batch than one, through the Python module (docs/PERFORMANCE.md
"From Python"): snakebot.evaluate() on two threads, each half the batch, and evaluate_many(threads=2),
against one thread. Prints each way's shortest wall time over interleaved attempts, and the ratios.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_threads.py [--steps 60] [--batch 8] [--attempts 3]
"""
import argparse
import os
import sys
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=60, help="control steps per trial (default 60)")
    ap.add_argument("--batch", type=int, default=8, help="trials per batch (default 8, even)")
    ap.add_argument("--attempts", type=int, default=3, help="interleaved attempts of each way (default 3)")
    a = ap.parse_args()
    import snakebot

    config = snakebot.Config().set("trial.steps", a.steps)
    genome = snakebot.Genome.from_file(os.path.join(ROOT, "genomes", "sidewinding.xml"))
    batch = [genome] * a.batch
    half = a.batch // 2

    def evaluate_on(parts):
        threads = [threading.Thread(target=lambda p=p: [snakebot.evaluate(g, config) for g in p]) for p in parts]
        for t in threads:
            t.start()
        for t in threads:
            t.join()

    ways = {
        "evaluate, 1 thread": lambda: evaluate_on([batch]),
        "evaluate, 2 threads": lambda: evaluate_on([batch[:half], batch[half:]]),
        "evaluate_many, threads=1": lambda: snakebot.evaluate_many(batch, config, threads=1),
        "evaluate_many, threads=2": lambda: snakebot.evaluate_many(batch, config, threads=2),
    }
    times = {name: [] for name in ways}
    for _ in range(a.attempts):  # interleaved, so that a busy moment of the machine falls on every way
        for name, run in ways.items():
            start = time.perf_counter()
            run()
            times[name].append(time.perf_counter() - start)
    best = {name: min(t) for name, t in times.items()}
    print(f"{a.batch} trials of {a.steps} steps, shortest of {a.attempts} interleaved attempts:")
    for name, t in best.items():
        print(f"  {name:26s} {t:7.3f} s")
    print(f"two threads / one: evaluate {best['evaluate, 2 threads'] / best['evaluate, 1 thread']:.2f}, "
          f"evaluate_many {best['evaluate_many, threads=2'] / best['evaluate_many, threads=1']:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
