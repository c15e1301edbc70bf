# leg_agent: one Walknet leg controller per process.
#   walknet::leg_agent_core  the nets and rules (pure C++/Eigen)
#   walknet::leg_agent_node  wiring to the message bus: converter + tick bookkeeping
#   leg_agent                the program (thin main)
#   train_target_net         off-line training of the rule-4 target nets
add_library(walknet_leg_agent_core
  src/parameters.cpp
  src/selector_net.cpp
  src/swing_net.cpp
  src/stance_net.cpp
  src/speed_control.cpp
  src/coordination_rules.cpp
  src/target_net.cpp
  src/target_net_training.cpp
  src/ground_plane.cpp
  src/leg_controller.cpp)
target_include_directories(walknet_leg_agent_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(walknet_leg_agent_core
  PUBLIC walknet::kinematics walknet::legs
  PRIVATE walknet::config_file walknet::warnings)
add_library(walknet::leg_agent_core ALIAS walknet_leg_agent_core)

add_executable(train_target_net tools/train_target_net.cpp)
target_link_libraries(train_target_net PRIVATE walknet::leg_agent_core walknet::config_file CLI11::CLI11 walknet::warnings)

# The converter between the LCM types and the controller's structs (no bus: the robustness
# benchmark's in-process loop uses it too).
add_library(walknet_leg_agent_messages src/messages.cpp)
target_link_libraries(walknet_leg_agent_messages
  PUBLIC walknet::leg_agent_core walknet::lcmtypes
  PRIVATE walknet::warnings)
add_library(walknet::leg_agent_messages ALIAS walknet_leg_agent_messages)

add_library(walknet_leg_agent_node src/leg_agent_node.cpp)
target_link_libraries(walknet_leg_agent_node
  PUBLIC walknet::leg_agent_core walknet::leg_agent_messages walknet::message_bus
  PRIVATE spdlog::spdlog walknet::warnings)
add_library(walknet::leg_agent_node ALIAS walknet_leg_agent_node)

add_executable(leg_agent app/leg_agent_main.cpp)
target_link_libraries(leg_agent PRIVATE walknet::leg_agent_node walknet::lcm_bus walknet::program walknet::config_file
  CLI11::CLI11 spdlog::spdlog walknet::warnings)
