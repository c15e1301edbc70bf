# Message contracts: lcm-gen runs at build time for C++ (header-only, walknet::lcmtypes)
# and, where a JDK is present, for Java, giving the jar that lcm-spy needs to decode
# every channel by name.
set(WALKNET_LCM_TYPES
  body_state_t
  emergency_stop_t
  fault_t
  leg_command_t
  leg_coordination_t
  leg_sensor_t
  lifecycle_command_t
  process_status_t
  supervisor_command_t
)

find_program(LCM_GEN lcm-gen REQUIRED)
set(cpp_out ${CMAKE_CURRENT_BINARY_DIR}/cpp)
set(lcm_files "")
set(cpp_headers "")
foreach(type IN LISTS WALKNET_LCM_TYPES)
  list(APPEND lcm_files ${CMAKE_CURRENT_SOURCE_DIR}/${type}.lcm)
  list(APPEND cpp_headers ${cpp_out}/walknet/${type}.hpp)
endforeach()

add_custom_command(
  OUTPUT ${cpp_headers}
  COMMAND ${LCM_GEN} --cpp --cpp-hpath ${cpp_out} ${lcm_files}
  DEPENDS ${lcm_files}
  COMMENT "lcm-gen: C++ message types"
  VERBATIM)
add_custom_target(walknet_lcmtypes_cpp DEPENDS ${cpp_headers})

add_library(walknet_lcmtypes INTERFACE)
add_dependencies(walknet_lcmtypes walknet_lcmtypes_cpp)
# SYSTEM: the generated code is not ours to warn about.
target_include_directories(walknet_lcmtypes SYSTEM INTERFACE ${cpp_out})
# GCC 12 still warns, after inlining, that lcm-gen's decode() may read its hash unset
# (it cannot see that the decode helper always writes it or returns < 0).
target_compile_options(walknet_lcmtypes INTERFACE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
add_library(walknet::lcmtypes ALIAS walknet_lcmtypes)

# The list of types, for tests that check docs/channels.md against the .lcm files.
set(WALKNET_LCM_TYPES ${WALKNET_LCM_TYPES} PARENT_SCOPE)

pkg_get_variable(LCM_JAVA_CLASSPATH lcm-java classpath)
if(NOT LCM_JAVA_CLASSPATH AND EXISTS /usr/share/java/lcm.jar)
  set(LCM_JAVA_CLASSPATH /usr/share/java/lcm.jar)
endif()
if(Java_JAVAC_EXECUTABLE AND Java_JAR_EXECUTABLE AND LCM_JAVA_CLASSPATH)
  set(java_out ${CMAKE_CURRENT_BINARY_DIR}/java)
  set(WALKNET_TYPES_JAR ${CMAKE_CURRENT_BINARY_DIR}/walknet_lcmtypes.jar)
  set(java_sources "")
  foreach(type IN LISTS WALKNET_LCM_TYPES)
    list(APPEND java_sources ${java_out}/src/walknet/${type}.java)
  endforeach()
  add_custom_command(
    OUTPUT ${WALKNET_TYPES_JAR}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${java_out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${java_out}/src ${java_out}/classes
    COMMAND ${LCM_GEN} --java --jpath ${java_out}/src ${lcm_files}
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${LCM_JAVA_CLASSPATH} -d ${java_out}/classes ${java_sources}
    COMMAND ${Java_JAR_EXECUTABLE} cf ${WALKNET_TYPES_JAR} -C ${java_out}/classes .
    DEPENDS ${lcm_files}
    COMMENT "lcm-gen + javac: walknet_lcmtypes.jar for lcm-spy"
    VERBATIM)
  add_custom_target(walknet_lcmtypes_jar ALL DEPENDS ${WALKNET_TYPES_JAR})
  set(WALKNET_TYPES_JAR ${WALKNET_TYPES_JAR} PARENT_SCOPE)
  set(LCM_JAVA_CLASSPATH ${LCM_JAVA_CLASSPATH} PARENT_SCOPE)
else()
  message(STATUS "walknet: no JDK or lcm.jar found, the lcm-spy types jar is not built")
endif()
