#!/usr/bin/env bash
# How the cost of a fleet grows: 1, 3 and 10 vehicles on one DDS domain in lockstep (bench/fleet_bench.py);
# prints a table and writes it to results/bench_fleet/<date>.md. Installs what is missing and builds first.
# Usage: scripts/bench_fleet.sh [--sizes 1,3,10] [--isolation partition|filter|both] [--ticks T] [--clock lockstep|realtime] [--domain N] [--out DIR] [--discovery simple|server] [--no-build] [--private-net]
#   --private-net: in a network namespace of its own (root), so the loopback packets counted are the fleet's only
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
args=() build=1 private=0
for a in "$@"; do
  case "$a" in
    -h|--help) sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --no-build) build=0 ;;
    --private-net) private=1 ;;
    *) args+=("$a") ;;
  esac
done
[ "$build" -eq 1 ] && "$root/scripts/build.sh" --tests "$root/build"
bench=(/usr/bin/python3 "$root/bench/fleet_bench.py" --build-dir "$root/build" ${args[@]+"${args[@]}"})
if [ "$private" -eq 1 ]; then
  # The namespace's loopback starts down; the bench and every process it starts live in it and end with it.
  exec unshare --net sh -c 'ip link set lo up && exec "$@"' sh "${bench[@]}"
fi
exec "${bench[@]}"
