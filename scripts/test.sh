#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (unit and integration) with ctest.
# Usage: scripts/test.sh [ctest arguments]     e.g. scripts/test.sh -L unit   or   -R Cable
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${AUV_BUILD_DIR:-$root/build}
"$root/scripts/build.sh" "$build"
cd "$build"
exec ctest --output-on-failure --timeout 900 -j"$(nproc)" "$@"
