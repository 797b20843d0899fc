# ajar::robot: the robot side. What a real robot's controller would run: the controller interface
# and context, the composed control stacks of the paper's laws, the robot's own low-level joint
# layers, the built-in controller factories and the plugin loader. It uses controller/ and
# geometry/ only and takes plain parameter structs (robot_spec.h, controller_params.h): no
# simulator, no file reader.
add_library(ajar_robot
  src/setpoint_robot_controller.cpp
  src/mobile_robot_controller.cpp
  src/joint_layers.cpp
  src/builtin_controllers.cpp
  src/law_params.cpp
  src/controller_plugin.cpp
  src/robot_model.cpp
  src/start_grasp.cpp
)
add_library(ajar::robot ALIAS ajar_robot)
set_target_properties(ajar_robot PROPERTIES EXPORT_NAME robot)
target_include_directories(ajar_robot PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ajar_robot PUBLIC ajar::controller ajar::geometry PRIVATE ${CMAKE_DL_LIBS})
ajar_set_warnings(ajar_robot)
