"""ajar.Episode: reset/step in Gymnasium's API."""

import numpy as np
import pytest

import ajar

WALL = {"wall_time_s", "plan_time_ms"}


def test_observations_are_what_the_robot_senses(kitchen):
    ep = ajar.Episode(kitchen, "drawer", start="grasped")
    obs, info = ep.reset(seed=0)
    assert ep.action_mode == "setpoint" and ep.action_size == 7
    assert set(obs) == {"time_s", "q", "qdot", "tau_J", "d_hat", "estimate_valid", "f_hat"}
    assert obs["q"].shape == obs["qdot"].shape == obs["tau_J"].shape == (7,)
    assert obs["d_hat"].shape == obs["f_hat"].shape == (3,)
    assert obs["time_s"] == 0.0
    for truth in ("opening", "p_WH", "tangent_W", "f_WH"):
        assert truth in info and truth not in obs
    obs, reward, terminated, truncated, info = ep.step()
    assert isinstance(reward, float) and not terminated and not truncated
    assert obs["time_s"] == pytest.approx(0.001)


def test_mobile_robot_senses_its_wrist_and_odometry(root):
    mobile = ajar.load_world(root / "worlds/mobile.yaml")
    ep = ajar.Episode(mobile, mobile.mechanisms[0], start="grasped")
    obs, info = ep.reset()
    assert ep.action_mode == "velocity" and ep.action_size == ep.num_joints + 3
    assert obs["wrench"].shape == (6,) and obs["base_pose"].shape == (3,)
    assert "tau_J" not in obs and info["X_WP"].shape == (4, 4)


def test_stepping_with_the_own_law_is_run_episode(kitchen):
    ep = ajar.Episode(kitchen, "drawer", start="grasped", seed=4)
    obs, info = ep.reset()
    opening0, total = info["opening"], 0.0
    while True:
        obs, reward, terminated, truncated, info = ep.step(None)
        total += reward
        if terminated or truncated:
            break
    result = ep.result()
    assert terminated and not truncated and info["reason"] == "target-reached"
    direct = ajar.run_episode(kitchen, "drawer", start="grasped", seed=4)
    assert {k: v for k, v in result.items() if k not in WALL} == \
           {k: v for k, v in direct.items() if k not in WALL}
    # The default reward: progress towards the target (the force stayed under the limit).
    assert result["force_above_limit_share"] == 0
    assert total == pytest.approx((info["opening"] - opening0) / result["target"], rel=1e-9)
    # reset() runs the same episode again, bit for bit.
    ep.reset()
    while not ep.done:
        ep.step()
    assert {k: v for k, v in ep.result().items() if k not in WALL} == \
           {k: v for k, v in result.items() if k not in WALL}


def test_actions_drive_the_robot_and_the_end_is_truncated_at_the_time_limit(kitchen):
    ep = ajar.Episode(kitchen, "drawer", start="grasped",
                      reward=lambda obs, info: -abs(info["opening"]))
    obs, info = ep.reset()
    hold = obs["q"].copy()
    with pytest.raises(ValueError, match="expected 7 values"):
        ep.step(np.zeros(3))
    rewards = []
    while True:
        obs, reward, terminated, truncated, info = ep.step(hold)
        rewards.append(reward)
        if terminated or truncated:
            break
    assert truncated and not terminated and info["reason"] == "time-limit"
    assert abs(info["opening"]) < 0.005  # held at its set-point, the drawer hardly moved
    assert rewards[-1] == -abs(info["opening"])
    assert len(rewards) == ep.result()["steps"]
    with pytest.raises(RuntimeError, match="ended"):
        ep.step(hold)


def test_the_law_takes_over_again_after_actions(kitchen):
    ep = ajar.Episode(kitchen, "drawer", start="grasped")
    obs, info = ep.reset()
    hold = obs["q"].copy()
    for _ in range(500):
        obs, reward, terminated, truncated, info = ep.step(hold)
    assert abs(info["opening"]) < 0.002 and not terminated
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = ep.step(None)
    assert terminated and info["reason"] == "target-reached"
    assert obs["estimate_valid"] and obs["d_hat"] @ info["tangent_W"] > 0.99
