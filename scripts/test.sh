#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test with ctest: the unit and integration tests
# (build/), then the same under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/). Both
# passes run whatever the first did; a summary of both ends the run; it fails if either failed.
# Usage: scripts/test.sh                  every test, both passes (what CI runs)
#        scripts/test.sh [ctest arguments]   build/ only, e.g. -L unit   or   -R Cable
#        scripts/test.sh --sanitize [ctest arguments]   build-asan/ only
set -euo pipefail
case "${1:-}" in
  -h|--help) sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'
    echo "Labels: unit, integration, fault, fuzz, bench, timing (wall-clock or CPU bounds: not in the sanitizer pass), docker, package (the .deb in a container: not in the sanitizer pass). Environment: AUV_BUILD_DIR (default build/), AUV_ASAN_BUILD_DIR (default build-asan/)."
    exit 0 ;;
esac
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${AUV_BUILD_DIR:-$root/build}
asan_build=${AUV_ASAN_BUILD_DIR:-$root/build-asan}

# Each pass keeps ctest's output in a log beside its build tree, so the summary can name what failed.
plain_pass() {
  "$root/scripts/build.sh" --tests "$build" || return $?
  run_ctest "$build" "$@"
}

# The sanitizers' settings and why: tests/sanitizers/README.md.
sanitizer_pass() {
  "$root/scripts/build.sh" --tests "$asan_build" -DAUV_SANITIZE=ON -DAUV_BUILD_BENCHMARKS=OFF || return $?
  export ASAN_OPTIONS="new_delete_type_mismatch=0:detect_leaks=1"
  export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  run_ctest "$asan_build" -LE "bench|fuzz|timing|package" "$@"
}

run_ctest() {
  local dir=$1
  shift
  # pipefail: the pass fails when ctest does, not when tee succeeds.
  (cd "$dir" && ctest --output-on-failure --timeout 900 -j"$(nproc)" "$@" 2>&1 | tee "$dir/ctest.log")
}

# One line per pass: ctest's own count, or why no test ran; then the failed tests by name.
summarise() {
  local name=$1 dir=$2 rc=$3
  local counts=""
  [ -f "$dir/ctest.log" ] && counts=$(grep -E "tests passed, [0-9]+ tests? failed out of" "$dir/ctest.log" | tail -1)
  if [ "$rc" -eq 0 ]; then
    echo "test: $name: passed: ${counts:-no test ran}" >&2
  elif [ -z "$counts" ]; then
    echo "test: $name: FAILED before its tests ran (exit $rc: the build or the configure, see above)" >&2
  else
    echo "test: $name: FAILED: $counts" >&2
    sed -n '/The following tests FAILED:/,$p' "$dir/ctest.log" | grep -E '^[[:space:]]+[0-9]+ - ' | sed 's/^[[:space:]]*/test:   /' >&2
  fi
}

if [ "${1:-}" = --sanitize ]; then
  shift
  sanitizer_pass "$@"
elif [ $# -gt 0 ]; then
  plain_pass "$@"
else
  # Both passes run whatever the first did: a failure in one must not hide what the other finds.
  rm -f "$build/ctest.log" "$asan_build/ctest.log"
  start=$SECONDS
  echo "test: pass 1 of 2: $build" >&2
  plain_rc=0
  plain_pass || plain_rc=$?
  echo "test: pass 2 of 2: $asan_build (AddressSanitizer + UndefinedBehaviorSanitizer)" >&2
  asan_rc=0
  sanitizer_pass || asan_rc=$?
  echo "test: summary after $(((SECONDS - start) / 60)) min $(((SECONDS - start) % 60)) s:" >&2
  summarise "pass 1 (plain)" "$build" "$plain_rc"
  summarise "pass 2 (sanitizers)" "$asan_build" "$asan_rc"
  [ "$plain_rc" -eq 0 ] && [ "$asan_rc" -eq 0 ]
fi
