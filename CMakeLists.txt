cmake_minimum_required(VERSION 3.22)
project(walknet VERSION 0.1.0 LANGUAGES CXX)

# Walknet (Cruse et al. 1998) as six leg-agent processes over LCM. See README.md.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Programs find the shipped config/ at run time relative to their own executable
# (config_file/include/walknet/config_dir.hpp): in an installed tree at
# <prefix>/share/walknet/config; the build tree gets the same layout, the directory being a
# link to the source tree's config/. Tests and fuzz harnesses, one level below the build
# tree's root like bin/, see the same link.
set(WALKNET_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/walknet)
file(RELATIVE_PATH WALKNET_CONFIG_DIR_FROM_BIN /${CMAKE_INSTALL_BINDIR} /${WALKNET_INSTALL_DATADIR}/config)
cmake_path(ABSOLUTE_PATH WALKNET_CONFIG_DIR_FROM_BIN BASE_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} NORMALIZE
           OUTPUT_VARIABLE build_tree_config_dir)
cmake_path(GET build_tree_config_dir PARENT_PATH build_tree_data_dir)
file(MAKE_DIRECTORY ${build_tree_data_dir})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/config ${build_tree_config_dir} SYMBOLIC)

option(WALKNET_BUILD_TESTS "Build the GoogleTest suites" ON)
option(WALKNET_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# libFuzzer harnesses in fuzz/ (docs/fuzzing.md); needs -DCMAKE_CXX_COMPILER=clang++.
option(WALKNET_FUZZ "Build the libFuzzer harnesses (fuzz/, target walknet_fuzzers)" OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(Java COMPONENTS Development)

# Every first-party target gets these through walknet_warnings, never through global flags.
add_library(walknet_warnings INTERFACE)
target_compile_options(walknet_warnings INTERFACE -Wall -Wextra -Wpedantic)
target_compile_features(walknet_warnings INTERFACE cxx_std_17)
add_library(walknet::warnings ALIAS walknet_warnings)

if(WALKNET_BUILD_TESTS OR WALKNET_FUZZ)
  enable_testing()
endif()
if(WALKNET_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(WALKNET_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

add_subdirectory(lcmtypes)
add_subdirectory(legs)
add_subdirectory(clock)
add_subdirectory(message_bus)
add_subdirectory(program)
add_subdirectory(config_file)
add_subdirectory(kinematics)
add_subdirectory(scenario)
add_subdirectory(actuator)
add_subdirectory(sim_kinematic)
add_subdirectory(sim_mujoco)
add_subdirectory(leg_agent)
add_subdirectory(body_supervisor)
add_subdirectory(hw_bridge)
add_subdirectory(analysis)
add_subdirectory(robustness)
add_subdirectory(launcher)
add_subdirectory(viewer)

# What ./scripts/walk starts (and so builds, with what they link): the first walk of a fresh
# clone does not wait for the tests.
add_custom_target(walknet_walk)
add_dependencies(walknet_walk
  walknet_keygen walknet_record body_supervisor leg_agent sim_kinematic walknet_analyse walknet_behaviour)
# ./scripts/walk --world mujoco (sim_mujoco/ builds it only where MuJoCo is).
if(TARGET sim_mujoco)
  add_dependencies(walknet_walk sim_mujoco)
endif()
# ./scripts/walk --view (viewer/ builds it only where its packages are).
if(TARGET walknet_view)
  add_dependencies(walknet_walk walknet_view)
endif()

include(cmake/walknet_install.cmake)
include(cmake/walknet_package.cmake)

if(WALKNET_BUILD_TESTS)
  add_subdirectory(tests)
endif()
# Last: it instruments targets of the directories above.
if(WALKNET_FUZZ)
  add_subdirectory(fuzz)
endif()
