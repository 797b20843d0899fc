"""A controller in Python that opens the kitchen's drawer: a Cartesian pull along the task's first
guess through the LWR's joint set-points (examples/pull_controller's law, in Python).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/pull_drawer.py
"""
import numpy as np

import ajar


class Pull(ajar.Controller):
    name = "pull"
    speed_m_per_s, max_lead_m, damping_m = 0.08, 0.03, 0.05

    def start(self, context):
        self.model, self.dt = context, context.control_period_s
        self.u = self.estimate_W = context.initial_direction_W  # the guess; never learnt better
        self.q_d = None

    def update(self, state):
        if self.q_d is None:  # the set-point starts where the arm is
            self.q_d, self.p_d = state.q, self.model.hand_position(state.q)
        # p_d advances along u, at most max_lead ahead of the hand along u.
        self.p_d = self.p_d + self.speed_m_per_s * self.dt * self.u
        lead = (self.p_d - self.model.hand_position(state.q)) @ self.u
        self.p_d -= max(0.0, lead - self.max_lead_m) * self.u
        # q_d follows p_d: one damped least-squares step on the set-point arm.
        J = self.model.jacobian(self.q_d)[:3]
        e = self.p_d - self.model.hand_position(self.q_d)
        step = J.T @ np.linalg.solve(J @ J.T + self.damping_m**2 * np.eye(3), e)
        self.q_d = np.minimum(np.maximum(self.q_d + step, self.model.joint_lower),
                              self.model.joint_upper)
        return ajar.Command.setpoint(self.q_d)


if __name__ == "__main__":
    world = ajar.load_world("worlds/kitchen.yaml")
    result = ajar.run_episode(world, "drawer", controller=Pull(), start="grasped")
    print("%s: %s, opening %.3f of %.3f m in %.2f s, peak force %.1f N"
          % (result["controller"], result["reason"], result["opening"], result["target"],
             result["time_s"], result["peak_force_N"]))
