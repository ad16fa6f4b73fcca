#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (unit and integration) with ctest.
# Usage: scripts/test.sh [ctest arguments]     e.g. scripts/test.sh -L unit   or   -R Cable
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,3p' "$0" | sed 's/^# \{0,1\}//'; echo "Labels: unit, integration, fuzz, bench. Environment: AUV_BUILD_DIR (default build/)."; exit 0 ;; esac
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${AUV_BUILD_DIR:-$root/build}
"$root/scripts/build.sh" "$build"
cd "$build"
exec ctest --output-on-failure --timeout 900 -j"$(nproc)" "$@"
