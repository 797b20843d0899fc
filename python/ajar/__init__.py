"""ajar from Python: worlds, episodes, your own controller, sweeps (README.md, "ajar from Python").

    import ajar
    world = ajar.load_world("worlds/kitchen.yaml")
    result = ajar.run_episode(world, "drawer", start="grasped")
    print(result["success"], result["time_s"])

Everything runs in ajar's C++ episode (ajar._ajar), the one `ajar run` runs: a result holds every
field of `ajar run --json`, with the same values for the same inputs and seed (wall times aside).
The interpreter's lock is released while C++ works.
"""

import json
import os
import tempfile

from . import _ajar
from ._ajar import Command, ConfigError, Context, Mechanism, Params, State, World

__all__ = [
    "Command", "ConfigError", "Context", "Controller", "Episode", "EpisodeResult", "Mechanism",
    "Params", "State", "World", "bench", "load_params", "load_world", "random_mechanism",
    "read_trace", "run_episode", "summary",
]


def load_world(path, params=None):
    """Reads a world file (worlds/README.md) and the parameter file it names, or `params`.

    Raises ConfigError (with .file, .line, .field, .value, .expected) for an unusable file.
    `world.mechanisms` lists its mechanisms (`.name`, `.type`, `.target`, ...).
    """
    return _ajar._load_world(os.fspath(path), "" if params is None else os.fspath(params))


def _yaml_scalar(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_yaml_scalar(v) for v in value) + "]"
    return str(value)


def _override_list(overrides):
    """{dotted path: value} as (path, YAML text) pairs, as `ajar run --set PATH=VALUE` takes them."""
    return [(str(k), _yaml_scalar(v)) for k, v in dict(overrides or {}).items()]


def load_params(path, overrides=None, time_step_s=0.001):
    """A controller parameter file with overrides by dotted path, {"joint.kappa_d_N_per_s": 400}.

    The file and the overrides are checked now by the parameter reader (at `time_step_s`) and
    again, at the world's time step, when an episode uses them (`run_episode(..., params=...)`).
    Raises ConfigError naming the file ("<file> with <path> = <value>" for an override), line and
    field.
    """
    return _ajar._load_params(os.fspath(path), _override_list(overrides), float(time_step_s))


def random_mechanism(world, seed, ranges=None):
    """The mechanism `ajar run --random-mechanism SEED` draws for `world`'s robot (the shipped
    worlds/random_mechanisms.yaml, or the ranges file `ranges`). Pass it to run_episode with the
    same world."""
    if not isinstance(seed, int) or seed < 0 or seed >= 2**64:
        raise ValueError("seed: expected an integer in [0, 2^64 - 1], got %r" % (seed,))
    return _ajar._random_mechanism(world, seed, "" if ranges is None else os.fspath(ranges))


class Controller:
    """Your own controller, run by the C++ episode (the trampoline of ajar._ajar).

    Subclass it and define:
      start(context)  once, at the hand-over: `context` is the robot's ajar.Context (num_joints,
                      actuation, joint limits, control_period_s, X_WB, initial_direction_W, and
                      its model's hand_pose(q), hand_position(q), jacobian(q)); valid during the
                      episode only.
      update(state)   every control period (1 ms): `state` is an ajar.State (time_s, q, qdot,
                      tau_J, wrench, base_pose, base_velocity: NumPy arrays or None); return an
                      ajar.Command (Command.setpoint(q_d), Command.torque(tau) or
                      Command.velocity(qdot, base_velocity)).
    Optional class attributes: `name` (the result's "controller"; default: the class name),
    `force_limit_N` (the limit it keeps the force under, for force_above_limit_share) and
    `estimate_W`, the constraint estimate it keeps (3 values; read after each update for
    max_estimate_error_deg; default: the task's first guess).

    An exception raised in update() ends the episode `controller-error: <Type>: <message>`, with
    the traceback in the result's `.traceback`; one in start(), `controller-error: Start() threw:
    <Type>: <message>`. The program goes on.
    """

    name = None
    force_limit_N = None

    def start(self, context):
        pass

    def update(self, state):
        raise NotImplementedError("an ajar.Controller defines update(state) -> ajar.Command")


