# ajar::robot: the robot side. What a real robot's controller would run: the controller interface
# and context, the composed control stacks of the paper's laws, the robot's own low-level joint
# layers, the built-in controller factories and the plugin loader. It uses controller/ and
# geometry/ only and takes plain parameter structs (robot_spec.h, controller_params.h): no
# simulator, no file reader.
ajar_add_layer(robot
  SOURCES
    src/setpoint_robot_controller.cpp
    src/mobile_robot_controller.cpp
    src/joint_layers.cpp
    src/builtin_controllers.cpp
    src/law_params.cpp
    src/controller_plugin.cpp
    src/robot_model.cpp
    src/start_grasp.cpp
  PUBLIC ajar::controller ajar::geometry
  PRIVATE ${CMAKE_DL_LIBS})
