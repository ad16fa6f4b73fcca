#!/usr/bin/env bash
# The robustness map: auv_sim flies a grid of worlds that disagree with the controller (yaw
# coefficients x 0.7..1.3, speeds 1.0..2.0 m/s, currents 0.5 and 1 m/s from 8 directions; linear and
# nonlinear plant; the paper's Table 1 and the shipped default controller; the cable and waypoint
# missions), and auv_loop_analysis gives the linear damping of the loop at each coefficient and
# speed point. Writes robustness.md (tables), robustness.json (every cell) and heat-map PNGs.
# Installs what is missing and builds first (scripts/build.sh), like the other scripts.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

usage() {
  cat <<USAGE
Usage: scripts/robustness.sh [--quick] [--out DIR] [--no-build] [--build-dir D] [--jobs N]

--quick       a small grid (nr and ndr x 0.8 and 1.2, 1.0 m/s, a 1 m/s current to 0 and 90 deg):
              64 flights, under 2 minutes
--out DIR     results folder (default: results/robustness); each cell's files in DIR/cells/
--no-build    use the binaries as they are (with --build-dir)
--build-dir D build tree (default: build/)
--jobs N      flights at a time (default: the number of cores)
-h, --help    this text

The full grid is 312 flights. Exit codes: 0 every cell flown (whatever its outcome: the map says
which reached their goal), 1 a flight failed to produce its metrics, 2 bad command line.
USAGE
}

args=() out=$root/results/robustness build=1 build_dir=$root/build
cmdline="scripts/robustness.sh${*:+ $*}"
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --quick) args+=(--quick) ;;
    --out) out=${2:?--out needs a folder}; shift ;;
    --no-build) build=0 ;;
    --build-dir) build_dir=${2:?--build-dir needs a folder}; shift ;;
    --jobs) [[ "${2:-}" =~ ^[1-9][0-9]*$ ]] || { echo "robustness: --jobs expects a positive number" >&2; exit 2; }
            args+=(--jobs "$2"); shift ;;
    *) echo "robustness: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done

[ "$build" -eq 1 ] && "$root/scripts/build.sh" "$build_dir"
for tool in services/sim/auv_sim services/loop_analysis/auv_loop_analysis; do
  [ -x "$build_dir/$tool" ] || { echo "robustness: $build_dir/$tool is missing (build first, or drop --no-build)" >&2; exit 1; }
done
exec /usr/bin/python3 "$root/scripts/robustness.py" --build-dir "$build_dir" --out "$out" --command "$cmdline" "${args[@]}"
