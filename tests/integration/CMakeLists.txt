# The whole system as real processes over udpm:// (scripts/walk --no-build).
walknet_add_test(walk_multiprocess_test.cpp LIBS nlohmann_json::nlohmann_json)
# It starts nine processes and needs the programs; run it alone so that its timing is not
# squeezed by other multi-process tests on two cores.
add_dependencies(walk_multiprocess_test sim_kinematic leg_agent body_supervisor walknet_analyse walknet_record)
set_property(DIRECTORY APPEND PROPERTY LABELS integration)
