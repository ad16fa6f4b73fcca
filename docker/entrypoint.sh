#!/bin/sh
# Entry point of the runtime image: checks what would otherwise make a container wait for peers
# it can never hear or fail late, says so and exits 2; then runs the command.
#   AUV_RESULTS=DIR         the folder the command writes (a bind mount): must be writable by the
#                           user the container runs as (compose: AUV_UID:AUV_GID)
#   AUV_PARTICIPANT_PROFILE auv_participant_network needs a multicast-capable route for discovery
set -eu
me="$(id -u):$(id -g)"
if [ -n "${AUV_RESULTS:-}" ]; then
  if [ ! -d "$AUV_RESULTS" ]; then
    echo "entrypoint: $AUV_RESULTS does not exist in the container (is the results volume mounted?)" >&2
    exit 2
  fi
  probe="$AUV_RESULTS/.write-probe-$$"
  if ! ( : > "$probe" ) 2>/dev/null; then
    owner=$(stat -c '%u:%g' "$AUV_RESULTS")
    echo "entrypoint: $AUV_RESULTS (owned by $owner) is not writable by this container's user $me." >&2
    echo "entrypoint: on the host, make the folder as yourself and pass your ids, from the repository root:" >&2
    echo "entrypoint:   mkdir -p results/compose && AUV_UID=\$(id -u) AUV_GID=\$(id -g) docker-compose -f docker/docker-compose.mission.yml up ..." >&2
    exit 2
  fi
  rm -f "$probe"
fi
if [ "${AUV_PARTICIPANT_PROFILE:-}" = auv_participant_network ]; then
  # /proc/net/route: a default route (destination 00000000) or one for 224.0.0.0/4 (000000E0).
  if ! awk 'NR > 1 && ($2 == "00000000" || $2 == "000000E0") { found = 1 } END { exit !found }' /proc/net/route; then
    echo "entrypoint: no default or multicast route in this container: DDS discovery of the profile" >&2
    echo "entrypoint: auv_participant_network (multicast 239.255.0.1) cannot reach the other containers." >&2
    echo "entrypoint: attach the container to a bridge network (the compose file's 'auv'), or choose the" >&2
    echo "entrypoint: discovery server profile (auv_participant_discovery_server, docs/fleet-and-hosts.md 'Discovery without multicast')." >&2
    exit 2
  fi
fi
exec "$@"
