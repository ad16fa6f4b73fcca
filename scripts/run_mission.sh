#!/usr/bin/env bash
# Flies a mission with the real processes: auv_recorder, auv_guidance, auv_mpc and auv_plant, each
# its own DDS participant, talking over Fast DDS (shared memory / UDP 127.0.0.1 by default).
# Installs what is missing and builds first. Shows progress, stops every process it started at the
# end or on Ctrl-C, writes the plots, exits non-zero if any process failed. Installed (cmake --install,
# the .deb: PREFIX/bin/auv_run_mission, a link to PREFIX/share/auv/scripts/run_mission.sh) it flies
# the programs of PREFIX/bin with the missions of PREFIX/share/auv/config, and builds nothing.
set -euo pipefail
# The whole script is one block, read before it runs: a mission that flies for minutes is not
# broken by an edit of this file meanwhile.
{
root=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")/.." && pwd)
# A source tree (root/CMakeLists.txt: the programs in the build tree), or installed: root is
# PREFIX/share/auv and the programs are in PREFIX/bin. A site configuration: AUV_CONFIG_DIR.
installed=0 prefix_bin=""
if [ ! -f "$root/CMakeLists.txt" ]; then installed=1; prefix_bin=$(cd "$root/../../bin" 2>/dev/null && pwd || true); fi
config=${AUV_CONFIG_DIR:-$root/config}

