# launcher: walknet_launch starts a deployment (config/deployments/) on one or many hosts.
add_library(walknet_launcher_core src/deployment.cpp)
target_include_directories(walknet_launcher_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(walknet_launcher_core PRIVATE walknet::config_file walknet::warnings)
target_compile_features(walknet_launcher_core PUBLIC cxx_std_17)
add_library(walknet::launcher_core ALIAS walknet_launcher_core)

# The OS side: fork/exec, process groups, logs.
add_library(walknet_launcher_processes src/process_group.cpp)
target_link_libraries(walknet_launcher_processes
  PUBLIC walknet::launcher_core
  PRIVATE nlohmann_json::nlohmann_json walknet::warnings)
add_library(walknet::launcher_processes ALIAS walknet_launcher_processes)

add_executable(walknet_launch app/launcher_main.cpp)
target_link_libraries(walknet_launch PRIVATE walknet::launcher_processes walknet::config_file walknet::program
  CLI11::CLI11 walknet::warnings)
