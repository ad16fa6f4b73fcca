#!/usr/bin/python3
"""How the cost of a fleet grows (scripts/bench_fleet.sh): N = 1, 3, 10 vehicles on one DDS domain,
each its four processes (recorder, guidance, MPC, plant) in its own partition, every vehicle flying
the paper's 300-tick cable mission in lockstep, all at once. For each N:

- ticks/s per vehicle and for the fleet (ticks 1..299 from each recorder's timing.csv: after
  discovery), against N = 1;
- CPU per tick per vehicle: the utime + stime of all 4N processes over the flight (sampled from
  /proc at each vehicle's first and last tick) over N x 299 ticks, against N = 1;
- discovery: launch of the 4N processes to each vehicle's first tick (median and worst);
- memory: the peak RSS (VmHWM) of each process, largest and median.

Prints a markdown table and writes it to OUT/<date>.md (default results/bench_fleet/).
usage: fleet_bench.py --build-dir D [--out DIR] [--domain N] [--sizes 1,3,10] [--isolation partition|filter|domain|both]
                      [--profile NAME]   (the participant profile of config/qos/auv_qos.xml, e.g.
                                     auv_participant_vehicle: AUV_PARTICIPANT_PROFILE)
                      [--ticks T]   (T > 300: the same mission flown longer, so that discovery of the
                                     other vehicles is over for most of the flight)
                      [--clock realtime]   (2 Hz: what a tick costs when the vehicles fly for real)
                      [--discovery simple|server]   (server: every process a client of one Fast DDS
                                     Discovery Server on 127.0.0.1, started here; its CPU is shared out
                                     over the vehicles' figures)"""
import argparse
import csv
import datetime
import os
import re
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scripts", "lib"))
import variants  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NODES = ("auv_recorder", "auv_guidance", "auv_mpc", "auv_plant")
FOLDER = {"auv_recorder": "recorder", "auv_guidance": "guidance", "auv_mpc": "mpc", "auv_plant": "plant"}
TICKS = 300  # the paper mission's; --ticks changes it
CLOCK = "lockstep"  # --clock changes it
DISCOVERY = "simple"  # --discovery changes it
PROFILE = ""  # --profile changes it
CLK = os.sysconf("SC_CLK_TCK")


