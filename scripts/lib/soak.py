#!/usr/bin/python3
"""The soak run behind scripts/soak.sh: cable_tracking in realtime for --minutes, launched with
scripts/run_mission.sh; once a minute the RSS of each of the four processes (/proc/<pid>/status,
the launcher's children, found by PID) and, from the recorder's metrics.json, the tick, the failsafe
ticks, the plant's ticks without a command in time and its DDS rudder deadline misses, and the
MPC's failsafe commands. Prints a markdown table, writes it to OUT/<date>.md (default
results/soak/), and exits with the launcher's code."""
import argparse
import datetime
import json
import os
import re
import signal
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
NODES = ("auv_recorder", "auv_guidance", "auv_mpc", "auv_plant")


def children(pid):
    kids = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            with open(f"/proc/{entry}/comm") as f:
                name = f.read().strip()
        except OSError:
            continue
        if int(fields[1]) == pid and name in NODES:
            kids[name] = int(entry)
    return kids


def rss_mb(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--minutes", type=int, default=30)
    ap.add_argument("--domain", type=int, default=0)
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "soak"))
    a = ap.parse_args()
    stamp = datetime.datetime.now().strftime("%Y-%m-%d-%H%M%S")
    work = os.path.join(a.out, stamp)
    os.makedirs(work, exist_ok=True)
    ticks = a.minutes * 120  # T = 0.5 s
    with open(os.path.join(ROOT, "config", "missions", "cable_tracking.yaml")) as f:
        text = f.read()
    text = text.replace("  ticks: 1000 ", f"  ticks: {ticks} ", 1).replace("  clock: lockstep ", "  clock: realtime ", 1)
    text = re.sub(r"\.\./(vehicles|models)/", os.path.join(ROOT, "config", r"\1") + "/", text)
    mission = os.path.join(work, "soak.yaml")
    with open(mission, "w") as f:
        f.write(text)
    flight = os.path.join(work, "flight")
    # The launcher dies with this process (pdeathsig) and stops its own; SIGTERM here stops it too.
    signal.signal(signal.SIGTERM, lambda *_: (_ for _ in ()).throw(KeyboardInterrupt()))
    launcher = subprocess.Popen(["setpriv", "--pdeathsig", "TERM",
                                 os.path.join(ROOT, "scripts", "run_mission.sh"), mission, "--no-build", "--no-plots",
                                 "--domain", str(a.domain), "--out", flight, "--timeout", str(a.minutes * 60 + 120)],
                                stdout=subprocess.DEVNULL, stderr=open(os.path.join(work, "launcher.log"), "w"))
    rows = []
    t0 = time.monotonic()
    try:
        minute = 0
        while launcher.poll() is None:
            # Sample at each whole minute of the flight (and once at the start, when all are up).
            due = t0 + 60 * minute + (15 if minute == 0 else 0)
            while launcher.poll() is None and time.monotonic() < due:
                time.sleep(0.5)
            if launcher.poll() is not None:
                break
            kids = children(launcher.pid)
            try:
                with open(os.path.join(flight, "metrics.json")) as f:
                    met = json.load(f)
            except (OSError, ValueError):
                met = {}
            p = met.get("processes", {})
            row = {"minute": minute, "tick": met.get("ticks", 0)}
            row.update({n: rss_mb(kids[n]) if n in kids else None for n in NODES})
            row["failsafe_ticks"] = met.get("failsafe_ticks")
            row["missed_commands"] = p.get("auv_plant", {}).get("missed_commands")
            row["rudder_deadline_misses"] = p.get("auv_plant", {}).get("rudder_deadline_misses")
            row["mpc_failsafe_commands"] = p.get("auv_mpc", {}).get("failsafe_commands")
            rows.append(row)
            print(f"soak: minute {minute}: tick {row['tick']}, RSS " +
                  ", ".join(f"{n[4:]} {row[n]:.1f} MB" for n in NODES if row[n] is not None) +
                  f", failsafe ticks {row['failsafe_ticks']}, missed commands {row['missed_commands']}", file=sys.stderr)
            minute += 1
    except KeyboardInterrupt:
        print("soak: interrupted; stopping the mission", file=sys.stderr)
    finally:
        if launcher.poll() is None:
            launcher.terminate()
        rc = launcher.wait(timeout=60)
    with open(os.path.join(work, "launcher.log")) as f:
        last = f.read().strip().splitlines()[-1:] or [""]
    fmt = lambda v: "–" if v is None else (f"{v:.1f}" if isinstance(v, float) else str(v))
    table = ["| minute | tick | RSS recorder [MB] | RSS guidance [MB] | RSS MPC [MB] | RSS plant [MB] | failsafe ticks | "
             "ticks without a command in time | DDS rudder deadline misses | MPC failsafe commands |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        table.append("| " + " | ".join(fmt(r[k]) for k in ("minute", "tick", *NODES, "failsafe_ticks", "missed_commands",
                                                           "rudder_deadline_misses", "mpc_failsafe_commands")) + " |")
    report = (f"#### Soak {stamp}\n\n`scripts/soak.sh --minutes {a.minutes}`: cable_tracking, {ticks} ticks in realtime; "
              f"launcher exit code {rc}; {last[0].replace('run_mission: ', '')}\n\n" + "\n".join(table) + "\n")
    with open(os.path.join(a.out, stamp + ".md"), "w") as f:
        f.write(report)
    print(report)
    return rc


if __name__ == "__main__":
    sys.exit(main())
