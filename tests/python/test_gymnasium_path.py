"""The gymnasium path of snakebot.env (Debian 12 has no gymnasium): with a stand-in module providing the
names env.py uses (Env, spaces.Box, register, registry), the class is an Env, its spaces Boxes and
Snakebot-v0 registered. The stand-in checks the calls' signatures as Gymnasium 0.29/1.0 define them."""
import subprocess
import sys
import textwrap

STAND_IN = textwrap.dedent('''
    import sys, types
    import numpy as np
    gym = types.ModuleType("gymnasium")
    spaces = types.ModuleType("gymnasium.spaces")
    class Env:
        def reset(self, *, seed=None, options=None):
            self.np_random = np.random.default_rng(seed)
    class Box:
        def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
            self.low, self.high, self.dtype = np.asarray(low, dtype), np.asarray(high, dtype), dtype
            self.shape = self.low.shape
    registry = {}
    def register(id, entry_point, **kwargs):
        registry[id] = entry_point
    gym.Env, gym.registry, gym.register, gym.spaces, spaces.Box = Env, registry, register, spaces, Box
    sys.modules["gymnasium"], sys.modules["gymnasium.spaces"] = gym, spaces
    import numpy as np, snakebot, gymnasium
    env = snakebot.SnakebotEnv()
    assert isinstance(env, gymnasium.Env)
    assert isinstance(env.action_space, Box) and isinstance(env.observation_space, Box)
    assert env.action_space.shape == (28,) and env.observation_space.shape == (77,)
    assert gymnasium.registry["Snakebot-v0"] == "snakebot.env:SnakebotEnv"
    obs, info = env.reset(seed=5)
    first = env.np_random.uniform()
    env.reset(seed=5)
    assert env.np_random.uniform() == first
    assert env.step(np.zeros(28))[4]["step"] == 1
    print("ok")
''')


def test_with_gymnasium_the_env_is_a_gymnasium_env():
    done = subprocess.run([sys.executable, "-c", STAND_IN], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0 and done.stdout.strip() == "ok", done.stderr
