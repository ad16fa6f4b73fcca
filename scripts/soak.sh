#!/usr/bin/env bash
# Flies the default mission in realtime for N minutes through the real processes, sampling each
# process's memory (RSS) and the loop's deadline misses and failsafe ticks once a minute; prints a
# table and writes it to results/soak/<date>.md. Installs what is missing and builds first.
# Usage: scripts/soak.sh [--minutes N] [--domain D] [--out DIR] [--no-build]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
minutes=30 domain=${AUV_DOMAIN_ID:-0} out="" build=1
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --minutes) minutes=${2:?--minutes needs a number}; shift ;;
    --domain) domain=${2:?--domain needs a number}; shift ;;
    --out) out=${2:?--out needs a folder}; shift ;;
    --no-build) build=0 ;;
    *) echo "soak: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done
[[ "$minutes" =~ ^[0-9]+$ ]] && [ "$minutes" -ge 1 ] || { echo "soak: --minutes expects a whole number >= 1, got '$minutes'" >&2; exit 2; }
[ "$build" -eq 1 ] && "$root/scripts/build.sh" "$root/build"
exec /usr/bin/python3 "$root/scripts/lib/soak.py" --minutes "$minutes" --domain "$domain" ${out:+--out "$out"}
