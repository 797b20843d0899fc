"""The Gymnasium environment `ajar/OpenMechanism-v0`, registered when gymnasium is importable.

    env = gymnasium.make("ajar/OpenMechanism-v0", world="worlds/kitchen.yaml", mechanism="drawer")

It is ajar.Episode behind gymnasium.Env (the same observations, actions, reward and ends);
`action=None` is not a Gymnasium action, so a step always sends an action of `action_mode`.
"""

import numpy as np


def register():
    import gymnasium

    if "ajar/OpenMechanism-v0" not in gymnasium.registry:
        gymnasium.register(id="ajar/OpenMechanism-v0", entry_point="ajar._gym:OpenMechanismEnv")


def _env_class():
    import gymnasium
    from gymnasium import spaces

    import ajar

    class OpenMechanismEnv(gymnasium.Env):
        metadata = {"render_modes": []}

        def __init__(self, world="worlds/kitchen.yaml", mechanism="drawer", **episode_options):
            self._world = ajar.load_world(world) if isinstance(world, str) else world
            self._episode = ajar.Episode(self._world, mechanism, **episode_options)
            n = self._episode.num_joints
            self.action_space = spaces.Box(-np.inf, np.inf, (self._episode.action_size,), np.float64)
            obs, _ = self._episode.reset()
            self.observation_space = spaces.Dict({
                key: spaces.Box(-np.inf, np.inf, np.shape(value), np.float64)
                for key, value in obs.items() if key not in ("estimate_valid",)
            } | {"estimate_valid": spaces.Discrete(2)})
            self._n = n

        def reset(self, *, seed=None, options=None):
            super().reset(seed=seed)
            return self._episode.reset(seed=seed)

        def step(self, action):
            return self._episode.step(np.asarray(action, dtype=np.float64))

    return OpenMechanismEnv


def __getattr__(name):  # the class is made on first use, with gymnasium imported
    if name == "OpenMechanismEnv":
        cls = _env_class()
        globals()[name] = cls
        return cls
    raise AttributeError(name)
