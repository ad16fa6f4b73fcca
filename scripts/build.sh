#!/usr/bin/env bash
# Installs what is missing (Debian packages), configures once and builds incrementally.
# Usage: scripts/build.sh [BUILD_DIR [CMAKE_OPTION...]]   (default: build/ in the repository; the
#        options are used when the build tree is first configured, e.g. -DAUV_SANITIZE=ON)
# Called by run_mission.sh, test.sh and bench.sh; prints the compiler output only when it fails.
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; -*) echo "build: unknown option $1" >&2; exit 2 ;; esac
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
[ $# -gt 0 ] && shift
cmake_options=("$@")

"$root/scripts/bootstrap.sh"
mkdir -p "$build"
if [ ! -f "$build/CMakeCache.txt" ]; then
  echo "build: configuring $build" >&2
  if ! cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo ${cmake_options[@]+"${cmake_options[@]}"} >"$build/configure.log" 2>&1; then
    cat "$build/configure.log" >&2
    echo "build: cmake configure failed (log: $build/configure.log)" >&2
    exit 1
  fi
fi
echo "build: building $build (log: $build/build.log)" >&2
if ! cmake --build "$build" -j"$(nproc)" >"$build/build.log" 2>&1; then
  grep -E "error|Error" -A3 "$build/build.log" | head -60 >&2 || true
  echo "build: build failed (full log: $build/build.log)" >&2
  exit 1
fi
