# Tests of the run analyser (docs/analysis.md).
walknet_add_test(run_summary_test.cpp LABELS unit LIBS walknet::analysis_core)
# Writes real LCM logs with lcm::LogFile and runs walknet_analyse on them.
walknet_add_test(run_log_reader_test.cpp LABELS unit
  LIBS walknet::analysis_log_reader walknet::analysis_core walknet::message_bus PkgConfig::LCM)
add_dependencies(run_log_reader_test walknet_analyse)
target_compile_definitions(run_log_reader_test PRIVATE WALKNET_ANALYSE="$<TARGET_FILE:walknet_analyse>")
# The bounds-checked LCM log format reader on hand-made bytes.
walknet_add_test(lcm_log_file_test.cpp LABELS unit LIBS walknet::analysis_log_reader)
walknet_add_test(plots_test.cpp LABELS unit LIBS walknet::analysis_core walknet::kinematics)
walknet_add_test(behaviour_metrics_test.cpp LABELS unit LIBS walknet::analysis_core walknet::kinematics walknet::config_file)
# The tick latency statistics and their message converters (walknet_latency).
walknet_add_test(tick_latency_test.cpp LABELS unit LIBS walknet::analysis_core walknet::analysis_messages)
