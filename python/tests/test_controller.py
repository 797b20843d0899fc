"""A controller written in Python, run by the C++ episode."""

import numpy as np
import pytest

import ajar
from pull import Pull


def test_python_pull_opens_the_kitchen_drawer(kitchen):
    result = ajar.run_episode(kitchen, "drawer", controller=Pull(), start="grasped")
    assert result["success"] is True, result["reason"]
    assert result["controller"] == "pull"
    assert result["time_s"] < 6
    assert result["peak_force_N"] < 40
    assert result.traceback is None


def test_python_pull_is_deterministic_and_traced(kitchen):
    a = ajar.run_episode(kitchen, "drawer", controller=Pull, start="grasped", trace=True)
    b = ajar.run_episode(kitchen, "drawer", controller=Pull, start="grasped", trace=True)
    assert a["steps"] == b["steps"]
    for name in a.trace:
        assert np.array_equal(a.trace[name], b.trace[name], equal_nan=True), name
    # The telemetry's set-point is the command the controller sent.
    assert np.isfinite(a.trace["q_d0_rad"]).all()


class RaisesAt(ajar.Controller):
    def __init__(self, step):
        self.step = step
        self.calls = 0

    def start(self, context):
        self.n = context.num_joints

    def update(self, state):
        self.calls += 1
        if self.calls == self.step:
            1 / 0
        return ajar.Command.setpoint(state.q)


def test_an_exception_in_update_ends_the_episode_with_its_traceback(kitchen):
    controller = RaisesAt(50)
    result = ajar.run_episode(kitchen, "drawer", controller=controller, start="grasped")
    assert result["success"] is False
    assert result["reason"] == "controller-error: ZeroDivisionError: division by zero"
    assert controller.calls == 50
    assert result["steps"] == 49  # the failed cycle's command never reached the robot
    assert "ZeroDivisionError" in result.traceback
    assert "test_controller.py" in result.traceback and "1 / 0" in result.traceback
    # The process goes on, and so do episodes.
    assert ajar.run_episode(kitchen, "drawer", start="grasped")["success"] is True


class RaisesInStart(ajar.Controller):
    def start(self, context):
        raise RuntimeError("no calibration")

    def update(self, state):
        return ajar.Command.setpoint(state.q)


class ReturnsNothing(ajar.Controller):
    def update(self, state):
        return None


class ReturnsNan(ajar.Controller):
    def update(self, state):
        return ajar.Command.setpoint(state.q * np.nan)


class ReturnsTorquesOfTheWrongSize(ajar.Controller):
    def update(self, state):
        return ajar.Command.torque(np.zeros(3))


def test_broken_controllers_end_as_controller_errors(kitchen):
    start = ajar.run_episode(kitchen, "drawer", controller=RaisesInStart(), start="grasped")
    assert start["reason"] == "controller-error: Start() threw: RuntimeError: no calibration"
    assert "no calibration" in start.traceback
    nothing = ajar.run_episode(kitchen, "drawer", controller=ReturnsNothing(), start="grasped")
    assert nothing["reason"].startswith("controller-error: update() must return an ajar.Command")
    nan = ajar.run_episode(kitchen, "drawer", controller=ReturnsNan(), start="grasped")
    assert nan["reason"].startswith("controller-error: ") and "finite" in nan["reason"]
    size = ajar.run_episode(kitchen, "drawer", controller=ReturnsTorquesOfTheWrongSize(),
                            start="grasped")
    assert size["reason"].startswith("controller-error: ") and size["steps"] == 0


class KeepsContext(ajar.Controller):
    def start(self, context):
        self.context = context
        self.X_WE = context.hand_pose(np.zeros(context.num_joints))
        self.J = context.jacobian(np.zeros(context.num_joints))

    def update(self, state):
        return ajar.Command.setpoint(state.q)


def test_context_gives_the_model_and_lives_with_the_episode(kitchen):
    controller = KeepsContext()
    ajar.run_episode(kitchen, "drawer", controller=controller, start="grasped")
    assert controller.X_WE.shape == (4, 4) and controller.J.shape == (6, 7)
    assert np.allclose(controller.X_WE[:3, :3] @ controller.X_WE[:3, :3].T, np.eye(3))
    with pytest.raises(RuntimeError, match="ended"):
        controller.context.hand_position(np.zeros(7))


def test_a_controller_of_the_wrong_kind_is_a_type_error(kitchen):
    with pytest.raises(TypeError):
        ajar.run_episode(kitchen, "drawer", controller=42, start="grasped")


def test_commands_carry_their_mode():
    assert ajar.Command.setpoint(np.zeros(7)).mode == "setpoint"
    assert ajar.Command.torque(np.zeros(7)).mode == "torque"
    assert ajar.Command.velocity(np.zeros(6)).mode == "velocity"
    assert ajar.Command.velocity(np.zeros(6), base_velocity=np.ones(3)).mode == "velocity"
    with pytest.raises(ValueError, match="at most 7"):
        ajar.Command.setpoint(np.zeros(8))