usage() {
  cat <<USAGE
Usage: scripts/run_mission.sh [MISSION] [options]      (installed: auv_run_mission [MISSION] [options])

MISSION       a name in config/missions/ (default: cable_tracking) or a mission file path
              shipped: cable_tracking, cable_tracking_paper$(ls "$config/missions" | sed -n 's/\.yaml$//p' | grep -v -x -e cable_tracking -e cable_tracking_paper | sed 's/^/, /' | tr -d '\n')
--clock MODE  lockstep (default: as fast as the machine allows, deterministic) or realtime (2 Hz wall clock)
--plant P     plant (default: the simulated vehicle) or bridge (hardware in the loop: auv_bridge, here
              with auv_vehicle_emulator playing the vehicle at the far end of the link)
--link L      with --plant bridge: udp (default), serial (a socat pty pair stands in for the cable),
              or a link file (config/bridge/*.yaml)
--link-key F  with --plant bridge: authenticate the link with this pre-shared key, given to both ends
              (make one with scripts/make_link_key.sh F)
--vehicle-arg A  with --plant bridge: one more argument for auv_vehicle_emulator (repeatable; e.g. its
              fault injection, see auv_vehicle_emulator --help)
--vehicle N   the vehicle to fly (default: the mission's mission.vehicle_id); its processes share the
              DDS partition vehicle_N and hear no other vehicle. Refused (exit 5) when another launch
              already serves that vehicle on the domain.
--start X,Y,PSI_DEG  start position [m, m] and heading [deg] (default: the mission's plant.initial)
--out DIR     results folder (default: results/<mission>-<date>-<time>; results/latest points to it;
              results/ is the repository's, installed the current directory's). Refused (exit 2) when
              it holds an earlier run's results (metrics.json), unless --replace
--replace     remove an earlier run's results (and plots, logs/) from --out first
--domain N    DDS domain id (default: \$AUV_DOMAIN_ID, else 0)
--qos FILE    Fast DDS XML profiles (default: config/qos/auv_qos.xml, host-local)
--timeout S   give up after S seconds (default: 600, or the mission time + 60 s in realtime)
--monitor     also start auv_monitor, the live web page of the vehicle (127.0.0.1), and print its URL
              (best with --clock realtime: a lockstep mission is over in seconds)
--monitor-port P  the page's TCP port (default 8765)
--discovery-server  discover through a Fast DDS Discovery Server instead of unicast to this host's
              well-known ports: starts fast-discovery-server (fastdds-tools) on 127.0.0.1, runs every
              process with the participant profile auv_participant_discovery_server_local (UDP on
              127.0.0.1 only), and stops the server at the end
--discovery-server-port P  its UDP port (default 11811)
--no-plots    do not write the PNG plots
--no-build    use the binaries as they are (with --build-dir; installed: always)
--build-dir D build tree (default: build/; not used installed)
-h, --help    this text

Results: DIR/log.csv (one row per tick), DIR/timing.csv, DIR/metrics.json, DIR/mission.yaml,
DIR/*.png (trajectory, heading, rudder, offset or cross-track), DIR/logs/<process>.log.
DIR/events.csv (what the processes reported). The last line says how the mission ended (metrics.json
outcome) and why.
Exit codes: 0 goal reached, 3 tick limit (flown to the end, the goal not reached), 4 aborted (a
process ended the mission for a stated reason: a stall, a non-finite state, a failed start-up, a full
disk...), 5 refused (the vehicle is already served on the domain), 1 a process failed or the
launcher's timeout expired, 2 bad arguments or configuration, 130 interrupted.
USAGE
}

mission=cable_tracking clock="" out="" replace=0 domain=${AUV_DOMAIN_ID:-0} qos="" timeout="" plots=1 build=1
plant=plant link=udp link_key="" vehicle_args=() socat_pid="" vehicle="" start_at=""
monitor=0 monitor_port=8765 discovery_server=0 ds_port=11811 ds_pid=""
build_dir=$root/build
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --clock) clock=${2:?--clock needs lockstep or realtime}; shift ;;
    --plant) plant=${2:?--plant needs plant or bridge}; shift ;;
    --link) link=${2:?--link needs udp, serial or a link file}; shift ;;
    --link-key) link_key=${2:?--link-key needs a key file}; shift ;;
    --vehicle-arg) vehicle_args+=("${2?--vehicle-arg needs an argument}"); shift ;;
    --out) out=${2:?--out needs a folder}; shift ;;
    --replace) replace=1 ;;
    --vehicle) vehicle=${2:?--vehicle needs a number}; shift ;;
    --start) start_at=${2:?--start needs X,Y,PSI_DEG}; shift ;;
    --domain) domain=${2:?--domain needs a number}; shift ;;
    --qos) qos=${2:?--qos needs a file}; shift ;;
    --timeout) timeout=${2:?--timeout needs seconds}; shift ;;
    --monitor) monitor=1 ;;
    --monitor-port) monitor_port=${2:?--monitor-port needs a port}; shift ;;
    --discovery-server) discovery_server=1 ;;
    --discovery-server-port) ds_port=${2:?--discovery-server-port needs a port}; shift ;;
    --no-plots) plots=0 ;;
    --no-build) build=0 ;;
    --build-dir) build_dir=${2:?--build-dir needs a folder}; shift ;;
    -*) echo "run_mission: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) mission=$1 ;;
  esac
  shift
done
case "$clock" in ""|lockstep|realtime) ;; *) echo "run_mission: --clock expects lockstep or realtime, got '$clock'" >&2; exit 2 ;; esac
case "$plant" in plant|bridge) ;; *) echo "run_mission: --plant expects plant or bridge, got '$plant'" >&2; exit 2 ;; esac
[[ "$domain" =~ ^[0-9]+$ ]] && [ "$domain" -le 232 ] || { echo "run_mission: --domain expects 0..232, got '$domain'" >&2; exit 2; }
[ -z "$vehicle" ] || [[ "$vehicle" =~ ^[0-9]+$ ]] || { echo "run_mission: --vehicle expects a vehicle id (0, 1, 2...), got '$vehicle'" >&2; exit 2; }
for p in "$monitor_port" "$ds_port"; do
  [[ "$p" =~ ^[0-9]+$ ]] && [ "$p" -ge 1 ] && [ "$p" -le 65535 ] || { echo "run_mission: a port expects 1..65535, got '$p'" >&2; exit 2; }
done
if [ $discovery_server -eq 1 ] && ! command -v fast-discovery-server >/dev/null; then
  echo "run_mission: --discovery-server needs fast-discovery-server (Debian package fastdds-tools)" >&2; exit 2
fi

if [ -f "$mission" ]; then mission_file=$(cd "$(dirname "$mission")" && pwd)/$(basename "$mission")
elif [ -f "$config/missions/$mission.yaml" ]; then mission_file=$config/missions/$mission.yaml
else echo "run_mission: no mission '$mission' (not a file, not in $config/missions/)" >&2; exit 2; fi
name=$(basename "$mission_file" .yaml)

[ "$build" -eq 1 ] && [ $installed -eq 0 ] && "$root/scripts/build.sh" "$build_dir"
bin=$build_dir/services
# A program by its build-tree path (recorder/auv_recorder): there, or installed in PREFIX/bin.
prog() { if [ $installed -eq 1 ]; then echo "$prefix_bin/${1##*/}"; else echo "$bin/$1"; fi; }
needed=(recorder/auv_recorder guidance/auv_guidance mpc/auv_mpc plant/auv_plant)
[ "$plant" = bridge ] && needed+=(bridge/auv_bridge vehicle_emulator/auv_vehicle_emulator)
[ $monitor -eq 1 ] && needed+=(monitor/auv_monitor)
for b in "${needed[@]}"; do
  if [ $installed -eq 1 ]; then
    [ -x "$(prog "$b")" ] || { echo "run_mission: $(prog "$b") is missing (is the installation complete? $root/../../bin)" >&2; exit 1; }
  else
    [ -x "$bin/$b" ] || { echo "run_mission: $bin/$b is missing (build first, or drop --no-build)" >&2; exit 1; }
  fi
done

if [ -z "$out" ]; then
  results=$root/results
  [ $installed -eq 1 ] && results=$PWD/results
  out=$results/$name-$(date +%Y%m%d-%H%M%S)
  n=2; base=$out
  while [ -e "$out" ]; do out=$base-$n; n=$((n + 1)); done  # two launches in one second
  mkdir -p "$results"
  ln -sfn "$(basename "$out")" "$results/latest"
fi
# A folder never shows an earlier run's results as this one's: refused, or emptied with --replace.
if [ -e "$out/metrics.json" ]; then
  if [ $replace -eq 0 ]; then
    echo "run_mission: $out holds the results of an earlier run (metrics.json): give another --out, or --replace to remove them first" >&2
    exit 2
  fi
  rm -rf "$out/logs"
  rm -f "$out"/metrics.json "$out"/metrics.json.tmp "$out"/log.csv "$out"/timing.csv "$out"/events.csv \
        "$out"/mission.mcap "$out"/mission.yaml "$out"/.metrics.reserve "$out"/*.png
fi
if ! made=$(mkdir -p "$out/logs" 2>&1); then
  echo "run_mission: cannot create the results folder $out: ${made#mkdir: }" >&2
  exit 2
fi
if [ ! -w "$out" ] || [ ! -w "$out/logs" ]; then
  echo "run_mission: cannot write into the results folder $out (no permission, or a read-only file system)" >&2
  exit 2
fi

if [ -z "$timeout" ]; then
  timeout=600
  if [ "$clock" = realtime ] || { [ -z "$clock" ] && grep -Eq '^\s*clock:\s*realtime' "$mission_file"; }; then
    ticks=$(sed -nE 's/^\s*ticks:\s*([0-9]+).*/\1/p' "$mission_file" | head -1)
    period=$(sed -nE 's/^\s*sample_period_s:\s*([0-9.]+).*/\1/p' "$mission_file" | head -1)
    timeout=$(awk -v n="${ticks:-1000}" -v t="${period:-0.5}" 'BEGIN { printf "%d", n * t + 60 }')
  fi
fi

export AUV_DOMAIN_ID=$domain AUV_PARENT_PID=$$
common=("$mission_file")
[ -n "$qos" ] && common+=(--qos "$qos")
[ -n "$vehicle" ] && common+=(--vehicle "$vehicle")

pids=() names=() tee_pids=()
# Each process's output goes through scripts/lib/log_tail.py: to its log file, and its last lines
# into a tmpfs folder, so the reason a process failed is shown even when the results disk is full.
tails_root=$( [ -d /dev/shm ] && [ -w /dev/shm ] && echo /dev/shm || echo "${TMPDIR:-/tmp}")
for stale in "$tails_root"/auv-run.*.*; do  # left by a launcher that was SIGKILLed: its PID is gone
  [ -d "$stale" ] || continue
  owner=${stale#"$tails_root"/auv-run.}; owner=${owner%%.*}
  [[ "$owner" =~ ^[0-9]+$ ]] && ! kill -0 "$owner" 2>/dev/null && rm -rf "$stale"
done
tails=$(mktemp -d -p "$tails_root" "auv-run.$$.XXXXXX")
stop_all() {
  local pid
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  # (socat, if any, is stopped after the others: see the end of the script; pdeathsig covers a kill)
  # Bounded: processes get 10 s to stop cleanly, then they are killed.
  for _ in $(seq 1 100); do
    local alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [ $alive -eq 0 ] && return 0
    sleep 0.1
  done
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
}
stop_discovery_server() {  # last: every process discovers through it until it stops (bounded)
  [ -n "$ds_pid" ] || return 0
  kill -TERM "$ds_pid" 2>/dev/null || true
  for _ in $(seq 1 50); do kill -0 "$ds_pid" 2>/dev/null || break; sleep 0.1; done
  kill -KILL "$ds_pid" 2>/dev/null || true
  wait "$ds_pid" 2>/dev/null || true
  ds_pid=""
}
cleanup() { stop_all; stop_discovery_server; rm -rf "$tails"; }
on_interrupt() { trap - INT TERM; echo; echo "run_mission: interrupted, stopping the processes" >&2; stop_all; stop_discovery_server; wait 2>/dev/null || true; rm -rf "$tails"; exit 130; }
trap on_interrupt INT TERM
trap cleanup EXIT

start() {  # start NAME [--echo] COMMAND...: output to DIR/logs/NAME.log (through log_tail.py)
  local n=$1 echo=""; shift
  if [ "$1" = --echo ]; then echo=--echo; shift; fi
  mkfifo "$tails/$n.fifo"
  /usr/bin/python3 "$root/scripts/lib/log_tail.py" "$out/logs/$n.log" "$tails/$n" $echo <"$tails/$n.fifo" &
  tee_pids+=($!)
  if [ -n "$echo" ]; then "$@" >"$tails/$n.fifo" 2>&1 & else "$@" >"$tails/$n.fifo" 2>&1 & fi
  pids+=($!); names+=("$n")
}
name_of() { local i; for i in "${!pids[@]}"; do if [ "${pids[$i]}" = "$1" ]; then echo "${names[$i]}"; fi; done; }
tail_of() {  # the last lines a process printed, once its output has been read to the end (bounded)
  local i
  for i in "${!pids[@]}"; do
    if [ "${names[$i]}" = "$1" ]; then
      for _ in $(seq 1 50); do kill -0 "${tee_pids[$i]}" 2>/dev/null || break; sleep 0.05; done
    fi
  done
  tail -n "${2:-5}" "$tails/$1" 2>/dev/null | sed 's/^/    /'
}
echo "run_mission: $name, clock ${clock:-as in the mission file}, DDS domain $domain${vehicle:+, vehicle $vehicle}, results in $out" >&2
if [ $discovery_server -eq 1 ]; then
  # Discovery through a server on this host (server id 0: the prefix the profile expects); it dies
  # with the launcher (pdeathsig) and is stopped after every other process.
  setpriv --pdeathsig TERM fast-discovery-server -i 0 -l 127.0.0.1 -p "$ds_port" >"$out/logs/discovery_server.log" 2>&1 &
  ds_pid=$!
  for _ in $(seq 1 100); do
    grep -q "Server is running" "$out/logs/discovery_server.log" 2>/dev/null && break
    kill -0 "$ds_pid" 2>/dev/null || break
    sleep 0.05
  done
  if ! grep -q "Server is running" "$out/logs/discovery_server.log" 2>/dev/null; then
    echo "run_mission: the discovery server did not start on 127.0.0.1:$ds_port; its output ($out/logs/discovery_server.log):" >&2
    sed 's/^/    /' "$out/logs/discovery_server.log" >&2
    exit 1
  fi
  export AUV_PARTICIPANT_PROFILE=auv_participant_discovery_server_local AUV_DISCOVERY_SERVER=127.0.0.1:$ds_port
  echo "run_mission: discovery through the Fast DDS Discovery Server on 127.0.0.1:$ds_port (pid $ds_pid)" >&2
fi
# The checks before any process of the mission starts. The timeout counts from here: they read the
# mission too, and must not hang the launch. run_bounded WHAT COMMAND...: its exit code in rc.
deadline=$((SECONDS + timeout))
run_bounded() {
  local what=$1 pid
  shift
  "$@" &
  pid=$!
  while kill -0 "$pid" 2>/dev/null && [ $SECONDS -lt $deadline ]; do sleep 0.05; done
  if kill -0 "$pid" 2>/dev/null; then
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    echo "run_mission: $name: the launcher's timeout of $timeout s expired in $what; nothing was started" >&2
    exit 1
  fi
  set +e; wait "$pid"; rc=$?; set -e
}
# The MPC's check (the mission, and that its GA fits the sample period), with no DDS entity yet.
run_bounded "the MPC's check (auv_mpc --check)" "$(prog mpc/auv_mpc)" "${common[@]}" --check
[ $rc -ne 0 ] && exit $rc
# One set of processes per vehicle: refuse before starting any when this vehicle is already served.
run_bounded "the preflight (auv_recorder --preflight: the vehicle looked for on DDS)" \
  "$(prog recorder/auv_recorder)" "${common[@]}" --preflight
if [ $rc -ne 0 ]; then
  [ $rc -eq 5 ] && echo "run_mission: $name: outcome refused: vehicle ${vehicle:-of the mission} is already flown or being launched on DDS domain $domain (nothing was started)" >&2
  exit $rc
fi
if [ $monitor -eq 1 ]; then
  monitor_args=(--mission "$mission_file" --port "$monitor_port")
  [ -n "$qos" ] && monitor_args+=(--qos "$qos")
  [ -n "$vehicle" ] && monitor_args+=(--vehicle "$vehicle")
  start auv_monitor "$(prog monitor/auv_monitor)" "${monitor_args[@]}"
  monitor_pid=${pids[-1]} url=""
  for _ in $(seq 1 100); do  # bounded: its first line is the URL, once it listens
    url=$(sed -n 's|^auv_monitor: \(http://[^ ]*\).*|\1|p' "$out/logs/auv_monitor.log" 2>/dev/null | head -1 || true)
    [ -n "$url" ] && break
    kill -0 "$monitor_pid" 2>/dev/null || break
    sleep 0.05
  done
  if [ -z "$url" ]; then
    echo "run_mission: auv_monitor did not start; its output ends with:" >&2
    tail_of auv_monitor >&2
    exit 1
  fi
  echo "run_mission: live view at $url" >&2
fi
# The MPC takes guidance, and the recorder and the vehicle side take guidance and the MPC, only
# from the processes started here: another participant claiming to be one of them (a copied
# announcement) is a conflict, which the vehicle side refuses to fly with (AUV_EXPECTED_PEERS).
start auv_guidance "$(prog guidance/auv_guidance)" "${common[@]}"
export AUV_EXPECTED_PEERS="auv_guidance=${pids[-1]}"
start auv_mpc "$(prog mpc/auv_mpc)" "${common[@]}"
export AUV_EXPECTED_PEERS="auv_guidance=${pids[-2]} auv_mpc=${pids[-1]}"
# The recorder's progress line goes to the terminal as well as to its log.
start auv_recorder --echo "$(prog recorder/auv_recorder)" "${common[@]}" --out "$out" --progress
recorder=${pids[-1]}
plant_args=("${common[@]}")
[ -n "$clock" ] && plant_args+=(--clock "$clock")
[ -n "$start_at" ] && [ "$plant" = plant ] && plant_args+=(--start "$start_at")
if [ "$plant" = bridge ]; then
  # Hardware in the loop: auv_bridge takes auv_plant's place on DDS; the emulator plays the vehicle
  # at the far end of the link (it joins no DDS domain).
  emu_args=("$mission_file" --link "$link")
  [ -n "$clock" ] && emu_args+=(--clock "$clock")
  [ -n "$start_at" ] && emu_args+=(--start "$start_at")
  bridge_args=("${plant_args[@]}" --link "$link")
  if [ -n "$link_key" ]; then emu_args+=(--key "$link_key"); bridge_args+=(--key "$link_key"); fi
  emu_args+=(${vehicle_args[@]+"${vehicle_args[@]}"})
  if [ "$link" = serial ]; then
    # A pty pair stands in for the serial cable; socat dies with the launcher (pdeathsig).
    setpriv --pdeathsig TERM socat pty,raw,echo=0,link="$out/bridge.tty" pty,raw,echo=0,link="$out/vehicle.tty" \
      >"$out/logs/socat.log" 2>&1 &
    socat_pid=$!
    for _ in $(seq 1 100); do [ -e "$out/bridge.tty" ] && [ -e "$out/vehicle.tty" ] && break; sleep 0.1; done
    [ -e "$out/bridge.tty" ] && [ -e "$out/vehicle.tty" ] || { echo "run_mission: socat made no pty pair ($out/logs/socat.log)" >&2; exit 1; }
    emu_args+=(--device "$out/vehicle.tty")
    bridge_args+=(--device "$out/bridge.tty")
  fi
  start auv_vehicle_emulator "$(prog vehicle_emulator/auv_vehicle_emulator)" "${emu_args[@]}"
  start auv_bridge "$(prog bridge/auv_bridge)" "${bridge_args[@]}"
else
  start auv_plant "$(prog plant/auv_plant)" "${plant_args[@]}"
fi

# Wait until one process ends (the recorder, at mission end) or the timeout. Polling with short
# sleeps rather than a long-lived timer process: nothing of ours outlives a killed launcher.
status=0 finished="" rc=0 cause="" fallback=""
ended() {  # ended PID: true when it has exited; its code in rc
  kill -0 "$1" 2>/dev/null && return 1
  set +e; wait "$1"; rc=$?; set -e
  return 0
}
while [ -z "$finished" ]; do
  for pid in "${pids[@]}"; do
    if ended "$pid"; then finished=$pid; break; fi
  done
  [ -n "$finished" ] && break
  if [ $SECONDS -ge $deadline ]; then finished=timeout; break; fi
  sleep 0.1
done
signal_name() { if [ "$1" -gt 128 ]; then kill -l $(($1 - 128)) 2>/dev/null | sed 's/^/killed by SIG/' || true; fi; }
if [ "$finished" = timeout ]; then
  cause="the launcher's timeout of $timeout s expired"
  echo "run_mission: $cause" >&2; status=1
elif [ "$finished" != "$recorder" ] && [ $rc -eq 4 ]; then
  # The process ended the mission for a reason it published on auv/event: the recorder ends the
  # mission with that reason by itself (bounded wait).
  who=$(name_of "$finished")
  echo "run_mission: $who aborted the mission; its output ends with:" >&2
  tail_of "$who" >&2
  for _ in $(seq 1 50); do ended "$recorder" && break; sleep 0.1; done
  kill -0 "$recorder" 2>/dev/null && cause="$who aborted the mission (exit code 4)"
  status=4
elif [ "$finished" != "$recorder" ]; then
  who=$(name_of "$finished")
  how=$(signal_name $rc); how=${how:-code $rc}
  cause="$who exited early with $how"
  echo "run_mission: $cause; its output ($out/logs/$who.log) ends with:" >&2
  tail_of "$who" >&2
  case $rc in 2) status=2 ;; 5) status=5 ;; *) status=1 ;; esac
