# hw_bridge: the same leg agents on a real hexapod. Joint actuators over SocketCAN with
# the MIT Mini-Cheetah protocol (walknet::actuator, actuator/); see docs/hardware.md.

# The pure bridge core and the CAN bus load (no LCM).
add_library(walknet_hw_bridge_core
  src/hardware_bridge.cpp
  src/bus_load.cpp)
target_include_directories(walknet_hw_bridge_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(walknet_hw_bridge_core
  PUBLIC walknet::actuator walknet::kinematics walknet::legs walknet::clock
  PRIVATE walknet::config_file walknet::warnings)
add_library(walknet::hw_bridge_core ALIAS walknet_hw_bridge_core)

# Converters between the lcm types and the core's structs.
add_library(walknet_hw_bridge_messages src/bridge_messages.cpp)
target_link_libraries(walknet_hw_bridge_messages
  PUBLIC walknet::hw_bridge_core walknet::lcmtypes
  PRIVATE walknet::warnings)
add_library(walknet::hw_bridge_messages ALIAS walknet_hw_bridge_messages)

# The process's cycle on an injected MessageBus, Clock and CAN wait (BridgeNode).
add_library(walknet_hw_bridge_node src/bridge_node.cpp)
target_link_libraries(walknet_hw_bridge_node
  PUBLIC walknet::hw_bridge_core walknet::message_bus walknet::analysis_core
  PRIVATE walknet::hw_bridge_messages spdlog::spdlog walknet::warnings)
add_library(walknet::hw_bridge_node ALIAS walknet_hw_bridge_node)

add_executable(hw_bridge apps/hw_bridge_main.cpp)
target_link_libraries(hw_bridge PRIVATE walknet::hw_bridge_node walknet::lcm_bus walknet::program walknet::config_file
  spdlog::spdlog CLI11::CLI11 walknet::warnings)

add_executable(motor_emulator apps/motor_emulator_main.cpp)
target_link_libraries(motor_emulator PRIVATE walknet::actuator walknet::program walknet::config_file
  spdlog::spdlog CLI11::CLI11 walknet::warnings)

# hw_bridge's node in one process (the waits on a fake clock, constant-velocity legs), for
# tests and the benchmark.
add_library(walknet_bridge_rig tools/bridge_rig.cpp)
target_include_directories(walknet_bridge_rig PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(walknet_bridge_rig PUBLIC walknet::hw_bridge_node PRIVATE walknet::warnings)
add_library(walknet::bridge_rig ALIAS walknet_bridge_rig)

if(WALKNET_BUILD_BENCHMARKS)
  add_executable(bridge_cycle_benchmark apps/bridge_cycle_benchmark.cpp)
  target_link_libraries(bridge_cycle_benchmark PRIVATE walknet::bridge_rig walknet::lcm_bus walknet::kinematics
    walknet::config_file benchmark::benchmark spdlog::spdlog walknet::warnings)
endif()

