# YAML configuration with errors that name the file, the field and the problem, and where
# the shipped configuration is at run time (config_dir.hpp).
add_library(walknet_config_file src/config_file.cpp src/config_dir.cpp)
target_include_directories(walknet_config_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(walknet_config_file PUBLIC yaml-cpp PRIVATE walknet::warnings)
target_compile_features(walknet_config_file PUBLIC cxx_std_17)
target_compile_definitions(walknet_config_file PRIVATE WALKNET_CONFIG_DIR_FROM_BIN="${WALKNET_CONFIG_DIR_FROM_BIN}")
add_library(walknet::config_file ALIAS walknet_config_file)
