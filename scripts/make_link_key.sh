#!/usr/bin/env bash
# Makes a pre-shared key for the authentication of the vehicle link (docs/vehicle-protocol.md,
# "Authentication"): 32 random bytes as 64 hex digits, in a file only its owner can read (0600).
# Usage: scripts/make_link_key.sh FILE [--force]      (--force replaces an existing file)
# Give the file to auv_bridge and the vehicle (or auv_vehicle_emulator) with --key FILE, or name it
# in the link file (link.auth.key_file). Never commit a key; carry it to the vehicle over a channel
# you trust. One key serves many missions: the handshake makes each run's own session key.
set -euo pipefail
usage() { sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; }
file="" force=0
for a in "$@"; do
  case "$a" in
    -h|--help) usage; exit 0 ;;
    --force) force=1 ;;
    -*) echo "make_link_key: unknown option $a (see --help)" >&2; exit 2 ;;
    *) [ -z "$file" ] || { echo "make_link_key: one FILE only" >&2; exit 2; }; file=$a ;;
  esac
done
[ -n "$file" ] || { usage >&2; exit 2; }
if [ -e "$file" ] && [ $force -eq 0 ]; then
  echo "make_link_key: $file exists; keeping it (--force replaces it)" >&2
  exit 1
fi
dir=$(dirname "$file")
[ -d "$dir" ] || { echo "make_link_key: no folder $dir" >&2; exit 1; }
umask 077
tmp=$(mktemp "$dir/.link-key.XXXXXX")
trap 'rm -f "$tmp"' EXIT
# 32 bytes from the kernel's CSPRNG, as 64 hex digits on one line.
key=$(od -An -N32 -tx1 /dev/urandom | tr -d ' \n')
[ ${#key} -eq 64 ] || { echo "make_link_key: could not read 32 random bytes" >&2; exit 1; }
printf '%s\n' "$key" >"$tmp"
chmod 600 "$tmp"
mv -f "$tmp" "$file"
trap - EXIT
echo "make_link_key: wrote $file (mode 0600, 32 bytes)" >&2
