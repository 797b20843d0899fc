"""Where gymnasium is importable, `import ajar` registers ajar/OpenMechanism-v0. Gymnasium is not
packaged for Debian 12, so this runs the registration against a stand-in with the names ajar uses
(gymnasium.register, registry, Env, spaces.Box/Dict/Discrete)."""

import os
import subprocess
import sys
import textwrap

STAND_IN = '''
registry = {}
def register(id, entry_point):
    registry[id] = entry_point
class Env:
    def reset(self, *, seed=None, options=None):
        self.np_random_seed = seed
'''
SPACES = '''
class Box:
    def __init__(self, low, high, shape, dtype):
        self.shape = tuple(shape)
class Discrete:
    def __init__(self, n):
        self.n = n
class Dict(dict):
    pass
'''


def test_environment_registered_and_stepped_through_gymnasiums_names(tmp_path, root):
    package = tmp_path / "gymnasium"
    package.mkdir()
    (package / "__init__.py").write_text(STAND_IN)
    (package / "spaces.py").write_text(SPACES)
    code = textwrap.dedent('''
        import importlib, numpy as np, gymnasium, ajar
        entry = gymnasium.registry["ajar/OpenMechanism-v0"]
        module, name = entry.split(":")
        env = getattr(importlib.import_module(module), name)(world="worlds/kitchen.yaml",
                                                             mechanism="drawer")
        obs, info = env.reset(seed=1)
        print(env.action_space.shape, env.observation_space["q"].shape)
        obs, reward, terminated, truncated, info = env.step(obs["q"])
        print(terminated, truncated, "opening" in info)
    ''')
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(tmp_path), env.get("PYTHONPATH", "")])
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True,
                         cwd=root, env=env).stdout.split("\n")
    assert out[0] == "(7,) (7,)"
    assert out[1] == "False False True"
