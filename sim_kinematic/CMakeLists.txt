# sim_kinematic: the kinematic world (docs/simulator.md).
#   walknet::sim_kinematic_core  KinematicWorld and its terrain, in the world a scenario
#   describes (walknet::scenario); plain C++/Eigen, no LCM.
add_library(walknet_sim_kinematic_core
  src/terrain.cpp
  src/world.cpp
  src/kinematic_world.cpp)
target_include_directories(walknet_sim_kinematic_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(walknet_sim_kinematic_core
  PUBLIC walknet::scenario walknet::kinematics walknet::legs walknet::config_file Eigen3::Eigen
  PRIVATE walknet::warnings)
add_library(walknet::sim_kinematic_core ALIAS walknet_sim_kinematic_core)

#   walknet::sim_kinematic_messages  converters between the world's structs and lcm types.
add_library(walknet_sim_kinematic_messages src/sim_messages.cpp)
target_link_libraries(walknet_sim_kinematic_messages
  PUBLIC walknet::sim_kinematic_core walknet::lcmtypes
  PRIVATE walknet::warnings)
add_library(walknet::sim_kinematic_messages ALIAS walknet_sim_kinematic_messages)

#   walknet::sim_kinematic_node  the process's logic on an injected MessageBus and Clock.
add_library(walknet_sim_kinematic_node src/sim_node.cpp)
target_link_libraries(walknet_sim_kinematic_node
  PUBLIC walknet::sim_kinematic_core walknet::message_bus
  PRIVATE walknet::sim_kinematic_messages spdlog::spdlog walknet::warnings)
add_library(walknet::sim_kinematic_node ALIAS walknet_sim_kinematic_node)

#   walknet::sim_kinematic_can  CAN mode: the world as the robot's motors for hw_bridge
#   (WorldMotors, the actuators' firmware model on the world's joints, pure; CanMotorsNode
#   on an injected MessageBus and Clock).
add_library(walknet_sim_kinematic_can src/can_motors.cpp src/can_motors_node.cpp)
target_link_libraries(walknet_sim_kinematic_can
  PUBLIC walknet::sim_kinematic_core walknet::actuator walknet::message_bus
  PRIVATE walknet::sim_kinematic_messages walknet::warnings)
add_library(walknet::sim_kinematic_can ALIAS walknet_sim_kinematic_can)

add_executable(sim_kinematic src/main.cpp)
target_link_libraries(sim_kinematic PRIVATE walknet::sim_kinematic_node walknet::sim_kinematic_can walknet::lcm_bus walknet::program
                                            CLI11::CLI11 spdlog::spdlog walknet::warnings)

#   walknet::scripted_legs  an open-loop tripod gait on the bus, for tests and benchmarks.
add_library(walknet_scripted_legs tools/scripted_legs.cpp)
target_include_directories(walknet_scripted_legs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(walknet_scripted_legs
  PUBLIC walknet::message_bus walknet::kinematics
  PRIVATE walknet::warnings)
add_library(walknet::scripted_legs ALIAS walknet_scripted_legs)

add_executable(scripted_legs tools/scripted_legs_main.cpp)
target_link_libraries(scripted_legs PRIVATE walknet::scripted_legs walknet::lcm_bus walknet::program walknet::config_file CLI11::CLI11
                                            spdlog::spdlog walknet::warnings)

if(WALKNET_BUILD_BENCHMARKS)
  add_executable(sim_kinematic_bench bench/world_bench.cpp)
  target_link_libraries(sim_kinematic_bench PRIVATE walknet::sim_kinematic_node walknet::scripted_legs
                                                    walknet::lcm_bus walknet::config_file benchmark::benchmark walknet::warnings)
endif()
