# cmake --install BUILD [--prefix P] and cpack -G DEB: what a machine that only flies needs.
#   P/bin/auv_*                      every program (PREFIX/bin beside PREFIX/share: common/src/config_dir.cpp)
#   P/bin/auv_run_mission            the launcher (a link to P/share/auv/scripts/run_mission.sh)
#   P/share/auv/config/              missions, models, vehicles, bridge links, QoS profiles, security templates
#   P/share/auv/scripts/             run_mission.sh, plot_mission.py and their lib/
#   P/share/doc/auv_pipeline_tracker/README.md
#   P/lib/systemd/system/            the vehicle computer's units (config/systemd/*.in, ExecStart in P/bin)
include(GNUInstallDirs)

set(AUV_INSTALLED_PROGRAMS auv_bridge auv_echo auv_guidance auv_identify auv_loop_analysis auv_monitor auv_mpc
                           auv_params auv_plant auv_recorder auv_replay auv_sim auv_vehicle_emulator)
foreach(t ${AUV_INSTALLED_PROGRAMS})
  if(TARGET ${t})
    install(TARGETS ${t} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()

set(AUV_DATA_DIR ${CMAKE_INSTALL_DATADIR}/auv)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/config/ DESTINATION ${AUV_DATA_DIR}/config PATTERN systemd EXCLUDE)
install(PROGRAMS ${CMAKE_SOURCE_DIR}/scripts/run_mission.sh ${CMAKE_SOURCE_DIR}/scripts/plot_mission.py
        DESTINATION ${AUV_DATA_DIR}/scripts)
install(FILES ${CMAKE_SOURCE_DIR}/scripts/lib/log_tail.py ${CMAKE_SOURCE_DIR}/scripts/lib/mission_outcome.py
        DESTINATION ${AUV_DATA_DIR}/scripts/lib)
if(EXISTS ${CMAKE_SOURCE_DIR}/README.md)  # not in the Docker build context (.dockerignore: *.md)
  install(FILES ${CMAKE_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
endif()
# The launcher on PATH, as a relative link (the tree can move: a DESTDIR, a package, another prefix).
file(RELATIVE_PATH AUV_LAUNCHER_LINK /${CMAKE_INSTALL_BINDIR} /${AUV_DATA_DIR}/scripts/run_mission.sh)
install(CODE "
  file(MAKE_DIRECTORY \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  file(CREATE_LINK \"${AUV_LAUNCHER_LINK}\" \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/auv_run_mission\" SYMBOLIC)
  message(STATUS \"Installing: \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/auv_run_mission -> ${AUV_LAUNCHER_LINK}\")")

# systemd units: written at install time, so that ExecStart names the prefix the files land in (the
# package's /usr, or cmake --install's --prefix), not the one this tree was configured with.
file(GLOB AUV_UNIT_TEMPLATES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/config/systemd/*.in)
foreach(in ${AUV_UNIT_TEMPLATES})
  get_filename_component(unit ${in} NAME_WLE)
  install(CODE "
    set(AUV_BINDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
    set(AUV_DOC_README \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DOCDIR}/README.md\")
    configure_file(\"${in}\" \"${CMAKE_BINARY_DIR}/systemd/${unit}\" @ONLY)
    file(INSTALL \"${CMAKE_BINARY_DIR}/systemd/${unit}\" DESTINATION \"\${CMAKE_INSTALL_PREFIX}/lib/systemd/system\")")
endforeach()

# cpack -G DEB (in the build tree): auv-pipeline-tracker_<version>_<arch>.deb, installing into /usr.
# Depends: the shared libraries' packages, from dpkg-shlibdeps on the programs (libfastrtps2.9,
# libfastcdr1, libyaml-cpp0.7, libssl3, libcpp-httplib0.11, libc6, libstdc++6...), and what the
# launcher runs: python3 (its helpers), python3-yaml and python3-matplotlib (its plots). python3-munkres keeps apt
# from choosing python3-scipy (with g++ and the Boost headers) for matplotlib's fonttools.
set(CPACK_PACKAGE_NAME auv-pipeline-tracker)
set(CPACK_PACKAGE_VENDOR "AUV pipeline tracker")
set(CPACK_PACKAGE_CONTACT "AUV pipeline tracker maintainers <auv@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "AUV cable/pipeline tracking: pure-pursuit guidance and GA-optimised MPC over Fast DDS")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# Installed with DESTDIR=<staging> and CMAKE_INSTALL_PREFIX=/usr, so the units' ExecStart says /usr/bin
# (without it CPack installs with the staging folder as the prefix, and the units would name it).
set(CPACK_SET_DESTDIR ON)
set(CPACK_INSTALL_PREFIX /usr)  # the prefix CPack installs with under CPACK_SET_DESTDIR
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-yaml, python3-matplotlib, python3-munkres")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fastdds-tools, socat")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "systemd")
set(CPACK_GENERATOR DEB)
include(CPack)
