# The tests in a container:   docker-compose -f docker/docker-compose.yml run --rm tests
# (a single container: the processes of each integration test talk over shared memory and 127.0.0.1
# inside it, exactly as on a host). The network-namespace test needs NET_ADMIN and SYS_ADMIN; without
# them it reports itself skipped, saying why.
version: "3.8"
services:
  tests:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: auv-pipeline-tracker
    command: ["./scripts/test.sh"]
    shm_size: "512m"          # Fast DDS shared-memory segments; the 64 MB default is tight
    cap_add: [NET_ADMIN, SYS_ADMIN]
    security_opt: ["apparmor:unconfined"]