class EpisodeResult(dict):
    """One episode's outcome: a dict of every field of `ajar run --json` (result["success"],
    result["reason"], ...). `.trace`: with run_episode(trace=True), the trace's columns as NumPy
    arrays by name (README.md, `ajar run --trace`); `.trace_meta` its '# key: value' lines;
    `.traceback`: the formatted traceback of a Python controller that raised, else None."""

    def __init__(self, fields, trace=None, trace_meta=None, traceback=None):
        super().__init__(fields)
        self.trace = trace
        self.trace_meta = trace_meta
        self.traceback = traceback

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None


def read_trace(path):
    """A trace file of `ajar run --trace` as ({column: NumPy array}, {key: value of '# ' lines})."""
    import numpy as np

    meta, names, rows = {}, None, []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                key, _, value = line[1:].strip().partition(":")
                meta[key.strip()] = value.strip()
            elif names is None:
                names = line.strip().split(",")
            elif line.strip():
                rows.append(line)
    data = (np.loadtxt(rows, delimiter=",", ndmin=2) if rows
            else np.zeros((0, len(names or []))))
    return {name: data[:, i].copy() for i, name in enumerate(names or [])}, meta


def _paths(params, faults):
    if isinstance(params, os.PathLike):
        params = os.fspath(params)
    return params, None if faults is None else os.fspath(faults)


def run_episode(world, mechanism, controller=None, start="home", params=None, faults=None,
                seed=0, trace=False, controller_plugin=None):
    """Runs one episode, as `ajar run` does, and returns its EpisodeResult.

    world       ajar.load_world(...)
    mechanism   a mechanism's name, one of world.mechanisms, or ajar.random_mechanism(world, seed)
    controller  None (the robot's own law: "joint" on the LWR, "cartesian" on the mobile
                manipulator), "joint", "follow", "cartesian", or an ajar.Controller (an instance,
                or a subclass: one is made for the episode)
    start       "home" (plan, approach, grasp; `ajar run`'s default) or "grasped"
    params      ajar.load_params(...), a dict of overrides by dotted path on the world's parameter
                file ({"joint.kappa_d_N_per_s": 400}, as --set), a parameter file's path, or None
    faults      a file with a `faults:` section (--faults), or None
    seed        the sensor noise's and the approach plan's seed (--seed)
    trace       True: the trace as NumPy arrays in result.trace; a path: also kept there (--trace)
    controller_plugin  a controller plugin's shared library (--controller-plugin)
    Raises ConfigError for an unusable file or override, ValueError/KeyError for a bad argument.
    """
    params, faults = _paths(params, faults)
    trace_path, temporary = "", None
    if trace is True:
        fd, temporary = tempfile.mkstemp(prefix="ajar-trace-", suffix=".csv")
        os.close(fd)
        trace_path = temporary
    elif trace:
        trace_path = os.fspath(trace)
    try:
        text, traceback = _ajar._run_episode(
            world, mechanism, controller, start, params, faults, int(seed), trace_path,
            "" if controller_plugin is None else os.fspath(controller_plugin))
        columns = meta = None
        if trace_path:
            columns, meta = read_trace(trace_path)
    finally:
        if temporary:
            os.unlink(temporary)
    return EpisodeResult(json.loads(text), columns, meta, traceback or None)


