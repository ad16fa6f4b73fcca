# A mission with every process in a container of its own, on one compose network: the multi-host
# layout. Shared memory does not cross containers, so every process uses the opt-in network
# participant profile (UDP, multicast discovery on the compose network). From the repository root:
#   mkdir -p results/compose
#   AUV_UID=$(id -u) AUV_GID=$(id -g) docker-compose -f docker/docker-compose.mission.yml up \
#       --abort-on-container-exit --exit-code-from recorder
# (or "docker compose" with the same arguments). The containers run as the invoking user, so
# results/compose/ (log.csv, metrics.json, events.csv, the plots) is theirs. The project name is
# "auv" (docker/.env). The same layout is tested without an engine by
# tests/integration/test_multihost_netns.py (one network namespace per process).
# No "version:" key: both compose v1 (1.27+) and v2 read this as the Compose Specification.

x-node: &node
  image: auv-pipeline-tracker:runtime
  build:
    context: ..
    dockerfile: docker/Dockerfile
    target: runtime
  user: "${AUV_UID:-1000}:${AUV_GID:-1000}"
  environment:
    AUV_DOMAIN_ID: "0"
    AUV_PARTICIPANT_PROFILE: auv_participant_network
    # The network profile needs DDS-Security credentials or, knowingly, AUV_INSECURE=1 (each process
    # then warns, on stderr and auv/event). Here the network is the compose bridge of one docker host.
    # To secure it: scripts/make_security.sh results/credentials, mount it, set AUV_SECURITY_DIR.
    AUV_INSECURE: "1"
  networks: [auv]

services:
  recorder:
    <<: *node
    # The recorder, then the plots into the same folder; the recorder's exit code is the mission's.
    command: ["sh", "-c", "auv_recorder \"$$0\" --out /results --startup-timeout 60; rc=$$?; python3 share/auv/scripts/plot_mission.py /results || rc=1; exit $$rc", "${AUV_MISSION:-cable_tracking}"]
    environment:
      AUV_DOMAIN_ID: "0"
      AUV_PARTICIPANT_PROFILE: auv_participant_network
      AUV_INSECURE: "1"
      AUV_RESULTS: /results
    # AUV_RESULTS_DIR: another folder for the results (relative paths are from docker/).
    volumes: ["${AUV_RESULTS_DIR:-../results/compose}:/results"]
  guidance:
    <<: *node
    command: ["auv_guidance", "${AUV_MISSION:-cable_tracking}", "--startup-timeout", "60"]
  mpc:
    <<: *node
    command: ["auv_mpc", "${AUV_MISSION:-cable_tracking}", "--startup-timeout", "60"]
  plant:
    <<: *node
    command: ["auv_plant", "${AUV_MISSION:-cable_tracking}", "--startup-timeout", "60"]

networks:
  auv:
    driver: bridge
