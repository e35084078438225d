"""snakebot.evaluate, evaluate_many, record: the CLI's trials, bit for bit, and the GIL released."""
import threading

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


def spins_while(work):
    """How many times this thread goes round a loop while `work`, one call into the module, runs in another:
    with the GIL held through the call it could hardly go round at all."""
    worker = threading.Thread(target=work)
    worker.start()
    spins = 0
    while worker.is_alive():
        spins += 1
    worker.join()
    return spins


def test_the_gil_is_released_during_a_trial(sidewinding):
    # While a trial runs in another thread, this one keeps running Python, for evaluate_many and for
    # evaluate(). One call each: between two calls this thread would get the GIL anyway. (How much faster
    # two threads score a batch is a measurement, not a test: bench/python_threads.py.)
    config = snakebot.Config().set("trial.steps", 60)
    assert spins_while(lambda: snakebot.evaluate_many([sidewinding] * 4, config)) > 10_000
    assert spins_while(lambda: snakebot.evaluate(sidewinding, config.copy().set("trial.steps", 240))) > 10_000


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
