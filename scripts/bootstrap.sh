#!/usr/bin/env bash
# Installs the Debian packages this project builds and runs with, only those that are missing.
# Safe to call on every build: when everything is present it does nothing and prints nothing.
# The last line of PACKAGES is for tests only: a second DDS vendor (the interop test), a
# headless browser (the monitor's page test), a JSON Schema validator (the missions' schema test)
# and clang-format (the test that the code keeps its .clang-format layout).
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,3p' "$0" | sed 's/^# \{0,1\}//'; echo "Usage: scripts/bootstrap.sh"; exit 0 ;; esac

PACKAGES=(
  build-essential cmake pkg-config
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libyaml-cpp-dev libssl-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-matplotlib python3-yaml
  socat iproute2 procps nftables
  libcpp-httplib-dev
  cyclonedds-dev cyclonedds-tools chromium python3-jsonschema clang-format
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "bootstrap: installing missing Debian packages: ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q >&2
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}" >&2
