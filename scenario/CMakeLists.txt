# scenario: the world a scenario file describes (WorldConfig: time step, start posture,
# terrain, disturbances) and its loader; plain C++/Eigen. The simulator builds its world
# from it, and the analyser reads a run's disturbances with it without the simulator.
add_library(walknet_scenario src/scenario.cpp)
target_include_directories(walknet_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(walknet_scenario
  PUBLIC walknet::legs walknet::config_file Eigen3::Eigen
  PRIVATE walknet::warnings)
target_compile_features(walknet_scenario PUBLIC cxx_std_17)
add_library(walknet::scenario ALIAS walknet_scenario)
