# libFuzzer harnesses (docs/fuzzing.md): every byte from a file or the CAN bus is hostile.
# Only with -DWALKNET_FUZZ=ON and clang:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DWALKNET_FUZZ=ON \
#         -DWALKNET_BUILD_TESTS=OFF -DWALKNET_BUILD_BENCHMARKS=OFF
#   cmake --build build-fuzz --target walknet_fuzzers
#   ctest --test-dir build-fuzz -L fuzz
# The harnesses are built with -fsanitize=fuzzer,address,undefined; the first-party
# libraries they link (and only those) get -fsanitize=fuzzer-no-link,address,undefined as a
# per-target compile option, so no global flag changes the rest of the tree.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "WALKNET_FUZZ=ON needs clang for libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "(Debian: apt-get install clang libclang-rt-14-dev)")
endif()

set(WALKNET_FUZZ_SECONDS 10 CACHE STRING "Seconds each harness runs under ctest -L fuzz")
set(WALKNET_FUZZ_RSS_MB 2048 CACHE STRING "libFuzzer's -rss_limit_mb for the ctest runs")
set(walknet_fuzz_sanitizers address,undefined)
# UB aborts (no recovery), so that libFuzzer sees it as a crash and keeps the input.
set(walknet_fuzz_common_flags -fno-sanitize-recover=all -fno-omit-frame-pointer -g)

add_custom_target(walknet_fuzzers)

# Instruments a first-party library and, recursively, the first-party libraries it links.
function(walknet_fuzz_instrument target)
  string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" target "${target}")
  if(NOT TARGET ${target})
    return()
  endif()
  get_target_property(aliased ${target} ALIASED_TARGET)
  if(aliased)
    set(target ${aliased})
  endif()
  if(NOT target MATCHES "^walknet_")
    return()
  endif()
  get_property(done GLOBAL PROPERTY WALKNET_FUZZ_INSTRUMENTED)
  if(target IN_LIST done)
    return()
  endif()
  set_property(GLOBAL APPEND PROPERTY WALKNET_FUZZ_INSTRUMENTED ${target})
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "STATIC_LIBRARY" OR type STREQUAL "OBJECT_LIBRARY")
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,${walknet_fuzz_sanitizers}
                           ${walknet_fuzz_common_flags})
    get_target_property(deps ${target} LINK_LIBRARIES)
  else()
    set(deps "")
  endif()
  get_target_property(interface_deps ${target} INTERFACE_LINK_LIBRARIES)
  foreach(dep IN LISTS deps interface_deps)
    if(dep AND NOT dep MATCHES "-NOTFOUND$")
      walknet_fuzz_instrument(${dep})
    endif()
  endforeach()
endfunction()

# walknet_add_fuzzer(<name> LIBS <targets...>): fuzz/fuzz_<name>.cpp, its seeds in
# fuzz/corpus/<name>/, and the ctest fuzz_<name> (label fuzz): WALKNET_FUZZ_SECONDS of
# fuzzing on a copy of the seeds in the build directory (build-fuzz/fuzz/work/<name>/).
function(walknet_add_fuzzer name)
  cmake_parse_arguments(arg "" "" "LIBS" ${ARGN})
  set(exe fuzz_${name})
  add_executable(${exe} fuzz_${name}.cpp)
  target_compile_options(${exe} PRIVATE -fsanitize=fuzzer,${walknet_fuzz_sanitizers} ${walknet_fuzz_common_flags})
  target_link_options(${exe} PRIVATE -fsanitize=fuzzer,${walknet_fuzz_sanitizers})
  # fuzz_check.hpp names ConfigError, so every harness sees config_file.
  target_link_libraries(${exe} PRIVATE ${arg_LIBS} walknet::config_file walknet::warnings)
  target_compile_definitions(${exe} PRIVATE WALKNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  foreach(lib IN LISTS arg_LIBS)
    walknet_fuzz_instrument(${lib})
  endforeach()
  add_dependencies(walknet_fuzzers ${exe})
  add_test(NAME fuzz_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${exe}>
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${PROJECT_BINARY_DIR}/fuzz/work/${name}
                   ${WALKNET_FUZZ_SECONDS} ${WALKNET_FUZZ_RSS_MB})
  math(EXPR timeout "${WALKNET_FUZZ_SECONDS} * 2 + 60")
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout})
endfunction()

# Text parsers of config/ (each also reached through its load...(file) function).
walknet_add_fuzzer(robot_geometry LIBS walknet::kinematics walknet::config_file)
walknet_add_fuzzer(controller_parameters LIBS walknet::leg_agent_core walknet::config_file)
walknet_add_fuzzer(scenario LIBS walknet::scenario walknet::config_file)
walknet_add_fuzzer(joint_map LIBS walknet::actuator walknet::config_file)
walknet_add_fuzzer(deployment LIBS walknet::launcher_core walknet::config_file)
# CAN: the MIT codec on arbitrary frames, the bridge's receive path, the motor emulator.
walknet_add_fuzzer(mit_motor_codec LIBS walknet::actuator)
walknet_add_fuzzer(hardware_bridge LIBS walknet::hw_bridge_core walknet::kinematics walknet::config_file)
walknet_add_fuzzer(motor_emulator LIBS walknet::actuator walknet::config_file)
# The LCM log reader of walknet_analyse.
walknet_add_fuzzer(lcm_log LIBS walknet::analysis_log_reader walknet::analysis_core walknet::message_bus)

# walknet_view's Foxglove protocol server on arbitrary client messages (where the viewer is
# built: viewer/CMakeLists.txt).
if(TARGET walknet::viewer_core)
  walknet_add_fuzzer(foxglove_hub LIBS walknet::viewer_core)
endif()

# The generator of fuzz/corpus/lcm_log/ (not a harness; not built by walknet_fuzzers).
add_executable(walknet_make_log_seed EXCLUDE_FROM_ALL make_log_seed.cpp)
target_link_libraries(walknet_make_log_seed PRIVATE walknet::analysis_log_reader walknet::lcmtypes walknet::warnings)
set_target_properties(walknet_make_log_seed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
# It links instrumented libraries, so it is linked with the sanitizers too.
target_link_options(walknet_make_log_seed PRIVATE -fsanitize=fuzzer-no-link,${walknet_fuzz_sanitizers})

# Every received datagram through the bus (framing, delivery, signatures, wire check,
# decode) for every channel of the robot.
walknet_add_fuzzer(message_bus LIBS walknet::message_bus)
# The generator of fuzz/corpus/message_bus/ (not a harness; not built by walknet_fuzzers).
add_executable(walknet_make_message_seeds EXCLUDE_FROM_ALL make_message_seeds.cpp)
target_link_libraries(walknet_make_message_seeds PRIVATE walknet::message_bus walknet::warnings)
set_target_properties(walknet_make_message_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
target_link_options(walknet_make_message_seeds PRIVATE -fsanitize=fuzzer-no-link,${walknet_fuzz_sanitizers})
