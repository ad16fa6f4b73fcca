#!/usr/bin/python3
"""Flies a fleet (scripts/run_fleet.sh): every vehicle of a fleet file with its own recorder,
guidance, MPC and plant, all on one DDS domain, each vehicle in the DDS partition of its id. One
scripts/run_mission.sh per vehicle (--vehicle, --start), each writing FLEET_DIR/<vehicle>/ with the
usual files; one progress line per vehicle; at the end a table of outcomes and FLEET_DIR/fleet.png
(every track on one map). Stops everything on Ctrl-C or when killed (each launcher dies with this
process and stops its own).

usage: run_fleet.sh [FLEET] [--clock lockstep|realtime] [--domain N] [--domain-per-vehicle] [--out DIR]
                    [--no-plots] [--no-build] [--build-dir D] [--timeout S]

--domain-per-vehicle: vehicle i of the file (from 0) on DDS domain N + i, with the lean participant
profile auv_participant_vehicle (one vehicle and a tool or two per domain): past the 16 vehicles
one domain holds on a host (docs/fleet-and-hosts.md).

FLEET: a fleet file, or a name in config/fleets/ (default: three_vehicles).
Exit codes: 0 every vehicle reached its goal; else the worst of the vehicles' own (run_mission.sh:
2 bad configuration, 1 a process failed, 5 refused, 4 aborted, 3 tick limit), 130 interrupted.
The fleet file (annotated: config/fleets/three_vehicles.yaml):
  fleet:
    name: NAME
    vehicles:
      - {name: FOLDER, id: VEHICLE_ID, mission: MISSION, start: {x_m: X, y_m: Y, psi_deg: PSI}}
"""
import argparse
import datetime
import os
import signal
import subprocess
import sys
import time

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SEVERITY = (2, 1, 5, 4, 3)  # worst first: which vehicle's code the fleet exits with
OUTCOME_OF = {0: "goal_reached", 3: "tick_limit", 4: "aborted", 5: "refused", 2: "bad configuration",
              1: "failed", 130: "interrupted"}


class FleetError(Exception):
    """A fleet file that cannot be flown: exit 2, naming the file, the key and why."""


class UniqueKeyLoader(yaml.SafeLoader):
    """YAML with a key given twice rejected (the first would win silently), as the C++ reader does."""


def _unique_mapping(loader, node, deep=False):
    seen = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        if key in seen:
            raise FleetError(f"duplicate key '{key}', on line {seen[key] + 1} and on line {key_node.start_mark.line + 1}")
        seen[key] = key_node.start_mark.line
    return loader.construct_mapping(node, deep)


UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _unique_mapping)


def resolve(path_or_name, folder, kind, ext=".yaml"):
    for candidate in (path_or_name, os.path.join(folder, path_or_name), os.path.join(folder, path_or_name + ext)):
        if os.path.isfile(candidate):
            return os.path.abspath(candidate)
    raise FleetError(f"no {kind} '{path_or_name}' (not a file, not in {os.path.relpath(folder, ROOT)}/)")