def cpu_s(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / CLK
    except OSError:
        return None


def hwm_mb(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return None


def lo_tx_packets():
    """Packets sent on the loopback interface so far (the whole machine: run it idle)."""
    with open("/proc/net/dev") as f:
        for line in f:
            if line.strip().startswith("lo:"):
                return int(line.split(":", 1)[1].split()[9])
    return 0


def rows(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError:
        return []


def fly(build, work, domain, n, isolation):
    mission_text = open(os.path.join(ROOT, "config", "missions", "cable_tracking_paper.yaml")).read()
    mission_text = variants.cut_short(mission_text, TICKS)  # the goal window and the bias cut to fit
    mission_text = re.sub(r"(?m)^(  clock:) lockstep ", rf"\1 {CLOCK} ", mission_text)
    mission_text = re.sub(r"\.\./(vehicles|models)/", os.path.join(ROOT, "config", r"\1") + "/", mission_text)
    mission = os.path.join(work, "mission.yaml")
    with open(mission, "w") as f:
        f.write(mission_text)
    # domain: each vehicle on a DDS domain of its own (domain + v - 1), still in its partition.
    env = dict(os.environ, AUV_DOMAIN_ID=str(domain), AUV_PARENT_PID=str(os.getpid()),
               AUV_ISOLATION="partition" if isolation == "domain" else isolation)
    if PROFILE:
        env["AUV_PARTICIPANT_PROFILE"] = PROFILE
    lo0 = lo_tx_packets()
    procs = {}  # (vehicle, node) -> Popen
    server = None
    if DISCOVERY == "server":
        # One server for the whole fleet, on a port of this run (clear of the domain's DDS ports).
        port = 11811 + domain % 1000
        server = subprocess.Popen(["fast-discovery-server", "-i", "0", "-l", "127.0.0.1", "-p", str(port)],
                                  stdout=open(os.path.join(work, "discovery_server.log"), "w"), stderr=subprocess.STDOUT)
        env.update(AUV_PARTICIPANT_PROFILE="auv_participant_discovery_server_local",
                   AUV_DISCOVERY_SERVER=f"127.0.0.1:{port}")
    server_cpu0 = None
    t_launch = time.monotonic()
    t_launch_ns = time.clock_gettime_ns(time.CLOCK_MONOTONIC)
    for v in range(1, n + 1):
        out = os.path.join(work, f"v{v}")
        for node in NODES:
            args = [os.path.join(build, "services", FOLDER[node], node), mission, "--vehicle", str(v)]
            if node == "auv_recorder":
                args += ["--out", out]
            log = open(os.path.join(work, f"v{v}_{node}.log"), "w")
            venv = dict(env, AUV_DOMAIN_ID=str(domain + v - 1)) if isolation == "domain" else env
            procs[(v, node)] = subprocess.Popen(args, env=venv, stdout=log, stderr=subprocess.STDOUT)
    # CPU of each vehicle's four processes from its first tick (tick 1 in its log) to its last (its
    # recorder ends: its own figure then comes from wait4, the other three's from /proc).
    first_cpu, spent, peak = {}, {}, {}
    deadline = t_launch + 600
    while time.monotonic() < deadline and len(spent) < n:
        for v in range(1, n + 1):
            if v not in first_cpu and len(rows(os.path.join(work, f"v{v}", "log.csv"))) >= 2:
                first_cpu[v] = {k: cpu_s(procs[(v, k)].pid) or 0.0 for k in NODES}
                if server is not None and server_cpu0 is None:
                    server_cpu0 = cpu_s(server.pid) or 0.0
            rec = procs[(v, "auv_recorder")]
            if v in first_cpu and v not in spent:
                pid, status, usage = os.wait4(rec.pid, os.WNOHANG)
                if pid == rec.pid:
                    rec.returncode = os.waitstatus_to_exitcode(status)
                    now = {k: cpu_s(procs[(v, k)].pid) or 0.0 for k in NODES if k != "auv_recorder"}
                    now["auv_recorder"] = usage.ru_utime + usage.ru_stime
                    spent[v] = sum(now[k] - first_cpu[v][k] for k in NODES)
        for key, p in procs.items():
            h = hwm_mb(p.pid)
            if h is not None:
                peak[key] = max(peak.get(key, 0), h)
        time.sleep(0.05)
    lo1 = lo_tx_packets()
    # The server's CPU over the flights, shared out over the vehicles' ticks.
    server_us_per_tick = 0.0
    if server is not None:
        server_us_per_tick = ((cpu_s(server.pid) or 0.0) - (server_cpu0 or 0.0)) / (n * (TICKS - 1)) * 1e6
        procs[(0, "discovery_server")] = server
    for p in procs.values():
        if p.poll() is None:
            p.terminate()
    for p in procs.values():
        try:
            p.wait(timeout=15)
        except subprocess.TimeoutExpired:
            p.kill()
    result = {"n": n, "rates": [], "first_tick_s": [], "complete": 0, "isolation": isolation, "discovery": DISCOVERY,
              "lo_packets_per_tick_per_vehicle": (lo1 - lo0) / (n * TICKS)}
    for v in range(1, n + 1):
        timing = rows(os.path.join(work, f"v{v}", "timing.csv"))
        if len(timing) >= TICKS:
            result["complete"] += 1
            t1, tl = int(timing[1]["state_rx_mono_ns"]), int(timing[TICKS - 1]["state_rx_mono_ns"])
            result["rates"].append((TICKS - 2) / ((tl - t1) * 1e-9))
            result["first_tick_s"].append((int(timing[0]["state_rx_mono_ns"]) - t_launch_ns) * 1e-9)
    result["cpu_per_tick_per_vehicle_us"] = (
        statistics.median(spent.values()) / (TICKS - 1) * 1e6 + server_us_per_tick) if spent else None
    result["rss_mb_max"] = max(peak.values()) if peak else None
    result["rss_mb_median"] = statistics.median(peak.values()) if peak else None
    return result


def main(argv):
    global TICKS, CLOCK, DISCOVERY, PROFILE
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build-dir", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "bench_fleet"))
    ap.add_argument("--domain", type=int, default=100)
    ap.add_argument("--sizes", default="1,3,10")
    ap.add_argument("--profile", default="", help="participant profile (AUV_PARTICIPANT_PROFILE; default: the nodes' own)")
    ap.add_argument("--isolation", default="partition", help="partition (the default), domain (each vehicle on a DDS "
                    "domain of its own, from --domain up), filter (content-filtered "
                    "topics on the vehicle_id key), or both: every size with each")
    ap.add_argument("--ticks", type=int, default=TICKS, help="ticks per vehicle (default 300, the paper's)")
    ap.add_argument("--clock", choices=("lockstep", "realtime"), default=CLOCK)
    ap.add_argument("--discovery", choices=("simple", "server"), default=DISCOVERY,
                    help="simple (unicast to this host's well-known ports: the default profile, at most 16 "
                    "vehicles) or server (one Fast DDS Discovery Server for the fleet)")
    a = ap.parse_args(argv)
    TICKS, CLOCK, DISCOVERY, PROFILE = a.ticks, a.clock, a.discovery, a.profile
    sizes = [int(x) for x in a.sizes.split(",")]
    stamp = datetime.datetime.now().strftime("%Y-%m-%d-%H%M%S")
    base = os.path.join(a.out, stamp)
    isolations = ("partition", "filter") if a.isolation == "both" else (a.isolation,)
    results = []
    runs = [(n, iso) for iso in isolations for n in sizes]
    for i, (n, iso) in enumerate(runs):
        work = os.path.join(base, f"{iso}_n{n}")
        os.makedirs(work, exist_ok=True)
        print(f"fleet_bench: {n} vehicles ({4 * n} processes), isolation {iso}, on domain {a.domain + i}"
              f"{f'..{a.domain + i + n - 1}' if iso == 'domain' and n > 1 else ''}", file=sys.stderr)
        results.append(fly(a.build_dir, work, a.domain + i, n, iso))
    one = results[0]
    med = lambda xs: statistics.median(xs) if xs else float("nan")
    ref_rate, ref_cpu = med(one["rates"]), one["cpu_per_tick_per_vehicle_us"]
    lines = [f"#### Fleet scaling {stamp}", "",
             f"`scripts/bench_fleet.sh` on {os.cpu_count()} cores: N vehicles, each in its partition, on one DDS "
             f"domain (isolation domain: each on a domain of its own), {TICKS}-tick cable_tracking_paper in {CLOCK}, all at once, discovery {DISCOVERY}"
             f"{' (the server CPU shared out over the vehicles)' if DISCOVERY == 'server' else ''}"
             f"{', participant profile ' + PROFILE if PROFILE else ''}; ratios against "
             f"N = {one['n']}.",
             "",
             "| vehicles (processes) | isolation | flown to the end | ticks/s per vehicle (median) | ratio | fleet ticks/s | "
             "CPU per tick per vehicle [us] | ratio | loopback packets per tick per vehicle | launch to first tick [s] "
             "(median / worst) | peak RSS [MB] (largest / median) |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        rate = med(r["rates"])
        cpu = r["cpu_per_tick_per_vehicle_us"]
        lines.append(
            f"| {r['n']} ({4 * r['n']}) | {r['isolation']} | {r['complete']}/{r['n']} | {rate:.0f} | {rate / ref_rate:.2f} | "
            f"{sum(r['rates']):.0f} | {cpu:.0f} | {cpu / ref_cpu:.2f} | {r['lo_packets_per_tick_per_vehicle']:.1f} | "
            f"{med(r['first_tick_s']):.2f} / {max(r['first_tick_s'] or [float('nan')]):.2f} | "
            f"{r['rss_mb_max']:.1f} / {r['rss_mb_median']:.1f} |")
    report = "\n".join(lines) + "\n"
    with open(os.path.join(a.out, stamp + ".md"), "w") as f:
        f.write(report)
    print(report)
    return 0 if all(r["complete"] == r["n"] for r in results) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
