#!/usr/bin/env bash
# Makes the DDS-Security credentials of the AUV processes into a folder: a CA, one identity (key and
# certificate) per process, and the CA-signed governance and permissions (from config/security/).
# Keys are made here, never committed. Then fly with them:
#   scripts/make_security.sh DIR && AUV_SECURITY_DIR=DIR scripts/run_mission.sh
# Usage: scripts/make_security.sh DIR [--ca-name NAME]   (another CA name: a second, untrusted CA)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
case "${1:-}" in ""|-h|--help) sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; [ -n "${1:-}" ]; exit $? ;; esac
dir=$1
ca_name="AUV pipeline tracker CA"
[ "${2:-}" = --ca-name ] && ca_name=${3:?--ca-name needs a name}
command -v openssl >/dev/null || { echo "make_security: openssl is needed (apt-get install openssl)" >&2; exit 1; }
mkdir -p "$dir"
cd "$dir"
days=3650
# ECDSA P-256 throughout: what the builtin PKI-DH plugin expects.
openssl ecparam -name prime256v1 -genkey -noout -out ca_key.pem 2>/dev/null
openssl req -new -x509 -sha256 -key ca_key.pem -out ca_cert.pem -days $days -subj "/O=AUV pipeline tracker/CN=$ca_name" 2>/dev/null
for who in auv_plant auv_bridge auv_guidance auv_mpc auv_recorder; do
  openssl ecparam -name prime256v1 -genkey -noout -out "${who}_key.pem" 2>/dev/null
  openssl req -new -sha256 -key "${who}_key.pem" -out "${who}.csr" -subj "/O=AUV pipeline tracker/CN=$who" 2>/dev/null
  openssl x509 -req -sha256 -in "${who}.csr" -CA ca_cert.pem -CAkey ca_key.pem -CAcreateserial \
    -out "${who}_cert.pem" -days $days 2>/dev/null
  rm -f "${who}.csr"
done
for doc in governance permissions; do
  openssl smime -sign -text -in "$root/config/security/$doc.xml" -out "$doc.p7s" \
    -signer ca_cert.pem -inkey ca_key.pem 2>/dev/null
done
chmod 600 ./*_key.pem
echo "make_security: credentials of auv_plant, auv_bridge, auv_guidance, auv_mpc, auv_recorder in $dir"
