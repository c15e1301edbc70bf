# The installed tree (GNUInstallDirs) and the package others build against with
# find_package(walknet): programs, libraries as walknet::<name> targets and their headers,
# the LCM types, the shipped config/ and the documents. One place knows the install layout;
# the component CMakeLists only define their targets. Included after every component.
include(CMakePackageConfigHelpers)

set(WALKNET_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/walknet)

# Every program an operator or a deployment file starts (not the benchmarks and test tools).
install(TARGETS
  leg_agent body_supervisor sim_kinematic hw_bridge motor_emulator walknet_launch walknet_keygen
  walknet_record walknet_analyse walknet_behaviour walknet_latency walknet_lcm_baseline walknet_robustness
  train_target_net
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The physical world (sim_mujoco/, where MuJoCo is; the package then depends on libmujoco
# by its shared-library dependencies). Its library is not exported yet.
if(TARGET sim_mujoco)
  install(TARGETS sim_mujoco RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
# The view (viewer/, where its packages are): the programs and the page with the two files
# of three.js it loads, where walknet_view looks (<bin>/../share/walknet/viewer).
if(TARGET walknet_view)
  install(TARGETS walknet_view walknet_mcap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set(page ${PROJECT_BINARY_DIR}/${WALKNET_INSTALL_DATADIR}/viewer)
  set(page_to ${WALKNET_INSTALL_DATADIR}/viewer)
  install(FILES ${page}/index.html ${page}/view.js DESTINATION ${page_to})
  install(FILES ${page}/node_modules/three/LICENSE DESTINATION ${page_to}/node_modules/three)
  install(FILES ${page}/node_modules/three/build/three.module.js DESTINATION ${page_to}/node_modules/three/build)
  install(FILES ${page}/node_modules/three/examples/jsm/controls/OrbitControls.js
          DESTINATION ${page_to}/node_modules/three/examples/jsm/controls)
endif()

set(walknet_exported_libraries
  walknet_warnings walknet_legs walknet_lcmtypes walknet_config_file
  walknet_clock walknet_status_state walknet_message_bus walknet_program walknet_lcm_bus
  walknet_kinematics walknet_scenario
  walknet_leg_agent_core walknet_leg_agent_messages walknet_leg_agent_node
  walknet_body_supervisor_core walknet_body_supervisor_node
  walknet_sim_kinematic_core walknet_sim_kinematic_messages walknet_sim_kinematic_node walknet_sim_kinematic_can
  walknet_actuator walknet_hw_bridge_core walknet_hw_bridge_messages walknet_hw_bridge_node
  walknet_analysis_core walknet_analysis_messages walknet_analysis_log_reader
  walknet_launcher_core walknet_launcher_processes walknet_robustness_core)

# The components name their include directories where they are, in the source tree (the
# generated lcmtypes in the build tree); installed, all of them are merged under include/.
# Each such directory is installed once, and the target's interface says which is which.
set(walknet_installed_include_dirs "")
foreach(target IN LISTS walknet_exported_libraries)
  foreach(property INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(dirs ${target} ${property})
    if(NOT dirs)
      continue()
    endif()
    set(interface_dirs "")
    foreach(dir IN LISTS dirs)
      if(NOT dir IN_LIST walknet_installed_include_dirs)
        install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
        list(APPEND walknet_installed_include_dirs ${dir})
      endif()
      list(APPEND interface_dirs $<BUILD_INTERFACE:${dir}>)
    endforeach()
    list(APPEND interface_dirs $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    set_target_properties(${target} PROPERTIES ${property} "${interface_dirs}")
  endforeach()
  # walknet::leg_agent_core outside, as inside (the aliases).
  string(REGEX REPLACE "^walknet_" "" export_name ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
endforeach()

install(TARGETS ${walknet_exported_libraries} EXPORT walknetTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT walknetTargets NAMESPACE walknet:: DESTINATION ${WALKNET_INSTALL_CMAKEDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/walknetConfig.cmake.in
  ${PROJECT_BINARY_DIR}/walknetConfig.cmake
  INSTALL_DESTINATION ${WALKNET_INSTALL_CMAKEDIR}
  PATH_VARS WALKNET_INSTALL_DATADIR)
# 0.x: a new minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/walknetConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/walknetConfig.cmake ${PROJECT_BINARY_DIR}/walknetConfigVersion.cmake
  DESTINATION ${WALKNET_INSTALL_CMAKEDIR})

# The message contracts as written, for lcm-gen in other languages; the Java jar where
# Java users (lcm-spy) look for jars.
list(TRANSFORM WALKNET_LCM_TYPES PREPEND ${PROJECT_SOURCE_DIR}/lcmtypes/ OUTPUT_VARIABLE walknet_lcm_files)
list(TRANSFORM walknet_lcm_files APPEND .lcm)
install(FILES ${walknet_lcm_files} DESTINATION ${WALKNET_INSTALL_DATADIR}/lcmtypes)
if(WALKNET_TYPES_JAR)
  install(FILES ${WALKNET_TYPES_JAR} DESTINATION ${CMAKE_INSTALL_DATADIR}/java)
endif()

# Robots, controller parameters and target nets, scenarios, deployments, joint maps: where
# the programs look for their defaults (config_file/include/walknet/config_dir.hpp).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/ DESTINATION ${WALKNET_INSTALL_DATADIR}/config)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
