# Integration tests: the real processes, launched through scripts/run_mission.sh from ctest.
# Python (Debian's /usr/bin/python3: stdlib, plus matplotlib for the plot test). Each test gets a DDS
# domain of its own so tests can run in parallel without hearing each other.
set(AUV_PYTHON /usr/bin/python3)
# A participant with another program's valid certificate announcing itself as the plant
# (test_security.py).
add_executable(auv_test_impostor helpers/secure_impostor.cpp)
target_link_libraries(auv_test_impostor PRIVATE auv_dds)

function(auv_integration_test name script domain)
  add_test(NAME ${name}
           COMMAND ${AUV_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${script}
                   --build-dir ${CMAKE_BINARY_DIR} --domain ${domain})
  set_tests_properties(${name} PROPERTIES LABELS integration TIMEOUT 600 ${ARGN})
endfunction()

auv_integration_test(CableTrackingLockstep test_cable_tracking.py 60)
# mission.mcap read as a viewer reads it (@mcap/core's indexed reader, @foxglove/omgidl-serialization),
# against log.csv; a stopped recorder's file indexed, a killed one's recovered (npm packages installed
# once into the build tree; skipped, saying why, without node and npm).
auv_integration_test(McapRecording test_mcap_recording.py 113 SKIP_RETURN_CODE 77)

# Faults of issue 8: each observation of a silent failure, now a truthful outcome (label fault).
function(auv_fault_test name script domain)
  auv_integration_test(${name} ${script} ${domain} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS "integration;fault")
endfunction()
auv_fault_test(FaultTickLimit test_fault_outcome.py 70)
auv_fault_test(FaultBadConfig test_fault_config.py 71)
# A fuzz corpus: every shipped mission mutated by fixed seeds, loaded by auv_mpc --check (no DDS):
# exit 0 or 2 naming the file, never a crash, hang or sanitizer report; repeated and unknown keys refused.
auv_fault_test(FuzzMissions test_fuzz_missions.py 115)
auv_fault_test(FaultLockstepStall test_fault_stall.py 72)
auv_fault_test(FaultRestartLockstep test_fault_restart_lockstep.py 75)
auv_fault_test(FaultPlantRestart test_fault_plant_restart.py 76)
# Issue 16: a rudder limit cycle on the offset line is not goal_reached (auv_sim and the recorder).
auv_fault_test(FaultLimitCycle test_limit_cycle.py 79)
# Issue 16: the robustness map's quick grid (auv_sim only, no DDS: the domain is unused).
auv_integration_test(RobustnessMapQuick test_robustness.py 81)
# Issue 17: a waypoint the current makes unreachable is said and the mission aborted (auv_sim and DDS).
auv_fault_test(FaultUnreachableWaypoint test_unreachable_waypoint.py 82)
auv_fault_test(FaultFullDisk test_fault_full_disk.py 77)
set_tests_properties(FaultFullDisk PROPERTIES SKIP_RETURN_CODE 77)
# 20 % packet loss on every link between four network namespaces, realtime (50 s).
auv_fault_test(FaultLossNetns test_fault_loss_netns.py 78 SKIP_RETURN_CODE 77)
auv_integration_test(MissionLauncher test_launcher.py 61)
# Two launches of one vehicle at the same instant, six times: exactly one flies each time.
auv_integration_test(SimultaneousLaunches test_simultaneous_launch.py 114)
auv_integration_test(WaypointMissions test_waypoints.py 65)
# A killed MPC: failsafe, restart, rejoin (realtime, 20 s).
auv_integration_test(RestartRejoins test_restart.py 68)
# Hardware in the loop: auv_bridge + auv_vehicle_emulator over UDP and over a pty, against auv_plant.
auv_integration_test(BridgeSwap test_bridge_swap.py 64)
# The link under attack (issue 9): sequence faults, forgeries with and without a key, replay, a bad
# fix, a key others can read; each counted and the mission completed.
auv_integration_test(BridgeLinkAttacks test_bridge_attacks.py 73)
# 50 000 junk datagrams/s for 10 s among the vehicle's sentences (realtime, 40 ticks, key and no key):
# the link is not lost; the bridge's CPU is measured, so it runs alone.
auv_integration_test(BridgeLinkFlood test_bridge_flood.py 74 RUN_SERIAL TRUE)
# Tests that assert wall-clock or CPU bounds: left out of the sanitizer pass (label timing).
set_tests_properties(BridgeLinkFlood PROPERTIES LABELS "integration;timing")
# Several vehicles on one domain: the shipped fleet of three, two vehicles in one place, a refused second launch;
# and the fleet with a domain per vehicle (domains 123..125).
auv_integration_test(Fleet test_fleet.py 80)
# A fleet with a domain per vehicle on the lean profile auv_participant_vehicle (domains 116..118).
auv_integration_test(FleetDomainPerVehicle test_fleet_domains.py 116)
# Coverage-guided fuzzing of the link parser for a bounded time (skips, saying why, without clang).
add_test(NAME NmeaFuzz COMMAND ${CMAKE_SOURCE_DIR}/tests/fuzz/run_nmea_fuzz.sh 20)
set_tests_properties(NmeaFuzz PROPERTIES LABELS fuzz TIMEOUT 180 SKIP_RETURN_CODE 77)
# Several hosts: each process in its own network namespace, opt-in network QoS profile (needs root).
auv_integration_test(MultiHostNetns test_multihost_netns.py 67 SKIP_RETURN_CODE 77)
# DDS-Security: credentialed mission completes; no credentials, another CA, no permission: kept out;
# another program's certificate announcing itself as the plant: not believed.
auv_integration_test(Security test_security.py 69)
# The docker files parse (no engine needed); where a Docker engine is reachable they also run for
# real (images built, the compose mission flown, the tests service run: up to tens of minutes the
# first time, the image layers cached after). Skipped without docker-compose.
add_test(NAME DockerFiles COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_docker_files.sh)
set_tests_properties(DockerFiles PROPERTIES LABELS "integration;docker" TIMEOUT 3600 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
# Timing is measured: run it alone so other tests do not load the two cores meanwhile.
auv_integration_test(RealtimeClock test_realtime.py 62 RUN_SERIAL TRUE)
set_tests_properties(RealtimeClock PROPERTIES LABELS "integration;timing")
# scripts/bench.sh --quick yields every figure, as numbers with baselines and ratios (no speed is
# asserted); the bench takes nine domains from the one given, here 90..98.
auv_integration_test(BenchSmoke test_bench_smoke.py 90)
set_tests_properties(BenchSmoke PROPERTIES LABELS "integration;bench")
add_test(NAME PlotMission COMMAND ${AUV_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_mission.py)
set_tests_properties(PlotMission PROPERTIES LABELS integration TIMEOUT 300)
# Operator tools (issue 11): auv_echo during a realtime mission (the listing with QoS and matches,
# JSON states against the log, another vehicle unheard, --help/--example/--interface).
auv_integration_test(Echo test_echo.py 100)
# auv_monitor's page in headless Chromium during a realtime mission started with --monitor: tick and
# position advance in the rendered DOM, screenshots in build/test-output/ (skipped, saying why, only
# where Chromium cannot run).
auv_integration_test(MonitorPage test_monitor_page.py 101 SKIP_RETURN_CODE 77)
# A second DDS vendor: a Cyclone DDS reader (C types from idlc on the unmodified idl/auv_msgs.idl,
# config/interop/cyclonedds.xml) reads auv/state of a 40-tick realtime mission; every field of every
# sample equals log.csv (skipped, saying why, without Cyclone DDS).
auv_integration_test(InteropCyclone test_interop_cyclone.py 102 SKIP_RETURN_CODE 77)
# A hostile peer: a Cyclone DDS participant announcing nothing writes every topic of the loop for
# the tick in hand (a state 500 m off, a reference that ends the mission, a hard-over rudder, an
# abort); only the vehicle's own processes count, so the lockstep flight is bit-identical to
# auv_sim and each process counts what it dropped (skipped, saying why, without Cyclone DDS).
auv_integration_test(HostilePeerCyclone test_hostile_peer.py 104 SKIP_RETURN_CODE 77)
# Discovery without multicast: a Fast DDS Discovery Server in a network namespace of its own, the
# four processes each in another, no multicast route anywhere; without the server nobody is found,
# with it the mission flies bit-identical to auv_sim (needs root; skipped, saying why, without).
auv_integration_test(DiscoveryServerNetns test_discovery_server_netns.py 103 SKIP_RETURN_CODE 77)
# A fleet over four network-namespace hosts through one discovery server: four vehicles, each one's
# four processes on four hosts, every log bit-identical to auv_sim (needs root; skipped without).
auv_integration_test(FleetHostsNetns test_fleet_hosts_netns.py 120 SKIP_RETURN_CODE 77)
# auv_replay: a recorded flight (auv_sim, 300 ticks) played into a live guidance and MPC: identical
# with the same mission (exit 0), the first divergent tick named with another mpc.q (exit 6), guidance
# and the MPC joined when started by hand, a bad results folder or a misfit mission named (exit 2).
auv_integration_test(Replay test_replay.py 111)

# Install and package: cmake --install into a temporary prefix, the installed programs and
# launcher flown from / (no source path in any installed file); the systemd units verified; the .deb
# built by cpack, installed with apt-get in a fresh debian:12 container and flown there (label
# package; skipped, saying why, where the Docker engine of ../shared/tools/docker-engine cannot start).
auv_integration_test(InstallPrefixRun test_install_prefix.py 102)
auv_integration_test(SystemdUnits test_systemd_units.py 103 SKIP_RETURN_CODE 77)
auv_integration_test(PackageDeb test_package_deb.py 104 SKIP_RETURN_CODE 77 TIMEOUT 1800)
set_tests_properties(PackageDeb PROPERTIES LABELS "integration;docker;package")
