#!/usr/bin/env bash
# Flies a mission with the real processes: auv_recorder, auv_guidance, auv_mpc and auv_plant, each
# its own DDS participant, talking over Fast DDS (shared memory / UDP 127.0.0.1 by default).
# Installs what is missing and builds first. Shows progress, stops every process it started at the
# end or on Ctrl-C, writes the plots, exits non-zero if any process failed.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

usage() {
  cat <<USAGE
Usage: scripts/run_mission.sh [MISSION] [options]

MISSION       a name in config/missions/ (default: cable_tracking) or a mission file path
              shipped: cable_tracking, cable_tracking_paper$(ls "$root/config/missions" | sed -n 's/\.yaml$//p' | grep -v -x -e cable_tracking -e cable_tracking_paper | sed 's/^/, /' | tr -d '\n')
--clock MODE  lockstep (default: as fast as the machine allows, deterministic) or realtime (2 Hz wall clock)
--plant P     plant (default: the simulated vehicle) or bridge (hardware in the loop: auv_bridge, here
              with auv_vehicle_emulator playing the vehicle at the far end of the link)
--link L      with --plant bridge: udp (default), serial (a socat pty pair stands in for the cable),
              or a link file (config/bridge/*.yaml)
--link-key F  with --plant bridge: authenticate the link with this pre-shared key, given to both ends
              (make one with scripts/make_link_key.sh F)
--vehicle-arg A  with --plant bridge: one more argument for auv_vehicle_emulator (repeatable; e.g. its
              fault injection, see auv_vehicle_emulator --help)
--out DIR     results folder (default: results/<mission>-<date>-<time>; results/latest points to it)
--domain N    DDS domain id (default: \$AUV_DOMAIN_ID, else 0)
--qos FILE    Fast DDS XML profiles (default: config/qos/auv_qos.xml, host-local)
--timeout S   give up after S seconds (default: 600, or the mission time + 60 s in realtime)
--no-plots    do not write the PNG plots
--no-build    use the binaries as they are (with --build-dir)
--build-dir D build tree (default: build/)
-h, --help    this text

Results: DIR/log.csv (one row per tick), DIR/timing.csv, DIR/metrics.json, DIR/mission.yaml,
DIR/*.png (trajectory, heading, rudder, offset or cross-track), DIR/logs/<process>.log.
Exit codes: 0 mission complete, 1 a process failed or the mission timed out, 2 bad arguments or
configuration, 130 interrupted.
USAGE
}

mission=cable_tracking clock="" out="" domain=${AUV_DOMAIN_ID:-0} qos="" timeout="" plots=1 build=1
plant=plant link=udp link_key="" vehicle_args=() socat_pid=""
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
    --domain) domain=${2:?--domain needs a number}; shift ;;
    --qos) qos=${2:?--qos needs a file}; shift ;;
    --timeout) timeout=${2:?--timeout needs seconds}; shift ;;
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

if [ -f "$mission" ]; then mission_file=$(cd "$(dirname "$mission")" && pwd)/$(basename "$mission")
elif [ -f "$root/config/missions/$mission.yaml" ]; then mission_file=$root/config/missions/$mission.yaml
else echo "run_mission: no mission '$mission' (not a file, not in config/missions/)" >&2; exit 2; fi
name=$(basename "$mission_file" .yaml)

[ "$build" -eq 1 ] && "$root/scripts/build.sh" "$build_dir"
bin=$build_dir/services
needed=(recorder/auv_recorder guidance/auv_guidance mpc/auv_mpc plant/auv_plant)
[ "$plant" = bridge ] && needed+=(bridge/auv_bridge vehicle_emulator/auv_vehicle_emulator)
for b in "${needed[@]}"; do
  [ -x "$bin/$b" ] || { echo "run_mission: $bin/$b is missing (build first, or drop --no-build)" >&2; exit 1; }
done

if [ -z "$out" ]; then
  out=$root/results/$name-$(date +%Y%m%d-%H%M%S)
  mkdir -p "$root/results"
  ln -sfn "$(basename "$out")" "$root/results/latest"
fi
mkdir -p "$out/logs"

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

pids=() names=()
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
on_interrupt() { trap - INT TERM; echo; echo "run_mission: interrupted, stopping the processes" >&2; stop_all; wait 2>/dev/null || true; exit 130; }
trap on_interrupt INT TERM
trap 'stop_all' EXIT

start() {  # start NAME COMMAND...: output to DIR/logs/NAME.log
  local n=$1; shift
  "$@" >"$out/logs/$n.log" 2>&1 &
  pids+=($!); names+=("$n")
}
name_of() { local i; for i in "${!pids[@]}"; do if [ "${pids[$i]}" = "$1" ]; then echo "${names[$i]}"; fi; done; }
echo "run_mission: $name, clock ${clock:-as in the mission file}, DDS domain $domain, results in $out" >&2
# The recorder's progress line (its stderr) goes to the terminal, the rest of its output to its log.
"$bin/recorder/auv_recorder" "${common[@]}" --out "$out" --progress >"$out/logs/auv_recorder.log" &
recorder=$!
pids+=($recorder); names+=(auv_recorder)
start auv_guidance "$bin/guidance/auv_guidance" "${common[@]}"
start auv_mpc "$bin/mpc/auv_mpc" "${common[@]}"
plant_args=("${common[@]}")
[ -n "$clock" ] && plant_args+=(--clock "$clock")
if [ "$plant" = bridge ]; then
  # Hardware in the loop: auv_bridge takes auv_plant's place on DDS; the emulator plays the vehicle
  # at the far end of the link (it joins no DDS domain).
  emu_args=("$mission_file" --link "$link")
  [ -n "$clock" ] && emu_args+=(--clock "$clock")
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
  start auv_vehicle_emulator "$bin/vehicle_emulator/auv_vehicle_emulator" "${emu_args[@]}"
  start auv_bridge "$bin/bridge/auv_bridge" "${bridge_args[@]}"
else
  start auv_plant "$bin/plant/auv_plant" "${plant_args[@]}"
fi

# Wait until one process ends (the recorder, at mission end) or the timeout. Polling with short
# sleeps rather than a long-lived timer process: nothing of ours outlives a killed launcher.
status=0 finished="" rc=0
deadline=$((SECONDS + timeout))
while [ -z "$finished" ]; do
  for pid in "${pids[@]}"; do
    if ! kill -0 "$pid" 2>/dev/null; then
      finished=$pid
      set +e; wait "$pid"; rc=$?; set -e
      break
    fi
  done
  [ -n "$finished" ] && break
  if [ $SECONDS -ge $deadline ]; then finished=timeout; break; fi
  sleep 0.1
done
if [ "$finished" = timeout ]; then
  echo "run_mission: timed out after $timeout s" >&2; status=1
elif [ "$finished" = "$recorder" ] && [ $rc -eq 0 ]; then
  :  # mission complete
else
  who=$(name_of "$finished")
  echo "run_mission: $who exited early with code $rc; its log ($out/logs/$who.log) ends with:" >&2
  tail -n 5 "$out/logs/$who.log" | sed 's/^/    /' >&2
  if [ $rc -eq 2 ]; then status=2; else status=1; fi
fi

# Stop the others and collect every exit code: each must stop cleanly (0) on SIGTERM.
stop_all
for i in "${!pids[@]}"; do
  [ "${pids[$i]}" = "$finished" ] && continue
  set +e; wait "${pids[$i]}"; rc=$?; set -e
  if [ $rc -ne 0 ] && [ "${names[$i]}" != auv_recorder ] && [ $status -eq 0 ]; then
    echo "run_mission: ${names[$i]} exited with code $rc (log: $out/logs/${names[$i]}.log)" >&2; status=1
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
wait 2>/dev/null || true

if [ -f "$out/metrics.json" ]; then
  /usr/bin/env python3 - "$out/metrics.json" <<'PY' >&2 || true
import json, sys
m = json.load(open(sys.argv[1]))
def f(v, unit):
    return "n/a" if v is None else f"{v:.2f}{unit}"
r = m["rudder_deg"]
line = (f"run_mission: {m['mission']}: {m['ticks']} ticks, completed {m['completed']}, "
        f"rudder std {f(r['std'], ' deg')}, max |rudder| {f(r['max_abs'], ' deg')}")
if "offset_error_m" in m:
    o = m["offset_error_m"]
    line += f", offset error final {f(o['final'], ' m')} (rms last 100: {f(o['rms_last_100'], ' m')})"
if m.get("waypoints_total"):
    line += (f", cross-track MSE {f(m['cross_track_mse_m2'], ' m^2')}, "
             f"waypoints {m['waypoints_reached']}/{m['waypoints_total']}")
print(line)
PY
fi
if [ $plots -eq 1 ] && [ -s "$out/log.csv" ]; then
  if [ -x "$root/scripts/plot_mission.py" ]; then
    /usr/bin/python3 "$root/scripts/plot_mission.py" "$out" >&2 || { echo "run_mission: plotting failed" >&2; status=1; }
  else
    echo "run_mission: scripts/plot_mission.py not found; no plots" >&2
  fi
fi
echo "run_mission: results in $out" >&2
exit $status
