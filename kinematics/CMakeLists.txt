# Robot geometry, leg forward/inverse kinematics, the stance-foot body fit and the legs'
# statics: shared by the simulator, the leg agents (their own leg's kinematics) and the
# hardware bridge.
add_library(walknet_kinematics
  src/geometry.cpp
  src/leg_kinematics.cpp
  src/body_fit.cpp
  src/leg_odometry.cpp
  src/leg_statics.cpp)
target_include_directories(walknet_kinematics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(walknet_kinematics
  PUBLIC Eigen3::Eigen walknet::legs
  PRIVATE walknet::config_file walknet::warnings)
add_library(walknet::kinematics ALIAS walknet_kinematics)
