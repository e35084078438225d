#!/usr/bin/python3
"""DEAP's CMA-ES (deap.cma) on the compound serpenoid's five parameters, each trial scored by
snakebot.evaluate_many exactly as the GP and `experiment serpenoid --search optimizer` score theirs
(the confirming trial included): an independent check of the human design's ceiling beside NLopt's
CRS2 (193.4 at 6,200 trials, docs/RESULTS.md "GP against the human design").

    PYTHONPATH=build/python /usr/bin/python3 examples/cma_serpenoid.py [--trials 6200] [--seed 1] [--threads 2]

CMA-ES searches the unit cube, mapped linearly onto the optimizer's box (snakebot.serpenoid_box); a point
outside the cube is scored at its nearest point inside, less a penalty for the distance, so the search is
pulled back into the box. Every generation prints the best so far with its parameters; the last line (also after Ctrl-C):
RESULT trials=... best=... <the best's five parameters>.
"""
import argparse
import math
import random

import numpy as np
import snakebot
from deap import base, cma, creator, tools


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--trials", type=int, default=6200, help="the budget of scored trials (Table 1's: 6200)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--lambda", dest="lambda_", type=int, default=20, help="offspring per generation")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="a config override")
    args = parser.parse_args()

    config = snakebot.Config()
    for override in args.set:
        config.override(override)
    box = snakebot.serpenoid_box(config)
    low = np.array([lo for _, lo, _ in box])
    width = np.array([hi - lo for _, lo, hi in box])

    random.seed(args.seed)
    np.random.seed(args.seed)  # deap.cma draws from NumPy's global generator
    creator.create("FitnessMax", base.Fitness, weights=(1.0,))
    creator.create("Individual", list, fitness=creator.FitnessMax)
    strategy = cma.Strategy(centroid=[0.5] * 5, sigma=0.25, lambda_=args.lambda_)
    toolbox = base.Toolbox()
    toolbox.register("generate", strategy.generate, creator.Individual)
    toolbox.register("update", strategy.update)

    trials, best, best_params = 0, -math.inf, None
    try:
        while trials < args.trials:
            trials, best, best_params = generation(toolbox, args, config, low, width, box, trials, best, best_params)
    except KeyboardInterrupt:  # stopped early: the best so far is still a result, at the trials spent
        print("interrupted", flush=True)
    names = " ".join(f"{name} {value:.3f}" for (name, _, _), value in zip(box, best_params))
    print(f"RESULT trials={trials} best={best:.2f} {names}")


def generation(toolbox, args, config, low, width, box, trials, best, best_params):
    """One generation of CMA-ES: lambda points scored (fewer where the budget ends), the strategy updated."""
    population = toolbox.generate()[: args.trials - trials]
    inside = [np.clip(ind, 0.0, 1.0) for ind in population]
    params = [low + width * x for x in inside]
    genomes = [snakebot.Genome.serpenoid(*p) for p in params]
    scores = snakebot.evaluate_many(genomes, config, threads=args.threads)
    trials += len(genomes)
    for ind, x, p, score in zip(population, inside, params, scores):
        ind.fitness.values = (score["fitness"] - 100.0 * float(np.linalg.norm(np.asarray(ind) - x)),)
        if score["fitness"] > best:
            best, best_params = score["fitness"], p
    if len(population) == args.lambda_:
        toolbox.update(population)
    names = " ".join(f"{name} {value:.3f}" for (name, _, _), value in zip(box, best_params))
    print(f"trials {trials} best {best:.2f} ({names})", flush=True)
    return trials, best, best_params


if __name__ == "__main__":
    main()
