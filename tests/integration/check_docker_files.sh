#!/usr/bin/env bash
# The docker files stay valid: both compose files parse (docker-compose config needs no engine), and
# every file the Dockerfile copies or runs exists. Exit 77 (ctest: skipped) without docker-compose.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
if ! command -v docker-compose >/dev/null 2>&1; then
  echo "check_docker_files: docker-compose not installed: skipped (apt-get install docker-compose)"
  exit 77
fi
for f in docker/docker-compose.yml docker/docker-compose.mission.yml; do
  docker-compose -f "$root/$f" config >/dev/null
  echo "check_docker_files: $f is valid"
done
for path in $(sed -nE 's/^(COPY|RUN) (\.\/)?(scripts\/[a-z_]+\.sh).*/\3/p' "$root/docker/Dockerfile"); do
  [ -x "$root/$path" ] || { echo "check_docker_files: docker/Dockerfile uses $path, which is missing" >&2; exit 1; }
done
echo "check_docker_files: docker/Dockerfile references exist"
