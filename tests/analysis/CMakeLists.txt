# Tests of the run analyser (docs/analysis.md).
walknet_add_test(run_summary_test.cpp LIBS walknet::analysis_core)
