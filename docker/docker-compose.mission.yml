# A mission with every process in a container of its own, on one compose network: the multi-host
# layout. Shared memory does not cross containers, so every process uses the opt-in network
# participant profile (UDP, multicast discovery on the compose network).
#   docker-compose -f docker/docker-compose.mission.yml up --abort-on-container-exit --exit-code-from recorder
# Results land in ../results/compose/ on the host. The same layout is tested without an engine by
# tests/integration/test_multihost_netns.py (one network namespace per process).
version: "3.8"

x-node: &node
  image: auv-pipeline-tracker
  build:
    context: ..
    dockerfile: docker/Dockerfile
  environment:
    AUV_DOMAIN_ID: "0"
    AUV_PARTICIPANT_PROFILE: auv_participant_network
  networks: [auv]

services:
  recorder:
    <<: *node
    command: ["build/services/recorder/auv_recorder", "${AUV_MISSION:-cable_tracking}", "--out", "/results"]
    volumes: ["../results/compose:/results"]
  guidance:
    <<: *node
    command: ["build/services/guidance/auv_guidance", "${AUV_MISSION:-cable_tracking}"]
  mpc:
    <<: *node
    command: ["build/services/mpc/auv_mpc", "${AUV_MISSION:-cable_tracking}"]
  plant:
    <<: *node
    command: ["build/services/plant/auv_plant", "${AUV_MISSION:-cable_tracking}"]

networks:
  auv:
    driver: bridge
