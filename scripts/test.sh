#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test with ctest: the unit and integration tests
# (build/), then the same under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/).
# Usage: scripts/test.sh                  every test, both passes (what CI runs)
#        scripts/test.sh [ctest arguments]   build/ only, e.g. -L unit   or   -R Cable
#        scripts/test.sh --sanitize [ctest arguments]   build-asan/ only
set -euo pipefail
case "${1:-}" in
  -h|--help) sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'
    echo "Labels: unit, integration, fault, fuzz, bench, timing (wall-clock or CPU bounds: not in the sanitizer pass), docker, package (the .deb in a container: not in the sanitizer pass). Environment: AUV_BUILD_DIR (default build/), AUV_ASAN_BUILD_DIR (default build-asan/)."
    exit 0 ;;
esac
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${AUV_BUILD_DIR:-$root/build}
asan_build=${AUV_ASAN_BUILD_DIR:-$root/build-asan}

plain_pass() {
  "$root/scripts/build.sh" --tests "$build"
  (cd "$build" && ctest --output-on-failure --timeout 900 -j"$(nproc)" "$@")
}

# The sanitizers' settings and why: tests/sanitizers/README.md.
sanitizer_pass() {
  "$root/scripts/build.sh" --tests "$asan_build" -DAUV_SANITIZE=ON -DAUV_BUILD_BENCHMARKS=OFF
  export ASAN_OPTIONS="new_delete_type_mismatch=0:detect_leaks=1"
  export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  (cd "$asan_build" && ctest --output-on-failure --timeout 900 -j"$(nproc)" -LE "bench|fuzz|timing|package" "$@")
}

if [ "${1:-}" = --sanitize ]; then
  shift
  sanitizer_pass "$@"
elif [ $# -gt 0 ]; then
  plain_pass "$@"
else
  echo "test: pass 1 of 2: $build" >&2
  plain_pass
  echo "test: pass 2 of 2: $asan_build (AddressSanitizer + UndefinedBehaviorSanitizer)" >&2
  sanitizer_pass
fi
