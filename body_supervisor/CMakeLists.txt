# body_supervisor: the setpoints (walking_on, v_ref, yaw_rate_ref) for the leg agents.
add_library(walknet_body_supervisor_core src/setpoint_profile.cpp src/health_monitor.cpp)
target_include_directories(walknet_body_supervisor_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(walknet_body_supervisor_core PUBLIC walknet::legs
  PRIVATE walknet::status_state walknet::config_file walknet::warnings)
target_compile_features(walknet_body_supervisor_core PUBLIC cxx_std_17)
add_library(walknet::body_supervisor_core ALIAS walknet_body_supervisor_core)

add_library(walknet_body_supervisor_node src/supervisor_node.cpp)
target_link_libraries(walknet_body_supervisor_node
  PUBLIC walknet::body_supervisor_core walknet::message_bus
  PRIVATE spdlog::spdlog walknet::warnings)
add_library(walknet::body_supervisor_node ALIAS walknet_body_supervisor_node)

add_executable(body_supervisor app/body_supervisor_main.cpp)
target_link_libraries(body_supervisor PRIVATE walknet::body_supervisor_node walknet::lcm_bus walknet::program walknet::config_file
  CLI11::CLI11 spdlog::spdlog walknet::warnings)