else
  case $rc in
    0|3|4) status=$rc ;;
    2) status=2; echo "run_mission: auv_recorder rejected the configuration:" >&2; tail_of auv_recorder >&2 ;;
    *) how=$(signal_name $rc); cause="auv_recorder failed with ${how:-code $rc}"; status=1
       echo "run_mission: $cause; its output ends with:" >&2; tail_of auv_recorder >&2 ;;
  esac
  if [ $rc -eq 4 ]; then
    echo "run_mission: auv_recorder ended the mission early; its output ends with:" >&2
    tail_of auv_recorder 3 >&2
    # If it could not say why in metrics.json (a full disk), its last line says it.
    fallback=$(tail_of auv_recorder 1 | sed 's/^ *//')
  fi
fi

# Stop the others and collect every exit code: each must stop cleanly (0) on SIGTERM.
stop_all
for i in "${!pids[@]}"; do
  [ "${pids[$i]}" = "$finished" ] && continue
  set +e; wait "${pids[$i]}"; rc=$?; set -e
  if [ $rc -ne 0 ] && [ "${names[$i]}" != auv_recorder ] && [ $status -eq 0 ]; then
    echo "run_mission: ${names[$i]} exited with code $rc (log: $out/logs/${names[$i]}.log)" >&2; status=1
    cause="${names[$i]} exited with code $rc when stopped"
  fi
