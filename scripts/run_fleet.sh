#!/usr/bin/env bash
# Flies a fleet: every vehicle of a fleet file (config/fleets/) with its own processes, all on one
# DDS domain, each in its vehicle's partition. Installs what is missing and builds first.
# Usage: scripts/run_fleet.sh [FLEET] [--clock lockstep|realtime] [--domain N] [--domain-per-vehicle] [--out DIR] [--no-plots] [--no-build]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=1
for a in "$@"; do
  case "$a" in
    -h|--help) exec /usr/bin/python3 "$root/scripts/lib/fleet.py" --help ;;
    --no-build) build=0 ;;
  esac
done
[ "$build" -eq 1 ] && "$root/scripts/build.sh" "$root/build"
exec /usr/bin/python3 "$root/scripts/lib/fleet.py" "$@"