def load_fleet(path):
    """The fleet file, strictly: every key known, ids and names distinct, missions found."""
    try:
        with open(path) as f:
            doc = yaml.load(f, Loader=UniqueKeyLoader)
    except yaml.YAMLError as e:
        raise FleetError(f"not valid YAML: {e}")
    except FleetError:
        raise
    def keys(d, where, required, optional=()):
        if not isinstance(d, dict):
            raise FleetError(f"{where}: expected a map of keys")
        for k in d:
            if k not in required and k not in optional:
                raise FleetError(f"{where}.{k}: unknown key (misspelt, or not used here)")
        for k in required:
            if k not in d:
                raise FleetError(f"{where}.{k}: missing required key")
    keys(doc, "(top level)", ["fleet"])
    fleet = doc["fleet"]
    keys(fleet, "fleet", ["name", "vehicles"])
    if not isinstance(fleet["vehicles"], list) or not fleet["vehicles"]:
        raise FleetError("fleet.vehicles: expected a list of vehicles, got none")
    vehicles, ids, names = [], set(), set()
    missions_dir = os.path.join(ROOT, "config", "missions")
    here = os.path.dirname(os.path.abspath(path))
    for i, v in enumerate(fleet["vehicles"]):
        where = f"fleet.vehicles[{i}]"
        keys(v, where, ["name", "id", "mission"], ["start"])
        name, vid = str(v["name"]), v["id"]
        if not name or "/" in name or name.startswith("."):
            raise FleetError(f"{where}.name: '{name}' cannot be a folder name")
        if not isinstance(vid, int) or isinstance(vid, bool) or vid < 0:
            raise FleetError(f"{where}.id: expected a vehicle id (0, 1, 2...), got {vid!r}")
        if vid in ids:
            raise FleetError(f"{where}.id: vehicle id {vid} twice: one vehicle has one set of processes")
        if name in names:
            raise FleetError(f"{where}.name: '{name}' twice")
        ids.add(vid)
        names.add(name)
        mission = v["mission"]
        mission_path = (resolve(mission, here, "mission") if os.sep in str(mission) or str(mission).endswith(".yaml")
                        else resolve(str(mission), missions_dir, "mission"))
        start = None
        if "start" in v:
            keys(v["start"], where + ".start", ["x_m", "y_m", "psi_deg"])
            try:
                start = tuple(float(v["start"][k]) for k in ("x_m", "y_m", "psi_deg"))
            except (TypeError, ValueError):
                raise FleetError(f"{where}.start: x_m, y_m and psi_deg must be numbers")
        vehicles.append({"name": name, "id": vid, "mission": mission_path, "start": start})
    return str(fleet["name"]), vehicles


def progress_line(v, out):
    """'cable  (1)  tick 412/1000  x 12.3 y 45.6' from the vehicle's log.csv, read from its end."""
    log = os.path.join(out, v["name"], "log.csv")
    last = ""
    try:
        with open(log, "rb") as f:
            f.seek(0, os.SEEK_END)
            size = f.tell()
            f.seek(max(0, size - 4096))
            lines = f.read().decode(errors="replace").splitlines()
            last = lines[-1] if len(lines) > 1 else ""
    except OSError:
        pass
    fields = last.split(",")
    if len(fields) < 4 or not fields[0].isdigit():
        return f"{v['name']:<20} vehicle {v['id']:<3} starting"
    return (f"{v['name']:<20} vehicle {v['id']:<3} tick {int(fields[0]) + 1:>6}  "
            f"x {float(fields[2]):8.1f} m  y {float(fields[3]):8.1f} m")


