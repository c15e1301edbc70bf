# The .deb (CPack): what cmake --install puts under /usr. Build it with
#   cmake --build build && cpack --config build/CPackConfig.cmake -B build/package
# Its runtime dependencies come from dpkg-shlibdeps (the shared libraries the programs link:
# LCM, libsodium, yaml-cpp, spdlog, fmt, ...); what building against it needs besides is
# recommended.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME walknet)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Walknet hexapod controller: six leg-agent processes, supervisor, kinematic simulator, CAN bridge, over LCM")
set(CPACK_PACKAGE_DESCRIPTION
    "The insect-inspired walking controller of Cruse et al. (1998) as deployable software: one process per leg \
coordinating by LCM messages, a body supervisor, a kinematic simulator, a hardware bridge to MIT-protocol \
actuators over SocketCAN, a launcher, the run analyser, and the libraries and CMake package to build against.")
set(CPACK_PACKAGE_CONTACT "walknet maintainers <maintainers@users.noreply.walknet.example>")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${CPACK_PACKAGE_CONTACT})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# lcm-logger and lcm-logplayer (recording, replay), ssh for deployments on other hosts.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
    "liblcm-bin, openssh-client, cmake, pkg-config, liblcm-dev, libsodium-dev, libeigen3-dev, libyaml-cpp-dev, libcli11-dev, libspdlog-dev, nlohmann-json3-dev")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "liblcm-java, can-utils")
# Programs without their debug information: the package is for running them.
set(CPACK_STRIP_FILES ON)
include(CPack)
