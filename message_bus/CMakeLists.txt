# The message bus: a small publish/subscribe interface with a typed layer over the
# lcm-gen types, the channel table, the wire checks, the message keys and the status
# (walknet::message_bus, no LCM library, no command line), and its one LCM implementation
# (walknet::lcm_bus). The clock is walknet::clock (clock/), what the mains share
# walknet::program (program/).
# The states of process_status_t by name, header only: for the pure cores that read a
# status (the supervisor's health monitor).
add_library(walknet_status_state INTERFACE)
target_include_directories(walknet_status_state INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(walknet_status_state INTERFACE cxx_std_17)
add_library(walknet::status_state ALIAS walknet_status_state)

add_library(walknet_message_bus
  src/message_bus.cpp
  src/process_status.cpp
  src/topics.cpp
  src/wire_check.cpp
  src/lcm_packet.cpp
  src/message_auth.cpp)
target_include_directories(walknet_message_bus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(walknet_message_bus
  PUBLIC walknet::lcmtypes walknet::legs walknet::status_state walknet::clock
  PRIVATE spdlog::spdlog PkgConfig::SODIUM walknet::warnings)
add_library(walknet::message_bus ALIAS walknet_message_bus)

add_library(walknet_lcm_bus src/lcm_bus.cpp)
target_link_libraries(walknet_lcm_bus
  PUBLIC walknet::message_bus
  PRIVATE PkgConfig::LCM spdlog::spdlog walknet::warnings)
add_library(walknet::lcm_bus ALIAS walknet_lcm_bus)

add_executable(walknet_keygen app/keygen_main.cpp)
target_link_libraries(walknet_keygen PRIVATE walknet::message_bus CLI11::CLI11 walknet::warnings)

# walknet's traffic pattern and nothing else, the limit of the lockstep rate (scripts/latency):
# through LCM's library directly, as a user of LCM would (on purpose), or through LcmBus.
add_executable(walknet_lcm_baseline bench/raw_lcm_baseline.cpp)
target_link_libraries(walknet_lcm_baseline PRIVATE walknet::lcm_bus walknet::program PkgConfig::LCM CLI11::CLI11
  walknet::warnings)

if(WALKNET_BUILD_BENCHMARKS)
  add_executable(message_check_benchmark bench/message_check_benchmark.cpp)
  target_link_libraries(message_check_benchmark PRIVATE walknet::message_bus benchmark::benchmark walknet::warnings)
endif()
