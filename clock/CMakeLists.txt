# The injected time every core and node reads (Clock, SteadyClock, FakeClock; header
# only): a pure core takes a Clock without linking the bus.
add_library(walknet_clock INTERFACE)
target_include_directories(walknet_clock INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(walknet_clock INTERFACE cxx_std_17)
add_library(walknet::clock ALIAS walknet_clock)