done
pids=()
# The link goes last, so neither end sees it hang up while stopping (socat is not in pids: it
# exits 143 on SIGTERM, which is no failure).
if [ -n "$socat_pid" ]; then
  kill -TERM "$socat_pid" 2>/dev/null || true
  wait "$socat_pid" 2>/dev/null || true
  rm -f "$out/bridge.tty" "$out/vehicle.tty"
fi
stop_discovery_server
wait 2>/dev/null || true

# The summary, and the outcome: the recorder's, unless the launcher knows better (a process failed,
# the timeout expired), in which case metrics.json is amended (atomically) to say so.
outcome_line=$(/usr/bin/python3 "$root/scripts/lib/mission_outcome.py" "$out/metrics.json" "$cause" "$fallback") || true
if [ $plots -eq 1 ] && [ -s "$out/log.csv" ]; then
  if [ -x "$root/scripts/plot_mission.py" ]; then
    /usr/bin/python3 "$root/scripts/plot_mission.py" "$out" >&2 || { echo "run_mission: plotting failed" >&2; [ $status -eq 0 ] && status=1; }
  else
    echo "run_mission: scripts/plot_mission.py not found; no plots" >&2
  fi
fi
echo "run_mission: results in $out" >&2
# The last line: how the mission ended, and why.
echo "run_mission: $name: ${outcome_line:-outcome unknown}" >&2
exit $status
}
