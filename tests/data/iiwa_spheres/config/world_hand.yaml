# The test robot (tests/data/iiwa_spheres) wearing ajar's shipped parallel-jaw hand on its bare
# flange (robot.tool), before the default world's three mechanisms (world.yaml's scene).
gravity_m_per_s2: [0, 0, -9.81]
time_step_s: 0.001
params: ../../../../worlds/params/default.yaml

robot:
  urdf: ../urdf/iiwa_spheres.urdf
  base_link: iiwa_link_0
  ee_link: iiwa_link_ee
  actuation: torque
  srdf: iiwa_spheres.srdf
  tool: parallel_jaw                # mounted on iiwa_link_ee, the flange
  base_pose: {xyz_m: [0, 0, 0], rpy_deg: [0, 0, 0]}
  seed_posture_deg: [0, 40, 0, -70, 0, 40, 0]
  home_deg: [0, -30, 0, -90, 0, 30, 0]
scene: world.yaml
