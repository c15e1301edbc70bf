# Operations (issue #7): the supervisor's health monitor, the launcher, faults with real
# processes, walking across network namespaces, the Java decoding of C++ messages.
walknet_add_test(health_monitor_test.cpp LABELS unit LIBS walknet::body_supervisor_core)
walknet_add_test(supervisor_health_test.cpp LABELS unit LIBS walknet::body_supervisor_node walknet::lcm_bus)
walknet_add_test(deployment_test.cpp LABELS unit LIBS walknet::launcher_core walknet::config_file)
walknet_add_test(launcher_test.cpp LABELS integration LIBS walknet::lcm_bus nlohmann_json::nlohmann_json)
add_dependencies(launcher_test walknet_launch)

# Real processes through walknet_launch: kill -9 of an agent, of the supervisor, a
# restarted simulator. Each runs about 20 s of wall time; alone, so two cores suffice.
walknet_add_test(process_faults_test.cpp LABELS integration LIBS walknet::lcm_bus nlohmann_json::nlohmann_json
  PROPERTIES RUN_SERIAL TRUE TIMEOUT 120)
add_dependencies(process_faults_test walknet_launch sim_kinematic leg_agent body_supervisor)

# Hosts from network namespaces (root): the robot walking across four of them, clean and
# with 10 % packet loss (nftables). About 20 s each.
walknet_add_test(netns_walk_test.cpp LABELS integration root LIBS walknet::lcm_bus nlohmann_json::nlohmann_json
  PROPERTIES RUN_SERIAL TRUE TIMEOUT 120)
add_dependencies(netns_walk_test walknet_launch sim_kinematic leg_agent body_supervisor walknet_analyse walknet_record)

# Java decodes what the C++ programs publish, with the built types jar (needs a JDK).
if(WALKNET_TYPES_JAR AND Java_JAVA_EXECUTABLE)
  set(decoder_dir ${CMAKE_CURRENT_BINARY_DIR}/java_decoder)
  add_custom_command(
    OUTPUT ${decoder_dir}/DecodeChannels.class
    COMMAND ${CMAKE_COMMAND} -E make_directory ${decoder_dir}
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${LCM_JAVA_CLASSPATH} -d ${decoder_dir}
            ${CMAKE_CURRENT_SOURCE_DIR}/java/DecodeChannels.java
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/java/DecodeChannels.java
    COMMENT "javac: the lcm-spy-style decoder of the cross-language test"
    VERBATIM)
  add_custom_target(walknet_java_decoder DEPENDS ${decoder_dir}/DecodeChannels.class)
  walknet_add_test(java_decode_test.cpp LABELS integration LIBS walknet::lcm_bus nlohmann_json::nlohmann_json
    PROPERTIES RUN_SERIAL TRUE TIMEOUT 90)
  target_compile_definitions(java_decode_test PRIVATE
    WALKNET_JAVA="${Java_JAVA_EXECUTABLE}" WALKNET_TYPES_JAR="${WALKNET_TYPES_JAR}"
    LCM_JAVA_CLASSPATH="${LCM_JAVA_CLASSPATH}" WALKNET_JAVA_DECODER_DIR="${decoder_dir}")
  add_dependencies(java_decode_test walknet_java_decoder walknet_lcmtypes_jar walknet_launch sim_kinematic leg_agent
    body_supervisor)
else()
  message(WARNING "walknet: no JDK, so java_decode_test (C++ messages decoded in Java) is not built")
endif()

# Record with lcm-logger, replay with lcm-logplayer, analyse both (about 15 s).
walknet_add_test(record_replay_test.cpp LABELS integration LIBS walknet::lcm_bus nlohmann_json::nlohmann_json
  PROPERTIES RUN_SERIAL TRUE TIMEOUT 90)
add_dependencies(record_replay_test walknet_launch sim_kinematic leg_agent body_supervisor walknet_analyse walknet_record)
