"""snakebot.evaluate, evaluate_many, record: the CLI's trials, bit for bit, and the GIL released."""
import threading
import time

import numpy as np
import pytest
import snakebot
from conftest import GENOMES, WORLDS, cli_eval_json

# Trials of 20 control steps (1 s) instead of 180, and lighter worlds (20 boxes settled for 0.5 s instead of
# 80 for 2 s, 50 rugged obstacles instead of 200), keep 5 genomes x 6 worlds within CI's budget: a box
# world at its full size costs 15 s to settle in every CLI process. The comparison is bit for bit all the
# same, through the whole scoring (the flat-ground judge and the confirming trial included).
SHORT = {"trial.steps": 20, "world.box_count": 20, "world.settle_s": 0.5, "world.rugged_count": 50}


def short_config():
    config = snakebot.Config()
    for key, value in SHORT.items():
        config.set(key, value)
    return config


def short_flags():
    return [arg for key, value in SHORT.items() for arg in ("--set", f"{key}={value}")]


@pytest.mark.parametrize("world", WORLDS)
def test_evaluate_equals_the_cli_for_every_shipped_genome(world):
    config = short_config()
    task = "tunnel" if world == "tunnel" else None  # the tunnel world is scored by its task
    extra = ["--task", "tunnel"] if task else []
    for path in GENOMES:
        ours = snakebot.evaluate(snakebot.Genome.from_file(str(path)), config, world=world, task=task)
        assert ours == cli_eval_json(str(path), "--world", world, *extra, *short_flags()), (path.name, world)
        assert ours["genome"] == str(path)


def test_evaluate_equals_the_cli_on_a_full_trial_with_damage(sidewinding):
    ours = snakebot.evaluate(sidewinding, damage="k:4")
    assert ours == cli_eval_json(sidewinding.path, "--damage", "k:4")
    assert ours["fitness"] > 0 and ours["valid"]


def test_a_serpenoid_from_its_five_parameters_is_the_cli_s_genome():
    genome = snakebot.Genome.serpenoid(0.3, 0.3, 0.2, 0.8, np.pi / 2)
    same = snakebot.Genome.from_xml(genome.to_xml())
    assert same == genome and same.path is None
    ours = snakebot.evaluate(genome, snakebot.Config().set("trial.steps", 20))
    assert ours["fitness"] > 0 and "genome" not in ours
    names = [name for name, _, _ in snakebot.serpenoid_box()]
    assert names == ["amp_h", "amp_v", "omega_t", "omega_s", "phase"]


def test_evaluate_many_is_evaluate_in_order_whatever_the_threads(sidewinding):
    config = snakebot.Config().set("trial.steps", 30)
    genomes = [snakebot.Genome.serpenoid(0.1 + 0.1 * k, 0.3, 0.2, 0.8, 1.5) for k in range(4)] + [sidewinding]
    one = snakebot.evaluate_many(genomes, config, threads=1)
    assert one == snakebot.evaluate_many(genomes, config, threads=2)
    assert one == [snakebot.evaluate(g, config) for g in genomes]
    assert len({r["fitness"] for r in one}) == len(genomes)  # different gaits: a mixed-up order would show


def test_the_gil_is_released_during_a_trial(sidewinding):
    # While a trial runs in another thread, this one keeps running Python: with the GIL held it could not.
    config = snakebot.Config().set("trial.steps", 60)
    worker = threading.Thread(target=snakebot.evaluate_many, args=([sidewinding] * 4, config))
    worker.start()
    spins = 0
    while worker.is_alive():
        spins += 1
    worker.join()
    assert spins > 10_000


def best_of_interleaved(runs, attempts=2):
    """The shortest wall time of each way of running, tried in turn `attempts` times, as the machine may be
    busy with other work."""
    times = {name: [] for name in runs}
    for _ in range(attempts):
        for name, run in runs.items():
            start = time.perf_counter()
            run()
            times[name].append(time.perf_counter() - start)
    return {name: min(t) for name, t in times.items()}


def test_two_python_threads_score_a_batch_faster_than_one(sidewinding):
    # Two Python threads, each calling evaluate() on half the batch: faster only if evaluate() lets go of
    # the GIL while the physics runs (held, they would take one thread's time or more). 0.81 of one
    # thread's time was measured with both cores shared with other jobs.
    config = snakebot.Config().set("trial.steps", 60)
    batch = [sidewinding] * 8

    def one_thread():
        for g in batch:
            snakebot.evaluate(g, config)

    def two_threads():
        halves = [threading.Thread(target=lambda part=part: [snakebot.evaluate(g, config) for g in part])
                  for part in (batch[:4], batch[4:])]
        for t in halves:
            t.start()
        for t in halves:
            t.join()

    t = best_of_interleaved({"one": one_thread, "two": two_threads})
    assert t["two"] < 0.9 * t["one"], t


def test_evaluate_many_on_two_threads_is_faster_than_on_one(sidewinding):
    config = snakebot.Config().set("trial.steps", 60)
    batch = [sidewinding] * 8
    t = best_of_interleaved({n: lambda n=n: snakebot.evaluate_many(batch, config, threads=n) for n in (1, 2)})
    assert t[2] < 0.9 * t[1], t


def test_record_gives_the_trial_as_arrays(sidewinding):
    config = snakebot.Config().set("trial.steps", 40)
    rec = snakebot.record(sidewinding, config)
    frames = 41
    assert rec["positions"].shape == (frames, 15, 3) and rec["orientations"].shape == (frames, 15, 4)
    assert rec["angle_h"].shape == (frames, 14) and rec["angle_v"].shape == (frames, 14)
    assert rec["contacts"].shape == (frames, 15) and rec["contacts"].dtype == bool
    assert rec["com"].shape == (frames, 3) and rec["time"][-1] == pytest.approx(2.0)
    np.testing.assert_allclose(rec["com"], rec["positions"].mean(axis=1), rtol=0, atol=1e-12)
    assert rec["result"] == snakebot.evaluate(sidewinding, config)
    # The joints follow the commanded wave: angle_v moves over the trial, within the stops.
    assert np.ptp(rec["angle_v"][:, 7]) > 0.2 and np.all(np.abs(rec["angle_v"]) < np.radians(55))
