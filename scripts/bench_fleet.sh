#!/usr/bin/env bash
# How the cost of a fleet grows: 1, 3 and 10 vehicles on one DDS domain in lockstep (bench/fleet_bench.py);
# prints a table and writes it to results/bench_fleet/<date>.md. Installs what is missing and builds first.
# Usage: scripts/bench_fleet.sh [--sizes 1,3,10] [--isolation partition|filter|both] [--ticks T] [--clock lockstep|realtime] [--domain N] [--out DIR] [--no-build]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
args=() build=1
for a in "$@"; do
  case "$a" in
    -h|--help) sed -n '2,4p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --no-build) build=0 ;;
    *) args+=("$a") ;;
  esac
done
[ "$build" -eq 1 ] && "$root/scripts/build.sh" --tests "$root/build"
exec /usr/bin/python3 "$root/bench/fleet_bench.py" --build-dir "$root/build" ${args[@]+"${args[@]}"}
