#!/usr/bin/python3
"""A controller of one's own driving snakebot.SnakebotEnv step by step: a central pattern generator (a
chain of phase oscillators, each pulled towards a fixed lag behind its neighbour, so that a travelling
wave emerges from any start) or a random policy.

    PYTHONPATH=build/python /usr/bin/python3 examples/cpg_env.py [--policy cpg|random] [--world W] [--steps N]

Prints the episode's return (the sum of its rewards, = its fitness) and the trial's score as evaluate()
gives it.
"""
import argparse
import math

import numpy as np
import snakebot


class ChainCPG:
    """N phase oscillators, dphi_i/dt = 2 pi f + k sum_{neighbours j} sin(phi_j - phi_i - lag_ij), with
    lag_ij = +lag towards the head, -lag towards the tail. The outputs are the joints' desired angles:
    angle_h = amp_h sin(phi), angle_v = amp_v sin(phi + quarter) (a sidewinding wave, as the serpenoid's)."""

    def __init__(self, joints, rng, frequency=2.0, lag=1.8, coupling=4.0, amp_h=0.5, amp_v=0.5):
        self.phi = rng.uniform(0, 2 * math.pi, joints)  # the wave forms from a random start
        self.frequency, self.lag, self.coupling = frequency, lag, coupling
        self.amp_h, self.amp_v = amp_h, amp_v

    def step(self, dt):
        phi = self.phi
        pull = np.zeros_like(phi)
        pull[:-1] += np.sin(phi[1:] - phi[:-1] + self.lag)  # the next joint leads by -lag
        pull[1:] += np.sin(phi[:-1] - phi[1:] - self.lag)
        self.phi = phi + dt * (2 * math.pi * self.frequency + self.coupling * pull)
        return np.concatenate([self.amp_h * np.sin(self.phi), self.amp_v * np.sin(self.phi + math.pi / 2)])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--policy", choices=["cpg", "random"], default="cpg")
    parser.add_argument("--world", default=None)
    parser.add_argument("--steps", type=int, default=None, help="control steps (default: the trial's 180)")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    config = snakebot.Config()
    if args.steps:
        config.set("trial.steps", args.steps)
    env = snakebot.SnakebotEnv(world=args.world, config=config)
    obs, info = env.reset(seed=args.seed)
    cpg = ChainCPG(len(env.action_space.low) // 2, env.np_random)
    total = 0.0
    while True:
        if args.policy == "cpg":
            action = cpg.step(env.control_dt)
        else:
            action = env.np_random.uniform(env.action_space.low, env.action_space.high)
        obs, reward, terminated, truncated, info = env.step(action)
        total += reward
        if terminated or truncated:
            break
    com = obs[env.observation_slices["com"]]
    score = info["score"]
    print(f"{args.policy}: {info['step']} steps, return {total:.2f}, centre of mass at ({com[0]:.2f}, {com[1]:.2f})")
    print(f"RESULT return={total:.4f} fitness={score['fitness']:.4f} valid={score['valid']} "
          f"flags={','.join(score['flags']) or '-'} heading_deg={score['heading_deg']:.1f}")


if __name__ == "__main__":
    main()
