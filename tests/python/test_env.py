"""snakebot.SnakebotEnv: Gymnasium's API over the trial, the same trial as evaluate's."""
import math

import numpy as np
import pytest
import snakebot


def run(env, actions):
    """Steps `actions` from a reset: the observations (reset's first), rewards and the last step's flags and info."""
    obs, _ = env.reset()
    observations, rewards = [obs], []
    for action in actions:
        obs, reward, terminated, truncated, info = env.step(action)
        observations.append(obs)
        rewards.append(reward)
        if terminated or truncated:
            break
    return np.array(observations), np.array(rewards), terminated, truncated, info


def test_the_api_shapes():
    env = snakebot.SnakebotEnv()
    obs, info = env.reset(seed=3)
    assert obs.shape == (77,) and obs.dtype == np.float64 and info["step"] == 0
    assert env.action_space.shape == (28,) and env.observation_space.shape == (77,)
    assert np.allclose(env.action_space.high, math.radians(50)) and np.allclose(env.action_space.low, -math.radians(50))
    s = env.observation_slices
    assert env.observation_space.low[s["contacts"]].min() == 0 and env.observation_space.high[s["contacts"]].max() == 1
    assert env.observation_space.high[s["angle_h"]].max() == pytest.approx(math.pi)
    assert env.observation_space.contains(obs) and env.action_space.contains(env.action_space.sample())
    step = env.step(np.zeros(28))
    assert len(step) == 5 and step[0].shape == (77,) and isinstance(step[1], float)
    assert step[2] is False and step[3] is False and step[4]["step"] == 1 and step[4]["valid"]
    assert env.max_steps == 180 and env.control_dt == pytest.approx(0.05)
    # At rest on the ground: every segment touches it, the centre of mass one radius up.
    assert np.all(obs[s["contacts"]] == 1) and obs[s["com"]][2] == pytest.approx(0.2, abs=0.01)


def test_a_genome_through_the_env_is_evaluate_s_trial(sidewinding):
    config = snakebot.Config().set("trial.steps", 60)
    env = snakebot.SnakebotEnv(config=config)
    observations, rewards, terminated, truncated, info = run(env, sidewinding.commanded_angles(config))
    rec = snakebot.record(sidewinding, config)
    s = env.observation_slices
    # The same trajectory, bit for bit, step by step.
    np.testing.assert_array_equal(observations[:, s["com"]], rec["com"])
    np.testing.assert_array_equal(observations[:, s["angle_h"]], rec["angle_h"])
    np.testing.assert_array_equal(observations[:, s["angle_v"]], rec["angle_v"])
    np.testing.assert_array_equal(observations[:, s["contacts"]] == 1, rec["contacts"])
    np.testing.assert_allclose(observations[1:, s["rate_v"]], np.diff(rec["angle_v"], axis=0) / 0.05, atol=1e-12)
    # The same score, its confirming trial included; the rewards add up to its fitness.
    expected = snakebot.evaluate(sidewinding, config)
    expected.pop("genome")
    assert truncated and not terminated and info["score"] == expected
    assert len(rewards) == 60 and rewards.sum() == pytest.approx(expected["fitness"], abs=1e-9)
    assert np.all(rewards[:30] == 0)  # fitness.measure_from = 0.5: the fitness counts the second half only


def test_rewards_add_up_to_the_seed_s_fitness(sidewinding):
    # The seed's plain definition: the displacement over the whole trial, no confirming trial.
    config = snakebot.Config().set("trial.steps", 40).set("fitness.measure_from", 0.0).set("fitness.confirm_finer", 0)
    env = snakebot.SnakebotEnv(config=config)
    _, rewards, _, _, info = run(env, sidewinding.commanded_angles(config))
    assert rewards.sum() == pytest.approx(info["score"]["fitness"], abs=1e-9)
    assert np.count_nonzero(rewards) > 30 and info["score"]["fitness"] > 0


def test_deterministic_for_a_seed():
    env = snakebot.SnakebotEnv(config=snakebot.Config().set("trial.steps", 25))

    def episode(seed):
        obs, _ = env.reset(seed=seed)
        trace = [obs]
        while True:
            action = env.np_random.uniform(env.action_space.low, env.action_space.high)
            obs, reward, terminated, truncated, _ = env.step(action)
            trace.append(np.append(obs, reward))
            if terminated or truncated:
                return trace

    a, b, c = episode(7), episode(7), episode(8)
    assert all(np.array_equal(x, y) for x, y in zip(a, b)) and len(a) == len(b)
    assert not all(np.array_equal(x, y) for x, y in zip(a, c))


def test_actions_beyond_the_stops_are_clamped_as_a_genome_s():
    config = snakebot.Config().set("trial.steps", 10)
    env = snakebot.SnakebotEnv(config=config)
    wide, _, _, _, _ = run(env, [np.full(28, 3.0)] * 10)
    at_stop, _, _, _, _ = run(env, [np.full(28, math.radians(50))] * 10)
    np.testing.assert_array_equal(wide, at_stop)


def test_a_launch_ends_the_episode_as_terminated():
    # A centre of mass allowed to rise by 0.05 diameters: lifting the body launches it at once.
    config = snakebot.Config().set("trial.steps", 40).set("validity.max_com_rise_diameters", 0.05)
    env = snakebot.SnakebotEnv(config=config)
    lift = np.concatenate([np.full(14, -math.radians(50)), np.zeros(14)])
    _, rewards, terminated, truncated, info = run(env, [lift] * 40)
    assert terminated and not truncated and info["flags"] == ["launch"] and not info["valid"]
    assert len(rewards) < 40 and rewards.sum() == 0 and info["score"]["fitness"] == 0


def test_world_damage_and_task_as_evaluate_s(sidewinding):
    config = snakebot.Config().set("trial.steps", 30)
    env = snakebot.SnakebotEnv(world="pen", damage="k:2", task="forward", config=config)
    _, _, _, _, info = run(env, sidewinding.commanded_angles(config))
    expected = snakebot.evaluate(sidewinding, config, world="pen", damage="k:2", task="forward")
    expected.pop("genome")
    assert info["score"] == expected


def test_a_world_seed_rebuilds_the_world(sidewinding):
    config = snakebot.Config().set("trial.steps", 20)
    env = snakebot.SnakebotEnv(world="rugged", config=config)
    env.reset(options={"world_seed": 99})
    info = None
    for action in sidewinding.commanded_angles(config):
        _, _, terminated, truncated, info = env.step(action)
    expected = snakebot.evaluate(sidewinding, config.copy().set("world.seed", 99), world="rugged")
    expected.pop("genome")
    assert info["score"] == expected
    with pytest.raises(ValueError):
        env.reset(options={"colour": 1})