def main(argv):
    ap = argparse.ArgumentParser(prog="run_fleet.sh", description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("fleet", nargs="?", default="three_vehicles")
    ap.add_argument("--clock", choices=("lockstep", "realtime"))
    ap.add_argument("--domain", type=int, default=int(os.environ.get("AUV_DOMAIN_ID", "0")))
    ap.add_argument("--domain-per-vehicle", action="store_true")
    ap.add_argument("--out")
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument("--no-build", action="store_true")
    ap.add_argument("--build-dir", default=os.path.join(ROOT, "build"))
    ap.add_argument("--timeout", type=int, help="seconds each vehicle's launcher may take (default: its own)")
    a = ap.parse_args(argv)
    if not 0 <= a.domain <= 232:
        print(f"run_fleet: --domain expects 0..232, got {a.domain}", file=sys.stderr)
        return 2
    try:
        fleet_file = resolve(a.fleet, os.path.join(ROOT, "config", "fleets"), "fleet")
        name, vehicles = load_fleet(fleet_file)
    except FleetError as e:
        where = fleet_file if "fleet_file" in locals() else a.fleet
        print(f"run_fleet: configuration error: {where}: {e}", file=sys.stderr)
        return 2
    if a.domain_per_vehicle and a.domain + len(vehicles) - 1 > 232:
        print(f"run_fleet: --domain-per-vehicle: {len(vehicles)} vehicles from domain {a.domain} pass 232",
              file=sys.stderr)
        return 2
    out = a.out or os.path.join(ROOT, "results", f"{name}-{datetime.datetime.now():%Y%m%d-%H%M%S}")
    os.makedirs(out, exist_ok=True)
    where = (f"DDS domains {a.domain}..{a.domain + len(vehicles) - 1} (one each, profile auv_participant_vehicle)"
             if a.domain_per_vehicle else f"DDS domain {a.domain}")
    print(f"run_fleet: {name}: {len(vehicles)} vehicles on {where}, results in {out}", file=sys.stderr)

    launchers = []
    env = dict(os.environ, AUV_PARTICIPANT_PROFILE="auv_participant_vehicle") if a.domain_per_vehicle else None
    for i, v in enumerate(vehicles):
        domain = a.domain + i if a.domain_per_vehicle else a.domain
        cmd = ["setpriv", "--pdeathsig", "TERM", os.path.join(ROOT, "scripts", "run_mission.sh"), v["mission"],
               "--vehicle", str(v["id"]), "--domain", str(domain), "--out", os.path.join(out, v["name"]),
               "--no-build", "--build-dir", a.build_dir, "--no-plots"]
        if v["start"]:
            cmd += ["--start", ",".join(f"{c:g}" for c in v["start"])]
        if a.clock:
            cmd += ["--clock", a.clock]
        if a.timeout:
            cmd += ["--timeout", str(a.timeout)]
        os.makedirs(os.path.join(out, v["name"]), exist_ok=True)
        log = open(os.path.join(out, v["name"], "launcher.log"), "w")
        launchers.append((v, subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env)))

    interrupted = []
    def on_signal(sig, _frame):
        interrupted.append(sig)
        for _, p in launchers:
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)  # each stops what it started
    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)

    # One progress line per vehicle: redrawn in place on a terminal, else printed every 10 s.
    tty = sys.stderr.isatty()
    shown, printed_at = 0, 0.0
    while any(p.poll() is None for _, p in launchers):
        lines = [progress_line(v, out) + ("" if p.poll() is None else f"  done ({OUTCOME_OF.get(p.returncode, p.returncode)})")
                 for v, p in launchers]
        if tty:
            if shown:
                sys.stderr.write(f"\x1b[{shown}F")
            sys.stderr.write("".join(f"\x1b[2K{line}\n" for line in lines))
            shown = len(lines)
        elif time.monotonic() - printed_at >= 10:
            sys.stderr.write("".join(f"run_fleet: {line}\n" for line in lines))
            printed_at = time.monotonic()
        sys.stderr.flush()
        time.sleep(0.5)
    codes = {v["name"]: p.wait() for v, p in launchers}

    print("\n| vehicle | id | mission | outcome | reason |\n|---|---|---|---|---|", file=sys.stderr)
    for v, _ in launchers:
        last = ""
        try:
            with open(os.path.join(out, v["name"], "launcher.log")) as f:
                tail = [line for line in f.read().splitlines() if "outcome" in line]
            last = tail[-1].split("outcome", 1)[1].strip() if tail else ""
        except OSError:
            pass
        print(f"| {v['name']} | {v['id']} | {os.path.basename(v['mission'])[:-5]} | "
              f"{OUTCOME_OF.get(codes[v['name']], codes[v['name']])} | {last} |", file=sys.stderr)

    if not a.no_plots and not interrupted:
        plot = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "plot_fleet.py"), out,
                               *[v["name"] for v in vehicles]], capture_output=True, text=True)
        if plot.returncode != 0:
            print(f"run_fleet: fleet plot failed: {plot.stderr.strip()[-500:]}", file=sys.stderr)
        for v in vehicles:
            subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "plot_mission.py"), os.path.join(out, v["name"])],
                           capture_output=True, text=True)
    if interrupted:
        print(f"run_fleet: {name}: interrupted; results in {out}", file=sys.stderr)
        return 130
    failed = [c for c in codes.values() if c != 0]
    worst = next((c for c in SEVERITY if c in failed), max(failed) if failed else 0)
    good = sum(1 for c in codes.values() if c == 0)
    print(f"run_fleet: {name}: {good}/{len(vehicles)} vehicles reached their goal; results in {out}", file=sys.stderr)
    return worst


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
