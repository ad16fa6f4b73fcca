#!/usr/bin/env bash
# Installs what is missing (Debian packages), configures once and builds incrementally, showing
# the build's progress (percent done and time taken, a line about every 10 s).
# Usage: scripts/build.sh [--tests] [BUILD_DIR [CMAKE_OPTION...]]   (default: build/ in the repository;
#        the options are used when the build tree is first configured, e.g. -DAUV_SANITIZE=ON)
#   without --tests: the packages and programs a mission needs (a new tree: no tests, no benchmarks)
#   --tests: the test tools too, and the tests and benchmarks (a mission-only tree is extended)
# Called by run_mission.sh (without), test.sh and bench.sh (--tests); prints the compiler output only
# when it fails.
set -euo pipefail
tests=0
case "${1:-}" in
  -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  --tests) tests=1; shift ;;
esac
case "${1:-}" in -*) echo "build: unknown option $1" >&2; exit 2 ;; esac
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
[ $# -gt 0 ] && shift
cmake_options=("$@")

if [ $tests -eq 1 ]; then "$root/scripts/bootstrap.sh" --tests; else "$root/scripts/bootstrap.sh"; fi
mkdir -p "$build"
configure=()
if [ ! -f "$build/CMakeCache.txt" ]; then
  echo "build: configuring $build$([ $tests -eq 0 ] && echo ' (the programs only: scripts/test.sh adds the tests)')" >&2
  [ $tests -eq 0 ] && configure=(-DAUV_BUILD_TESTS=OFF -DAUV_BUILD_BENCHMARKS=OFF)
  # Ninja where it is (bootstrap installs it); a tree configured for make before stays make.
  command -v ninja >/dev/null && configure+=(-G Ninja)
  configure=(-S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo ${configure[@]+"${configure[@]}"})
elif [ $tests -eq 1 ] && grep -q '^AUV_BUILD_TESTS:BOOL=OFF' "$build/CMakeCache.txt"; then
  echo "build: adding the tests and benchmarks to $build" >&2
  configure=(-S "$root" -B "$build" -DAUV_BUILD_TESTS=ON -DAUV_BUILD_BENCHMARKS=ON)
fi
if [ ${#configure[@]} -gt 0 ]; then
  if ! cmake "${configure[@]}" ${cmake_options[@]+"${cmake_options[@]}"} >"$build/configure.log" 2>&1; then
    cat "$build/configure.log" >&2
    echo "build: cmake configure failed (log: $build/configure.log)" >&2
    exit 1
  fi
fi

elapsed() { local s=$((SECONDS - start)); if [ $s -ge 60 ]; then echo "$((s / 60)) min $((s % 60)) s"; else echo "$s s"; fi; }
# The percent of the last "[ NN%]" line of the log (Makefiles), or of "[n/m]" (Ninja); "" before any.
percent() {
  local line
  line=$(grep -oE '^\[ *[0-9]+%\]|^\[[0-9]+/[0-9]+\]' "$build/build.log" 2>/dev/null | tail -1 || true)
  case "$line" in
    *%*) echo "$line" | tr -dc 0-9 ;;
    */*) echo "$line" | tr -d '[]' | awk -F/ '$2 > 0 { printf "%d", 100 * $1 / $2 }' ;;
  esac
}
start=$SECONDS
echo "build: building $build (log: $build/build.log)" >&2
cmake --build "$build" -j"$(nproc)" >"$build/build.log" 2>&1 &
build_pid=$!
trap 'kill -TERM $build_pid 2>/dev/null || true' INT TERM
shown=""
while kill -0 $build_pid 2>/dev/null; do
  for _ in $(seq 1 100); do kill -0 $build_pid 2>/dev/null || break; sleep 0.1; done  # 10 s, or its end
  kill -0 $build_pid 2>/dev/null || break
  p=$(percent)
  if [ -n "$p" ] && [ "$p" != "$shown" ]; then echo "build: ${p}% after $(elapsed)" >&2; shown=$p; fi
done
set +e; wait $build_pid; rc=$?; set -e
trap - INT TERM
if [ $rc -ne 0 ]; then
  grep -E "error|Error" -A3 "$build/build.log" | head -60 >&2 || true
  echo "build: build failed after $(elapsed) (full log: $build/build.log)" >&2
  exit 1
fi
[ $((SECONDS - start)) -ge 10 ] && echo "build: done in $(elapsed)" >&2
exit 0
