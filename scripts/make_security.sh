#!/usr/bin/env bash
# Makes the DDS-Security credentials of the AUV processes into a folder: a CA, one identity (key and
# certificate) per process, and the CA-signed governance and permissions (from config/security/).
# Keys are made here, never committed. Then fly with them:
#   scripts/make_security.sh DIR && AUV_SECURITY_DIR=DIR scripts/run_mission.sh
# Usage: scripts/make_security.sh DIR [--ca-name NAME] [--vehicle N] [--ca CA_DIR]
#   --ca-name NAME  another CA name (a second, untrusted CA)
#   --vehicle N     the identities are vehicle N's (subject OU=vehicle_N): a peer of another vehicle
#                   is then not taken for this one's, whatever it announces
#   --ca CA_DIR     sign with the CA of CA_DIR (another vehicle's credentials: one CA for a fleet)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
case "${1:-}" in ""|-h|--help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; [ -n "${1:-}" ]; exit $? ;; esac
dir=$1
shift
ca_name="AUV pipeline tracker CA" vehicle="" ca_dir=""
while [ $# -gt 0 ]; do
  case "$1" in
    --ca-name) ca_name=${2:?--ca-name needs a name}; shift ;;
    --vehicle) vehicle=${2:?--vehicle needs a number}; shift
               case "$vehicle" in ""|*[!0-9]*) echo "make_security: --vehicle expects a number, got '$vehicle'" >&2; exit 2 ;; esac ;;
    --ca) ca_dir=$(cd "${2:?--ca needs a folder}" && pwd); shift ;;
    *) echo "make_security: unknown option '$1' (--help)" >&2; exit 2 ;;
  esac
  shift
done
command -v openssl >/dev/null || { echo "make_security: openssl is needed (apt-get install openssl)" >&2; exit 1; }
mkdir -p "$dir"
cd "$dir"
days=3650
# ECDSA P-256 throughout: what the builtin PKI-DH plugin expects.
ca_key=ca_key.pem
if [ -n "$ca_dir" ]; then
  cp "$ca_dir/ca_cert.pem" .  # the CA's key stays in CA_DIR: it is not the vehicle's to carry
  ca_key="$ca_dir/ca_key.pem"
else
  openssl ecparam -name prime256v1 -genkey -noout -out ca_key.pem 2>/dev/null
  openssl req -new -x509 -sha256 -key ca_key.pem -out ca_cert.pem -days $days -subj "/O=AUV pipeline tracker/CN=$ca_name" 2>/dev/null
fi
ou=${vehicle:+/OU=vehicle_$vehicle}
for who in auv_plant auv_bridge auv_guidance auv_mpc auv_recorder; do
  openssl ecparam -name prime256v1 -genkey -noout -out "${who}_key.pem" 2>/dev/null
  openssl req -new -sha256 -key "${who}_key.pem" -out "${who}.csr" -subj "/O=AUV pipeline tracker$ou/CN=$who" 2>/dev/null
  openssl x509 -req -sha256 -in "${who}.csr" -CA ca_cert.pem -CAkey "$ca_key" -CAserial ca_cert.srl -CAcreateserial \
    -out "${who}_cert.pem" -days $days 2>/dev/null
  rm -f "${who}.csr"
done
# The permissions grant each subject: with --vehicle, the vehicle's (RFC 2253 order: CN, OU, O).
sed "s/<subject_name>CN=\([a-z_]*\),O=/<subject_name>CN=\1${vehicle:+,OU=vehicle_$vehicle},O=/" \
  "$root/config/security/permissions.xml" > permissions.xml
for doc in governance permissions; do
  src="$root/config/security/$doc.xml"
  [ "$doc" = permissions ] && src=permissions.xml
  openssl smime -sign -text -in "$src" -out "$doc.p7s" -signer ca_cert.pem -inkey "$ca_key" 2>/dev/null
done
rm -f permissions.xml
chmod 600 ./*_key.pem
echo "make_security: credentials of auv_plant, auv_bridge, auv_guidance, auv_mpc, auv_recorder${vehicle:+ of vehicle $vehicle} in $dir"
