# Tests of the run analyser (docs/analysis.md).
walknet_add_test(run_summary_test.cpp LIBS walknet::analysis_core)
# Writes real LCM logs with lcm::LogFile and runs walknet_analyse on them.
walknet_add_test(run_log_reader_test.cpp
  LIBS walknet::analysis_log_reader walknet::analysis_core walknet::message_bus PkgConfig::LCM)
add_dependencies(run_log_reader_test walknet_analyse)
target_compile_definitions(run_log_reader_test PRIVATE WALKNET_ANALYSE="$<TARGET_FILE:walknet_analyse>")
walknet_add_test(plots_test.cpp LIBS walknet::analysis_core walknet::kinematics)
walknet_add_test(behaviour_metrics_test.cpp LIBS walknet::analysis_core walknet::kinematics walknet::config_file)
