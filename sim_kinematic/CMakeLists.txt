# sim_kinematic: the kinematic world (docs/simulator.md).
#   walknet::sim_kinematic_core  KinematicWorld + scenario files; plain C++/Eigen, no LCM.
add_library(walknet_sim_kinematic_core
  src/world_config.cpp
  src/terrain.cpp
  src/kinematic_world.cpp)
target_include_directories(walknet_sim_kinematic_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(walknet_sim_kinematic_core
  PUBLIC walknet::kinematics walknet::legs walknet::config_file Eigen3::Eigen
  PRIVATE walknet::warnings)
target_compile_definitions(walknet_sim_kinematic_core PRIVATE WALKNET_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
add_library(walknet::sim_kinematic_core ALIAS walknet_sim_kinematic_core)
