# ajar::geometry: the robot's model of itself and the world (URDF chains, collision meshes, FCL checks,
# OMPL planning).
ajar_add_layer(geometry
  SOURCES
    src/kinematic_chain.cpp
    src/urdf_common.cpp
    src/urdf_loader.cpp
    src/articulated_object.cpp
    src/inverse_kinematics.cpp
    src/collision_world.cpp
    src/platform.cpp
    src/base_zone.cpp
    src/segment_box.cpp
    src/arm_collision_checker.cpp
    src/self_collision.cpp
    src/joint_trajectory.cpp
    src/approach_planner.cpp
    src/ompl_paths.cpp
    src/base_placement.cpp
    src/platform_clearance.cpp
    src/convex_hull.cpp
    src/mesh.cpp
  PUBLIC ajar::controller Eigen3::Eigen
  PRIVATE ajar_dep::urdfdom ajar_dep::tinyxml fcl ajar_dep::ompl assimp::assimp)
