# The tests in a container, from the repository root:
#   docker-compose -f docker/docker-compose.yml run --rm tests        (or "docker compose ...")
# The build stage of docker/Dockerfile: every package of scripts/bootstrap.sh and the build tree
# (a single container: the processes of each integration test talk over 127.0.0.1 inside it,
# exactly as on a host). Runs as root: the network-namespace tests need it, with NET_ADMIN and
# SYS_ADMIN; without them they report themselves skipped, saying why. It writes nothing on the
# host. Project name "auv" (docker/.env). No "version:" key: compose v1 (1.27+) and v2 alike.
services:
  tests:
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: build
    image: auv-pipeline-tracker:build
    command: ["./scripts/test.sh"]
    shm_size: "512m"          # for the opt-in shared-memory profile's segments; the 64 MB default is tight
    cap_add: [NET_ADMIN, SYS_ADMIN]
    security_opt: ["apparmor:unconfined"]
