# The robustness benchmark (docs/robustness.md): randomised episodes of the closed loop in
# one process. A pure library (no bus: the message converters only) and walknet_robustness.
add_library(walknet_robustness_core
  src/episode.cpp
  src/closed_loop.cpp
  src/episode_result.cpp
  src/benchmark.cpp
  src/report.cpp
  src/leg_trace.cpp)
target_include_directories(walknet_robustness_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(walknet_robustness_core
  PUBLIC walknet::leg_agent_core walknet::sim_kinematic_core walknet::body_supervisor_core walknet::analysis_core
         nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE walknet::leg_agent_messages walknet::sim_kinematic_messages walknet::analysis_messages walknet::config_file
          yaml-cpp walknet::warnings)
add_library(walknet::robustness_core ALIAS walknet_robustness_core)

add_executable(walknet_robustness app/robustness_main.cpp)
target_link_libraries(walknet_robustness PRIVATE walknet::robustness_core walknet::config_file CLI11::CLI11 walknet::warnings)
# --world mujoco where the physical world is built (sim_mujoco/CMakeLists.txt).
if(TARGET walknet::sim_mujoco_core)
  target_link_libraries(walknet_robustness PRIVATE walknet::sim_mujoco_core)
  target_compile_definitions(walknet_robustness PRIVATE WALKNET_WITH_MUJOCO)
endif()
