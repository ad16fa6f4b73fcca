#!/usr/bin/env bash
# The docker files: both compose files parse (docker-compose config, no engine needed; docker compose
# v2 as well where it is installed), every script the Dockerfile uses exists; and, where a Docker
# engine is reachable, they run for real: the runtime image is built (cached layers when nothing
# changed), the compose mission flies cable_tracking_paper with the containers running as a
# non-root user id that owns the results folder (exit 3 tick_limit, log, metrics and plots written,
# every file owned by that user), a results folder that user cannot write makes the start-up fail
# at once with a message naming the folder, and the tests service runs two unit tests in the build
# image. Without an engine it says so and checks the files only. Exit 77 (ctest: skipped) without
# docker-compose.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$root"
if ! command -v docker-compose >/dev/null 2>&1; then
  echo "check_docker_files: docker-compose not installed: skipped (apt-get install docker-compose)"
  exit 77
fi
compose_v2=0
if command -v docker >/dev/null 2>&1 && timeout 20 docker compose version >/dev/null 2>&1; then compose_v2=1; fi
for f in docker/docker-compose.yml docker/docker-compose.mission.yml; do
  docker-compose -f "$f" config >/dev/null
  echo "check_docker_files: $f is valid for docker-compose (v1)"
  if [ $compose_v2 -eq 1 ]; then
    docker compose -f "$f" config >/dev/null
    echo "check_docker_files: $f is valid for docker compose (v2)"
  fi
done
[ $compose_v2 -eq 1 ] || echo "check_docker_files: docker compose (v2) is not installed here: v2 not checked"
for path in $(sed -nE 's/^(COPY|RUN) (\.\/)?(scripts\/[a-z_]+\.sh).*/\3/p' docker/Dockerfile); do
  [ -x "$path" ] || { echo "check_docker_files: docker/Dockerfile uses $path, which is missing" >&2; exit 1; }
done
echo "check_docker_files: docker/Dockerfile references exist"

if ! command -v docker >/dev/null 2>&1 || ! timeout 20 docker info >/dev/null 2>&1; then
  echo "check_docker_files: no Docker engine reachable (DOCKER_HOST=${DOCKER_HOST:-unset}): the compose files were parsed, not run"
  exit 0
fi
echo "check_docker_files: Docker engine reachable (DOCKER_HOST=${DOCKER_HOST:-default}): building and running for real"
project=auvcheck$$
work=$(mktemp -d "${TMPDIR:-/tmp}/auv_docker_check.XXXXXX")
cleanup() {
  timeout 120 docker-compose -p "$project" -f docker/docker-compose.mission.yml down --remove-orphans >/dev/null 2>&1 || true
  timeout 60 docker-compose -p "$project" -f docker/docker-compose.yml down --remove-orphans >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT
uid=4321 gid=4321  # not the invoking root: the results must belong to the user the containers run as
t0=$(date +%s)
timeout 3000 docker-compose -p "$project" -f docker/docker-compose.mission.yml build recorder >"$work/build.log" 2>&1 ||
  { tail -30 "$work/build.log" >&2; echo "check_docker_files: building the runtime image failed" >&2; exit 1; }
echo "check_docker_files: runtime image built in $(( $(date +%s) - t0 )) s: $(docker image inspect -f '{{.Size}}' auv-pipeline-tracker:runtime) bytes"

# A results folder the containers' user cannot write: the start-up fails at once, saying so.
mkdir "$work/denied" && chmod 0755 "$work/denied"
set +e
out=$(AUV_UID=$uid AUV_GID=$gid AUV_RESULTS_DIR="$work/denied" AUV_MISSION=cable_tracking_paper \
      timeout 120 docker-compose -p "$project" -f docker/docker-compose.mission.yml run --rm --no-deps recorder 2>&1)
rc=$?
set -e
[ $rc -eq 2 ] && grep -q "is not writable by this container's user $uid:$gid" <<<"$out" ||
  { echo "$out" >&2; echo "check_docker_files: an unwritable results folder gave exit $rc, not 2 with the reason" >&2; exit 1; }
echo "check_docker_files: an unwritable results folder fails the start-up at once (exit 2, the folder named)"

# The mission, one container per process, as that user.
mkdir "$work/results" && chown $uid:$gid "$work/results"
t0=$(date +%s)
set +e
AUV_UID=$uid AUV_GID=$gid AUV_RESULTS_DIR="$work/results" AUV_MISSION=cable_tracking_paper \
  timeout 600 docker-compose -p "$project" -f docker/docker-compose.mission.yml up --abort-on-container-exit \
  --exit-code-from recorder >"$work/up.log" 2>&1
rc=$?
set -e
echo "check_docker_files: compose mission: exit $rc in $(( $(date +%s) - t0 )) s"
[ $rc -eq 3 ] || { tail -40 "$work/up.log" >&2; echo "check_docker_files: expected exit 3 (tick_limit of cable_tracking_paper)" >&2; exit 1; }
for f in log.csv metrics.json events.csv trajectory.png; do
  [ -s "$work/results/$f" ] || { ls -la "$work/results" >&2; echo "check_docker_files: $f missing in the results" >&2; exit 1; }
done
rows=$(($(wc -l <"$work/results/log.csv") - 1))
[ $rows -eq 300 ] || { echo "check_docker_files: log.csv has $rows rows, not 300" >&2; exit 1; }
others=$(find "$work/results" ! -uid $uid | wc -l)
[ "$others" -eq 0 ] || { find "$work/results" ! -uid $uid -ls >&2; echo "check_docker_files: results not owned by $uid" >&2; exit 1; }
echo "check_docker_files: results: 300 log rows, metrics, events and $(ls "$work/results"/*.png | wc -l) plots, all owned by $uid:$gid"

# The tests service (build image): two unit tests, not the whole suite.
t0=$(date +%s)
timeout 1800 docker-compose -p "$project" -f docker/docker-compose.yml build >"$work/build_tests.log" 2>&1 ||
  { tail -30 "$work/build_tests.log" >&2; echo "check_docker_files: building the build image failed" >&2; exit 1; }
timeout 600 docker-compose -p "$project" -f docker/docker-compose.yml run --rm tests \
  ctest --test-dir build -R '^(EchoFormat|MonitorView)\.' >"$work/tests.log" 2>&1 ||
  { tail -30 "$work/tests.log" >&2; echo "check_docker_files: the tests service failed" >&2; exit 1; }
grep -q "100% tests passed" "$work/tests.log" || { cat "$work/tests.log" >&2; exit 1; }
echo "check_docker_files: tests service: $(grep 'tests passed' "$work/tests.log") in $(( $(date +%s) - t0 )) s (build image $(docker image inspect -f '{{.Size}}' auv-pipeline-tracker:build) bytes)"
