#!/usr/bin/env bash
# Installs the Debian packages this project needs, only those that are missing: with no argument
# what a mission needs (build and fly: run_mission.sh), with --tests also the test tools (test.sh).
# Safe to call on every build: when everything is present it does nothing and prints nothing.
set -euo pipefail
tests=0
case "${1:-}" in
  -h|--help) sed -n '2,4p' "$0" | sed 's/^# \{0,1\}//'; echo "Usage: scripts/bootstrap.sh [--tests] [--list]"; exit 0 ;;
  --tests) tests=1; shift ;;
esac
list=0
[ "${1:-}" = --list ] && list=1

# Build and fly: compilers, the libraries the programs link, Python with matplotlib and PyYAML for
# the launcher's helpers and plots, Ninja (schedules a build's jobs better than make: about a third
# less time on 2 cores), the Discovery Server (fastdds-tools, --discovery-server) and
# socat (--link serial). python3-munkres is named so that matplotlib's fonttools takes it for its
# "python3-scipy | python3-munkres" dependency: scipy pulls pythran, g++ and the Boost headers.
MISSION_PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libyaml-cpp-dev libssl-dev nlohmann-json3-dev libcpp-httplib-dev
  python3 python3-matplotlib python3-munkres python3-yaml
  socat procps
)
# The tests and benchmarks: GoogleTest and Google Benchmark, network namespaces and their faults
# (iproute2, nftables), a second DDS vendor (the interop test), a headless browser (the monitor's
# page test), a JSON Schema validator (the missions' schema test), clang-format (the code keeps its
# .clang-format layout), systemd-analyze (the unit files verify).
TEST_PACKAGES=(
  libgtest-dev libgmock-dev libbenchmark-dev
  iproute2 nftables
  cyclonedds-dev cyclonedds-tools chromium python3-jsonschema clang-format systemd
)
PACKAGES=("${MISSION_PACKAGES[@]}")
[ $tests -eq 1 ] && PACKAGES+=("${TEST_PACKAGES[@]}")
if [ $list -eq 1 ]; then printf '%s\n' "${PACKAGES[@]}"; exit 0; fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "bootstrap: installing missing Debian packages$([ $tests -eq 1 ] && echo ' (with the test tools)'): ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q >&2
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}" >&2
