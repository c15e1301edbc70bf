# The whole system as real processes over udpm:// (scripts/walk --no-build).
walknet_add_test(walk_multiprocess_test.cpp LABELS integration LIBS nlohmann_json::nlohmann_json)
# It starts nine processes and needs the programs; run it alone so that its timing is not
# squeezed by other multi-process tests on two cores.
add_dependencies(walk_multiprocess_test sim_kinematic leg_agent body_supervisor walknet_analyse walknet_record)

# walknet_latency attached to lockstep runs of the real programs and of walknet_lcm_baseline,
# and fed hostile datagrams (about 15 s; alone: each run is nine processes).
walknet_add_test(latency_tool_test.cpp LABELS integration LIBS walknet::message_bus PROPERTIES RUN_SERIAL TRUE TIMEOUT 180)
add_dependencies(latency_tool_test walknet_latency walknet_lcm_baseline walknet_keygen sim_kinematic leg_agent body_supervisor)

walknet_add_test(eight_components_memq_test.cpp LABELS unit
  LIBS walknet::sim_kinematic_node walknet::leg_agent_node walknet::body_supervisor_node walknet::lcm_bus walknet::config_file)
# The obstacle claim at 29 placements of the bar, in one process (about 25 s): a behaviour.
walknet_add_test(obstacle_sweep_test.cpp LABELS behaviour
  LIBS walknet::sim_kinematic_node walknet::leg_agent_node walknet::body_supervisor_node walknet::lcm_bus walknet::config_file)

if(WALKNET_BUILD_BENCHMARKS)
  add_executable(closed_loop_benchmark closed_loop_benchmark.cpp)
  target_link_libraries(closed_loop_benchmark PRIVATE walknet::sim_kinematic_node walknet::leg_agent_node
    walknet::body_supervisor_node walknet::lcm_bus walknet::config_file walknet::robustness_core benchmark::benchmark
    walknet::warnings)
  target_compile_definitions(closed_loop_benchmark PRIVATE WALKNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