class Episode:
    """An episode to step by hand, in Gymnasium's API (gymnasium itself is not needed):

        ep = ajar.Episode(world, "drawer", start="grasped")
        obs, info = ep.reset(seed=0)
        while True:
            obs, reward, terminated, truncated, info = ep.step(None)   # ajar's own law acts
            if terminated or truncated:
                break
        print(ep.result())

    step(None) lets the episode's own controller (`controller`, as in run_episode) act for one
    control period; step(action) sends `action` instead, a command in `action_mode`: "setpoint"
    (joint set-points, rad, n values) or "torque" (N m) on a torque-controlled arm, "velocity"
    (joint velocities, rad/s, then the platform's velocity in W: n + 3 values) on the mobile
    manipulator. The law keeps running beside the actions (its estimator follows the motion), but
    its give-up verdict is ignored in a step an action drove.

    Observations (dict of NumPy arrays) are what the robot senses, through the parameter file's
    faults: time_s, q, qdot, tau_J (joint torque sensors) or wrench (wrist F/T, sensor frame),
    base_pose and base_velocity (odometry), and the law's estimator: d_hat, estimate_valid, f_hat.
    Ground truth is in `info` only: opening, opening_rate, p_WH, tangent_W, f_WH (the true handle
    force), sim_time_s, X_WP (a platform), and reason once the episode has ended.

    Reward (default): the progress towards the target, (opening - previous opening) / target,
    less force_penalty * max(0, |f_WH| / force_limit_N - 1) (the controller's stated limit);
    `reward=callable(obs, info) -> float` replaces it. terminated: the episode ended (target
    reached or failed); truncated: it reached its time limit.
    """

    def __init__(self, world, mechanism, controller=None, start="grasped", params=None,
                 faults=None, seed=0, action_mode=None, reward=None, force_penalty=0.01):
        params, faults = _paths(params, faults)
        self._core = _ajar._Episode(world, mechanism, controller, start, params, faults,
                                    int(seed), action_mode or "", reward, float(force_penalty))
        self.reset = self._core.reset
        self.step = self._core.step
        self.action_mode = self._core.action_mode
        self.action_size = self._core.action_size
        self.num_joints = self._core.num_joints
        self.force_limit_N = self._core.force_limit_N

    @property
    def done(self):
        return self._core.done

    def result(self):
        """The EpisodeResult so far (final once the episode has ended)."""
        return EpisodeResult(json.loads(self._core._result_json()), None, None,
                             self._core._traceback() or None)


def bench(suite_path, jobs=2, out=None, resume=False, controller=None, force=False):
    """Runs a suite (bench/suites/README.md) as `ajar bench SUITE --out OUT --jobs N [--resume]
    [--force]` and returns the output file's JSON lines as dicts (one per episode, by id order of
    writing).

    out=None writes bench-<suite name>.jsonl in the working folder, as the program does. As the
    program, it locks the file, refuses one that already holds lines (RuntimeError naming
    --resume and --force) unless `resume` or `force`, and lists the suite's inputs beside it.
    `controller`: an ajar.Controller subclass (or a callable making one) run in place of every
    group's law, as --controller-plugin does. The episodes run on `jobs` threads with the
    interpreter's lock released (a Python controller takes it for each of its calls).
    """
    lines = _ajar._bench(os.fspath(suite_path), int(jobs), "" if out is None else os.fspath(out),
                         bool(resume), bool(force), controller)
    return [json.loads(line) for line in lines]


def summary(paths, by=None, worst=3):
    """The rows of `ajar summary PATHS --json` (per group, mechanism or kind, controller and
    setting: n, successes, success_rate, ci95_low, ci95_high, the medians...) as a list of dicts.
    `by`: the --by keys ("kind,handle_radius_m:0.1"), `worst` as --worst."""
    if isinstance(paths, (str, os.PathLike)):
        paths = [paths]
    table = json.loads(_ajar._summary([os.fspath(p) for p in paths], by or "", int(worst)))
    return table["rows"]


try:  # an environment id where Gymnasium is importable (it is not a dependency)
    import gymnasium as _gymnasium  # noqa: F401
except ImportError:
    _gymnasium = None
if _gymnasium is not None:
    from . import _gym

    _gym.register()
