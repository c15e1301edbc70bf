# sim_mujoco: the physical world on MuJoCo (docs/simulator.md, "The physical world").
# Debian's libmujoco-dev (2.2.2) ships no CMake config: the header and library are found
# by name. Without them the physical world is not built (the rest of walknet does not
# need it); ./scripts/test installs the package.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY NAMES mujoco)
if(NOT MUJOCO_INCLUDE_DIR OR NOT MUJOCO_LIBRARY)
  message(STATUS "MuJoCo not found (mujoco/mujoco.h, libmujoco.so; Debian: libmujoco-dev): sim_mujoco not built")
  return()
endif()
message(STATUS "MuJoCo: ${MUJOCO_LIBRARY}")
add_library(walknet_mujoco_lib INTERFACE)
target_include_directories(walknet_mujoco_lib SYSTEM INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(walknet_mujoco_lib INTERFACE ${MUJOCO_LIBRARY})

#   walknet::sim_mujoco_core  MujocoWorld, a World (sim_kinematic/world.hpp); no LCM.
add_library(walknet_sim_mujoco_core src/mujoco_world.cpp)
target_include_directories(walknet_sim_mujoco_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(walknet_sim_mujoco_core
  PUBLIC walknet::sim_kinematic_core walknet::kinematics walknet::scenario Eigen3::Eigen
  PRIVATE walknet_mujoco_lib walknet::warnings)
add_library(walknet::sim_mujoco_core ALIAS walknet_sim_mujoco_core)

#   walknet::sim_mujoco_can  the CAN mode: MujocoMotorWorld, the physical world behind
#   sim_kinematic's WorldMotors (the robot's 18 motors on CAN for hw_bridge); no LCM.
add_library(walknet_sim_mujoco_can src/mujoco_motors.cpp)
target_link_libraries(walknet_sim_mujoco_can
  PUBLIC walknet::sim_mujoco_core walknet::sim_kinematic_can
  PRIVATE walknet::warnings)
add_library(walknet::sim_mujoco_can ALIAS walknet_sim_mujoco_can)

# The process: SimNode (sim_kinematic's node, on any World) over LCM, or CanMotorsNode
# (--io can).
add_executable(sim_mujoco src/main.cpp)
target_link_libraries(sim_mujoco PRIVATE walknet::sim_mujoco_core walknet::sim_mujoco_can walknet::sim_kinematic_node walknet::lcm_bus
                                         walknet::program walknet::config_file CLI11::CLI11 spdlog::spdlog walknet::warnings)
# mujoco_walk_probe [v_ref duration beta_kp alpha_gamma_kp friction cone impratio noslip]:
# the closed loop in the physical world on flat ground; prints distance, falls, slip.
add_executable(mujoco_walk_probe bench/walk_probe.cpp)
target_link_libraries(mujoco_walk_probe PRIVATE walknet::sim_mujoco_core walknet::robustness_core walknet::config_file
                                                walknet::warnings)

if(WALKNET_BUILD_BENCHMARKS)
  add_executable(sim_mujoco_bench bench/physics_bench.cpp)
  target_link_libraries(sim_mujoco_bench PRIVATE walknet::sim_mujoco_core walknet::robustness_core walknet::config_file
                                                 benchmark::benchmark walknet::warnings)
endif()
