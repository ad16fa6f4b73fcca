#!/usr/bin/env bash
# The benchmark suite: the cores (Google Benchmark), the DDS floor (a Fast DDS ping-pong between two
# processes, shared memory then UDP), the real processes in lockstep and at 2 Hz, auv_sim, start-up
# and peak memory. Prints one table (figure, value, baseline measured in the same run, ratio, target)
# and writes it to results/bench/<date>.md and, as JSON, to results/bench/latest.json.
# Installs what is missing and builds first (scripts/build.sh), like the other scripts.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

usage() {
  cat <<USAGE
Usage: scripts/bench.sh [--quick] [options]

--quick       a short run (seconds per phase, 20 realtime periods): every figure, fewer samples
--out DIR     where the table and latest.json go (default: results/bench)
--domain N    first of the nine DDS domains used, N..N+8 (default: 80)
--no-build    use the binaries as they are (with --build-dir)
--build-dir D build tree (default: build/)
-h, --help    this text

A full run takes about two minutes, one of them the 2 Hz realtime mission (120 periods). Run it
on an otherwise idle machine: the figures are wall-clock times of processes sharing the cores.
USAGE
}

quick=() out=$root/results/bench domain=80 build=1 build_dir=$root/build
cmdline="scripts/bench.sh${*:+ $*}"
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --quick) quick=(--quick) ;;
    --out) out=${2:?--out needs a folder}; shift ;;
    --domain) domain=${2:?--domain needs a number}; shift ;;
    --no-build) build=0 ;;
    --build-dir) build_dir=${2:?--build-dir needs a folder}; shift ;;
    *) echo "bench: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done
[[ "$domain" =~ ^[0-9]+$ ]] && [ "$domain" -le 224 ] || { echo "bench: --domain expects 0..224, got '$domain'" >&2; exit 2; }

[ "$build" -eq 1 ] && "$root/scripts/build.sh" --tests "$build_dir"
exec /usr/bin/python3 "$root/bench/system_bench.py" --build-dir "$build_dir" --out "$out" \
  --domain "$domain" --command "$cmdline" "${quick[@]}"
