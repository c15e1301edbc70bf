# The run analyser (docs/analysis.md): a pure core (metrics, summary JSON, SVG pictures,
# tick latency; no LCM), a reader from an LCM log into the core's structs, and walknet_analyse.
add_library(walknet_analysis_core
  src/run_record.cpp
  src/gait_timeline.cpp
  src/coordination_metrics.cpp
  src/run_summary.cpp
  src/behaviour_metrics.cpp
  src/expectations.cpp
  src/sweep_plot.cpp
  src/plots.cpp
  src/tick_latency.cpp
  src/output_file.cpp)
target_include_directories(walknet_analysis_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(walknet_analysis_core
  PUBLIC Eigen3::Eigen walknet::legs walknet::kinematics walknet::config_file nlohmann_json::nlohmann_json
  PRIVATE walknet::warnings)
add_library(walknet::analysis_core ALIAS walknet_analysis_core)

# The log reader: its own bounds-checked reader of the LCM log format (lcm_log_file.cpp;
# no LCM library: every byte of a log is hostile), every message through decodeChecked.
# Messages into the core's samples (no bus: the robustness benchmark records its in-process
# runs through it too, so that both see a run alike).
add_library(walknet_analysis_messages reader/src/message_conversion.cpp)
target_include_directories(walknet_analysis_messages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/reader/include)
target_link_libraries(walknet_analysis_messages
  PUBLIC walknet::analysis_core walknet::lcmtypes
  PRIVATE walknet::warnings)
add_library(walknet::analysis_messages ALIAS walknet_analysis_messages)

add_library(walknet_analysis_log_reader
  reader/src/lcm_log_file.cpp
  reader/src/run_log_reader.cpp)
target_include_directories(walknet_analysis_log_reader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/reader/include)
target_link_libraries(walknet_analysis_log_reader
  PUBLIC walknet::analysis_core walknet::analysis_messages walknet::lcmtypes walknet::message_bus
  PRIVATE walknet::warnings)
add_library(walknet::analysis_log_reader ALIAS walknet_analysis_log_reader)

add_executable(walknet_analyse app/main.cpp)
target_link_libraries(walknet_analyse PRIVATE
  walknet::analysis_log_reader walknet::analysis_core walknet::kinematics walknet::config_file
  walknet::scenario walknet::program CLI11::CLI11 spdlog::spdlog walknet::warnings)

# walknet_behaviour: the behaviour scenarios' helper for scripts/walk and scripts/behaviour
# (run defaults of a scenario, its expect: claims against summary.json, sweep tables and plots).
add_executable(walknet_behaviour app/behaviour_main.cpp)
target_link_libraries(walknet_behaviour PRIVATE
  walknet::analysis_core walknet::config_file CLI11::CLI11 nlohmann_json::nlohmann_json walknet::warnings)

# walknet_latency: per tick, the delay from the world's BODY_STATE to each agent's command,
# live on any LCM URL (docs/performance.md).
add_executable(walknet_latency app/latency_main.cpp)
target_link_libraries(walknet_latency PRIVATE
  walknet::analysis_core walknet::analysis_messages walknet::lcm_bus walknet::program CLI11::CLI11 spdlog::spdlog
  walknet::warnings)

# walknet_record: a logger with a deep queue, for complete logs of lockstep runs.
add_executable(walknet_record app/record_main.cpp)
target_link_libraries(walknet_record PRIVATE walknet::lcm_bus walknet::program PkgConfig::LCM CLI11::CLI11 walknet::warnings)
