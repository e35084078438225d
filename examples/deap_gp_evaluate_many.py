#!/usr/bin/python3
"""The peer's DEAP GP (../shared/peers/deap_pyode_snake.py: two trees H and V per individual, binary
tournament, elitism 4) with its PyODE simulation swapped for snakebot.evaluate_many: every generation's new
individuals written as genomes and scored by the library, with its body, validity rules and confirming
trial, on --threads threads.

    PYTHONPATH=build/python /usr/bin/python3 examples/deap_gp_evaluate_many.py POP GENS SEED [--threads N] [--plain]
        [--set KEY=VALUE]...

--plain scores by the seed's plain definition, as the peer does (fitness.measure_from = 0 and no
confirming trial: one simulation per individual). The last line, as the peer's:
RESULT evals=... seconds=... evals_per_s=... best=... heading_deg=...
"""
import argparse
import math
import operator
import random
import time

import snakebot
from deap import base, creator, gp, tools


def pdiv(a, b):  # the peer's; the genome's <div> is the library's protected division (docs/GENOME.md)
    return a / b if abs(b) > 1e-6 else 1.0


pset = gp.PrimitiveSet("MAIN", 2)
pset.renameArguments(ARG0="time", ARG1="seg")
for f, n in ((operator.add, 2), (operator.sub, 2), (operator.mul, 2), (pdiv, 2), (math.sin, 1), (math.cos, 1)):
    pset.addPrimitive(f, n)
pset.addTerminal(math.pi, name="Pi")
pset.addEphemeralConstant("rnd", lambda: random.uniform(0, 2))

creator.create("Fit", base.Fitness, weights=(1.0,))
creator.create("Ind", list, fitness=creator.Fit)
tb = base.Toolbox()
tb.register("expr", gp.genHalfAndHalf, pset=pset, min_=1, max_=4)
tb.register("tree", tools.initIterate, gp.PrimitiveTree, tb.expr)
tb.register("ind", tools.initRepeat, creator.Ind, tb.tree, n=2)
tb.register("pop", tools.initRepeat, list, tb.ind)

ELEMENTS = {"add": "add", "sub": "sub", "mul": "mul", "pdiv": "div", "sin": "sin", "cos": "cos"}


def tree_xml(tree):
    """A DEAP tree (prefix order) as the genome's XML elements."""
    out, pending = [], []  # pending: the open elements and how many children each still waits for
    for node in tree:
        if isinstance(node, gp.Primitive):
            out.append(f"<{ELEMENTS[node.name]}>")
            pending.append([ELEMENTS[node.name], node.arity])
            continue
        if node.value == "time":  # an argument: DEAP names it ARG0, its value is the renamed name
            out.append("<time/>")
        elif node.value == "seg":
            out.append("<segment_ID/>")
        elif node.name == "Pi":
            out.append("<Pi/>")
        else:
            out.append(f'<const value="{node.value!r}"/>')
        while pending:  # a leaf completes its parents
            pending[-1][1] -= 1
            if pending[-1][1] > 0:
                break
            out.append(f"</{pending.pop()[0]}>")
    return "".join(out)


def genome(ind):
    return snakebot.Genome.from_xml(
        f"<genome><GenH>{tree_xml(ind[0])}</GenH><GenV>{tree_xml(ind[1])}</GenV></genome>", "individual")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("pop", type=int)
    parser.add_argument("gens", type=int)
    parser.add_argument("seed", type=int)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--plain", action="store_true", help="the seed's plain fitness, one simulation each")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="a config override")
    args = parser.parse_args()

    # The peer's `time` is in seconds and its `seg` the joint index 0..13.
    config = snakebot.Config().set("genome.time", "seconds").set("genome.segment_id", "joint")
    if args.plain:
        config.set("fitness.measure_from", 0.0).set("fitness.confirm_finer", 0)
    for override in args.set:
        config.override(override)
    random.seed(args.seed)
    tb.register("select", tools.selTournament, tournsize=2)
    pop = tb.pop(n=args.pop)
    evals, t0 = 0, time.time()
    for g in range(args.gens + 1):
        new = [ind for ind in pop if not ind.fitness.valid]
        scores = snakebot.evaluate_many([genome(ind) for ind in new], config, threads=args.threads)
        for ind, score in zip(new, scores):
            ind.fitness.values = (score["fitness"],)
        evals += len(new)
        best = max(ind.fitness.values[0] for ind in pop)
        print(f"gen {g} best {best:.1f} evals {evals} elapsed {time.time() - t0:.1f}s", flush=True)
        if g == args.gens:
            break
        elite = tools.selBest(pop, 4)
        off = [tb.clone(i) for i in tb.select(pop, args.pop - 4)]
        for a, b in zip(off[::2], off[1::2]):
            k = random.randrange(2)
            gp.cxOnePoint(a[k], b[k])
            del a.fitness.values, b.fitness.values
        for o in off:
            if random.random() < 0.01 * 10:
                k = random.randrange(2)
                gp.mutUniform(o[k], expr=tb.expr, pset=pset)
                del o.fitness.values
        pop = elite + off
    elapsed = time.time() - t0
    b = tools.selBest(pop, 1)[0]
    heading = snakebot.evaluate(genome(b), config)["heading_deg"]
    print(f"BEST H: {b[0]}\nBEST V: {b[1]}")
    print(f"RESULT evals={evals} seconds={elapsed:.2f} evals_per_s={evals / elapsed:.2f} best={best:.1f} "
          f"heading_deg={heading:.0f}")


if __name__ == "__main__":
    main()
