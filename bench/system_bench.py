#!/usr/bin/python3
"""The benchmark suite behind scripts/bench.sh. In one run, each figure beside a baseline measured in
the same run:
- the cores (Google Benchmark, bench/core_bench.cpp): GA MPC step cold and warm, exact QP step, plant
  and guidance steps, and their floors (the GA's cost evaluations alone, an unconstrained solve);
- the DDS floor (bench/dds_pingpong.cpp): a ping-pong between two processes on the project's topics
  and profiles, over shared memory (the opt-in participant profile auv_participant_shm) and over UDP on
  127.0.0.1 (auv_participant, the default the nodes use); then, on the default, the same through the
  nodes' wake-up path, and a 3-hop chain shaped like the loop;
- the real processes (as scripts/run_mission.sh starts them, auv_plant with --timing): a 300-tick
  lockstep mission (loop latency, throughput), a longer one (CPU per tick, by difference), one without
  auv_recorder, and 120 periods at 2 Hz (jitter, deadline misses) beside the bare clock
  (bench/timer_probe.cpp) and a ping-pong paced at 2 Hz; start-up and peak RSS of each process;
- auv_sim on the same mission.
It prints one table (figure, value, baseline, ratio, target) and writes it to OUT/<date>.md and, as
JSON, to OUT/latest.json (raw data in OUT/<date>/). Speeds are reported, never asserted: the exit
code says only whether every measurement could be made.

Usage: system_bench.py --build-dir D --out DIR [--domain N] [--quick]
The DDS phases use domains N..N+8 (default 80..88), the project's host-local QoS profiles only.
"""
import argparse
import datetime
import json
import os
import platform
import re
import signal
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scripts", "lib"))
import variants  # noqa: E402
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
QOS_DEFAULT = os.path.join(ROOT, "config", "qos", "auv_qos.xml")
UDP_PROFILE = "auv_participant"  # the default: UDP on 127.0.0.1 (config/qos/auv_qos.xml)
SHM_PROFILE = "auv_participant_shm"  # opt-in: shared memory + UDP on 127.0.0.1
PERIOD_S = 0.5
FLOWN_TO_THE_END = (0, 3)  # exit codes: goal reached, or tick limit (the bench's missions are short)
DOMAINS = 9  # DDS domains used, from --domain on: one per phase
def ack_window():
    """auv::LockstepAckWindow::kWindow, read from common/include/auv/common/node.hpp (one source)."""
    with open(os.path.join(ROOT, "common", "include", "auv", "common", "node.hpp")) as f:
        found = re.search(r"kWindow\s*=\s*(\d+)", f.read())
    if not found:
        raise RuntimeError("kWindow not found in common/include/auv/common/node.hpp")
    return int(found.group(1))


ACK_WINDOW = ack_window()

# The figures scripts/bench.sh promises in latest.json.
KEYS = ["ga_step_us_p50", "ga_warm_step_us_p50", "qp_step_us_p50", "floor_shm_us_p99",
        "floor_udp_us_p99", "loop_us_p50", "loop_us_p99", "lockstep_ticks_per_s", "sim_ticks_per_s",
        "realtime_jitter_us_p99", "deadline_misses", "startup_s", "rss_mb_max"]


class BenchError(RuntimeError):
    pass


def log(text):
    print(f"bench: {text}", file=sys.stderr, flush=True)


def pct(values, q):
    """The q-quantile (nearest rank below, as the C++ side does) of a non-empty list."""
    s = sorted(values)
    return s[min(len(s) - 1, int(q * len(s)))]


# ---------------------------------------------------------------------------------------------
# Processes: started by us, stopped by PID, reaped with wait4 for their peak RSS (ru_maxrss).

class Proc:
    def __init__(self, name, argv, log_path, env):
        self.name = name
        self.log_path = log_path
        self.log = open(log_path, "w")
        self.popen = subprocess.Popen(argv, stdout=self.log, stderr=subprocess.STDOUT, env=env)
        self.pid = self.popen.pid
        self.rc = None
        self.maxrss_kib = None
        self.cpu_s = None        # user + system CPU time over the process's life
        self.switches = None     # voluntary + involuntary context switches

    def poll(self):
        """Reaps the process if it has ended; returns True when it has."""
        if self.rc is not None:
            return True
        pid, status, usage = os.wait4(self.pid, os.WNOHANG)
        if pid == 0:
            return False
        self.rc = os.waitstatus_to_exitcode(status)
        self.maxrss_kib = usage.ru_maxrss
        self.cpu_s = usage.ru_utime + usage.ru_stime
        self.switches = (usage.ru_nvcsw, usage.ru_nivcsw)
        self.popen.returncode = self.rc  # so that Popen does not try to reap it again
        self.log.close()
        return True

    def wait(self, timeout):
        deadline = time.monotonic() + timeout
        while not self.poll():
            if time.monotonic() >= deadline:
                return False
            time.sleep(0.01)
        return True

    def stop(self, timeout=10):
        """SIGTERM, a bounded wait, then SIGKILL: this process only, by its PID."""
        if self.poll():
            return
        os.kill(self.pid, signal.SIGTERM)
        if not self.wait(timeout):
            os.kill(self.pid, signal.SIGKILL)
            self.wait(5)

    def tail(self, n=8):
        try:
            with open(self.log_path) as f:
                return "".join(f.readlines()[-n:])
        except OSError:
            return ""


def node_env(domain):
    env = dict(os.environ)
    env["AUV_DOMAIN_ID"] = str(domain)
    env["AUV_PARENT_PID"] = str(os.getpid())  # every process stops if the bench dies
    # Only the project's host-local profiles: no profile file or participant profile from outside.
    env.pop("FASTRTPS_DEFAULT_PROFILES_FILE", None)
    env.pop("AUV_PARTICIPANT_PROFILE", None)
    return env


class Running:
    """The processes of one phase; on leaving, every one still alive is stopped."""

    def __init__(self):
        self.procs = []

    def start(self, *args, **kw):
        p = Proc(*args, **kw)
        self.procs.append(p)
        return p

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        for p in self.procs:
            try:
                p.stop()
            except ProcessLookupError:
                pass


def tx_packets_off_loopback():
    """TX packets of every non-loopback interface (the whole machine's, not only ours)."""
    total = 0
    for dev in os.listdir("/sys/class/net"):
        if dev == "lo":
            continue
        try:
            with open(f"/sys/class/net/{dev}/statistics/tx_packets") as f:
                total += int(f.read())
        except (OSError, ValueError):
            pass
    return total


# ---------------------------------------------------------------------------------------------
# Phases

def core_benchmarks(build, out, quick):
    exe = os.path.join(build, "bench", "auv_core_bench")
    path = os.path.join(out, "core_bench.json")
    min_time = "0.05" if quick else "1.0"
    log(f"cores: {os.path.basename(exe)} (Google Benchmark, min time {min_time} s per benchmark)")
    r = subprocess.run([exe, f"--benchmark_min_time={min_time}", "--benchmark_format=json",
                        f"--benchmark_out={path}", "--benchmark_out_format=json"],
                       capture_output=True, text=True, timeout=900)
    if r.returncode != 0:
        raise BenchError(f"auv_core_bench failed ({r.returncode}): {r.stderr[-2000:]}")
    with open(path) as f:
        data = json.load(f)
    res = {}
    for b in data["benchmarks"]:
        name = b["name"].split("/")[0]
        res[name] = b
    return res, data.get("context", {})


def start_pingpong(run, build, out, domain, label, participant="auv_participant", wakeup="listener", hops=2,
                   count=1000, warmup=100, period_ms=0):
    """Starts pong (and relay) and ping; returns ping and the others."""
    exe = os.path.join(build, "bench", "auv_bench_pingpong")
    env = node_env(domain)
    common = ["--qos", QOS_DEFAULT, "--participant-profile", participant, "--wakeup", wakeup, "--hops", str(hops)]
    others = [run.start("pong", [exe, "pong", *common], os.path.join(out, f"{label}_pong.log"), env)]
    if hops == 3:
        others.append(run.start("relay", [exe, "relay", *common], os.path.join(out, f"{label}_relay.log"), env))
    argv = [exe, "ping", *common, "--count", str(count), "--warmup", str(warmup),
            "--samples", os.path.join(out, f"{label}_rtt.csv")]
    if period_ms:
        argv += ["--period-ms", str(period_ms)]
    ping = run.start("ping", argv, os.path.join(out, f"{label}_ping.json"), env)
    return ping, others


def pingpong_result(label, ping, others, t_launch, timeout):
    if not ping.wait(timeout) or ping.rc != 0:
        raise BenchError(f"ping ({label}) failed: {ping.tail()}")
    for p in others:
        if not p.wait(10) or p.rc != 0:
            raise BenchError(f"{p.name} ({label}) did not stop cleanly: {p.tail()}")
    with open(ping.log_path) as f:
        line = [ln for ln in f if ln.startswith("{")][-1]
    r = json.loads(line)
    r["startup_s"] = (r["first_reply_mono_ns"] - t_launch) / 1e9
    r["rss_mb"] = max(p.maxrss_kib for p in [ping, *others]) * 1024 / 1e6
    return r


def floor(build, out, domain, label, **kw):
    log(f"floor ({label}): {kw.get('hops', 2)}-hop ping-pong, wake-up by {kw.get('wakeup', 'listener')}, "
        f"{kw['count']} round trips after {kw['warmup']}, domain {domain}")
    with Running() as run:
        t_launch = time.monotonic_ns()
        ping, others = start_pingpong(run, build, out, domain, label, **kw)
        return pingpong_result(label, ping, others, t_launch, 120)


def read_csv(path):
    with open(path) as f:
        rows = f.read().split("\n")
    head = rows[0].split(",")
    return [dict(zip(head, map(int, ln.split(",")))) for ln in rows[1:] if ln]


def mission_variant(directory, base, ticks, clock):
    """A copy of config/missions/<base>.yaml with another tick count and clock (paths made absolute)."""
    with open(os.path.join(ROOT, "config", "missions", base + ".yaml")) as f:
        text = f.read()
    try:
        text = variants.cut_short(text, ticks)  # the goal window and the bias cut to fit
    except ValueError as e:
        raise BenchError(f"cannot set ticks in {base}.yaml: {e}")
    text, n2 = re.subn(r"(?m)^(\s*clock:\s*)\w+", lambda m: m.group(1) + clock, text, count=1)
    if n2 != 1:
        raise BenchError(f"cannot set the clock in {base}.yaml")
    text = re.sub(r"\.\./(vehicles|models)/", os.path.join(ROOT, "config", r"\1") + "/", text)
    path = os.path.join(directory, f"{base}_{clock}_{ticks}.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def mission_run(build, out, domain, mission_file, clock, ticks, recorder=True, beside=None):
    """Flies a mission with the real processes started as scripts/run_mission.sh starts them,
    auv_plant with --timing. Returns the plant's per-tick times, start-up, peak RSS and CPU time.
    beside(run): starts the floors that run alongside (realtime: the bare clock, the paced
    ping-pong) and returns a function that collects their results."""
    bin_ = os.path.join(build, "services")
    env = node_env(domain)
    os.makedirs(out, exist_ok=True)
    timing = os.path.join(out, "plant_timing.csv")
    timeout = 120 + ticks / 100 if clock == "lockstep" else ticks * PERIOD_S + 60
    alone = [] if recorder else ["--without-recorder"]
    log(f"system ({clock}{'' if recorder else ', without auv_recorder'}): {ticks} ticks of "
        f"{os.path.basename(mission_file)}, domain {domain}")
    with Running() as run:
        t_launch = time.monotonic_ns()
        nodes = []
        if recorder:
            nodes.append(run.start("auv_recorder", [f"{bin_}/recorder/auv_recorder", mission_file, "--out", out],
                                   os.path.join(out, "auv_recorder.log"), env))
        nodes.append(run.start("auv_guidance", [f"{bin_}/guidance/auv_guidance", mission_file, *alone],
                               os.path.join(out, "auv_guidance.log"), env))
        nodes.append(run.start("auv_mpc", [f"{bin_}/mpc/auv_mpc", mission_file, *alone],
                               os.path.join(out, "auv_mpc.log"), env))
        plant = run.start("auv_plant", [f"{bin_}/plant/auv_plant", mission_file, "--clock", clock,
                                        "--timing", timing, *alone], os.path.join(out, "auv_plant.log"), env)
        nodes.append(plant)
        collect = beside(run) if beside else None
        # The plant writes its timing file after its last tick (atomically); the recorder ends at
        # the last tick. Bounded waits for both.
        deadline = time.monotonic() + timeout
        while not os.path.exists(timing) and time.monotonic() < deadline and not plant.poll():
            time.sleep(0.01)
        if not os.path.exists(timing):
            raise BenchError(f"{clock} mission: auv_plant wrote no {timing} within {timeout:.0f} s: {plant.tail()}")
        if recorder:
            rec = nodes[0]
            # flown to the end: its goal reached (0) or, for these short missions, its ticks run out (3)
            if not rec.wait(30) or rec.rc not in FLOWN_TO_THE_END:
                raise BenchError(f"auv_recorder did not finish cleanly ({rec.rc}): {rec.tail()}")
        extra = collect() if collect else None
        for p in nodes:
            p.stop()
            if p.rc != 0 and not (recorder and p is nodes[0] and p.rc in FLOWN_TO_THE_END):
                raise BenchError(f"{p.name} exited {p.rc}: {p.tail()}")
    rows = read_csv(timing)
    if len(rows) != ticks:
        raise BenchError(f"plant timing has {len(rows)} ticks, expected {ticks}")
    metrics = None
    if recorder:
        with open(os.path.join(out, "metrics.json")) as f:
            metrics = json.load(f)
    with open(plant.log_path) as f:
        m = re.search(r"(\d+) rudder deadline misses", f.read())
    return {
        "rows": rows,
        "startup_s": (rows[0]["state_pub_mono_ns"] - t_launch) / 1e9,
        "first_loop_s": (rows[0]["rudder_rx_mono_ns"] - t_launch) / 1e9 if rows[0]["rudder_rx_mono_ns"] else None,
        "rss_mb": {p.name: p.maxrss_kib * 1024 / 1e6 for p in nodes},
        "cpu_s": {p.name: p.cpu_s for p in nodes},
        "metrics": metrics,
        "dds_deadline_misses": int(m.group(1)) if m else None,
        "beside": extra,
    }


def heartbeat_period_us(qos_file, profile="state_writer"):
    """The heartbeat period of a writer profile of the QoS file [us]."""
    ns = {"d": "http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"}
    for w in ET.parse(qos_file).getroot().iter("{%s}data_writer" % ns["d"]):
        if w.get("profile_name") == profile:
            hb = w.find("d:times/d:heartbeatPeriod", ns)
            if hb is not None:
                sec, nsec = hb.find("d:sec", ns), hb.find("d:nanosec", ns)
                return (int(sec.text) if sec is not None else 0) * 1e6 + (int(nsec.text) if nsec is not None else 0) / 1e3
    return 3e6  # Fast DDS's default


def lockstep_figures(rows):
    """Loop latencies of ticks 1.. (tick 0 closes discovery), throughput after discovery, and the
    stalls of the acknowledgment window (every LockstepAckWindow::kWindow ticks)."""
    loop = loop_latencies_us(rows[1:])
    span_s = (rows[-1]["rudder_rx_mono_ns"] - rows[0]["rudder_rx_mono_ns"]) / 1e9
    rate = (len(rows) - 1) / span_s
    stalls = [(rows[k]["state_pub_mono_ns"] - rows[k - 1]["rudder_rx_mono_ns"]) / 1e3
              for k in range(ACK_WINDOW, len(rows), ACK_WINDOW)]
    between = [(rows[k]["state_pub_mono_ns"] - rows[k - 1]["rudder_rx_mono_ns"]) / 1e3
               for k in range(1, len(rows)) if k % ACK_WINDOW]
    rate_no_stalls = (len(rows) - 1) / (span_s - sum(stalls) / 1e6 + len(stalls) * pct(between, 0.5) / 1e6)
    return {"loop": loop, "rate": rate, "stalls_us": stalls, "rate_without_stalls": rate_no_stalls,
            "first_loop_us": (rows[0]["rudder_rx_mono_ns"] - rows[0]["state_pub_mono_ns"]) / 1e3}


def loop_latencies_us(rows):
    return [(r["rudder_rx_mono_ns"] - r["state_pub_mono_ns"]) / 1e3 for r in rows if r["rudder_rx_mono_ns"]]


def period_jitter_us(stamps_ns, period_ns):
    return [abs((b - a) - period_ns) / 1e3 for a, b in zip(stamps_ns, stamps_ns[1:])]


def sim_runs(build, out, mission, runs):
    exe = os.path.join(build, "services", "sim", "auv_sim")
    rates = []
    log(f"auv_sim: {runs} runs of {mission}")
    for i in range(runs):
        r = subprocess.run([exe, mission, "--out", os.path.join(out, f"sim{i}")], capture_output=True,
                           text=True, timeout=300)
        m = re.search(r"(\d+) ticks in ([0-9.]+) s \(([0-9.]+) ticks/s\)", r.stderr)
        if r.returncode not in FLOWN_TO_THE_END or not m:
            raise BenchError(f"auv_sim failed ({r.returncode}): {r.stderr[-1000:]}")
        rates.append(int(m.group(1)) / float(m.group(2)))
    return statistics.median(rates), rates


# ---------------------------------------------------------------------------------------------
# The machine

def machine():
    def first(path, key):
        try:
            with open(path) as f:
                for ln in f:
                    if ln.startswith(key):
                        return ln.split(":", 1)[1].strip()
        except OSError:
            pass
        return "?"

    def pkg(name):
        r = subprocess.run(["dpkg-query", "-W", "-f=${Version}", name], capture_output=True, text=True)
        return r.stdout.strip() or "?"

    cc = subprocess.run(["c++", "--version"], capture_output=True, text=True).stdout.split("\n")[0]
    return {
        "cpu": first("/proc/cpuinfo", "model name"),
        "cores": os.cpu_count(),
        "memory": first("/proc/meminfo", "MemTotal"),
        "kernel": platform.release(),
        "os": _os_release(),
        "compiler": cc,
        "fastdds": pkg("libfastrtps-dev"),
        "benchmark": pkg("libbenchmark-dev"),
        "load_avg_at_start": os.getloadavg(),
    }


def _os_release():
    try:
        with open("/etc/os-release") as f:
            for ln in f:
                if ln.startswith("PRETTY_NAME="):
                    return ln.split("=", 1)[1].strip().strip('"')
    except OSError:
        pass
    return "?"


# ---------------------------------------------------------------------------------------------
# The table

def fmt(v):
    if v is None:
        return "n/a"
    if isinstance(v, int) or (isinstance(v, float) and v.is_integer() and abs(v) >= 1000):
        return f"{int(v)}"
    a = abs(v)
    if a >= 100:
        return f"{v:.0f}"
    if a >= 10:
        return f"{v:.1f}"
    if a >= 1:
        return f"{v:.2f}"
    return f"{v:.3g}"


def ratio(a, b):
    return a / b if b else None


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build-dir", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--domain", type=int, default=80)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--command", default="scripts/bench.sh", help="the command line, for the report")
    a = ap.parse_args(argv)
    if not 0 <= a.domain <= 232 - DOMAINS + 1:
        raise SystemExit(f"bench: --domain expects 0..{232 - DOMAINS + 1} ({DOMAINS} domains from it are used)")
    build = os.path.abspath(a.build_dir)
    for exe in ["bench/auv_core_bench", "bench/auv_bench_pingpong", "bench/auv_bench_timer_probe",
                "services/sim/auv_sim", "services/plant/auv_plant", "services/mpc/auv_mpc",
                "services/guidance/auv_guidance", "services/recorder/auv_recorder"]:
        if not os.access(os.path.join(build, exe), os.X_OK):
            raise SystemExit(f"bench: {os.path.join(build, exe)} is missing (build first, or drop --no-build)")
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    stamp = datetime.datetime.now().strftime("%Y-%m-%d-%H%M%S")
    work = os.path.join(out, stamp)
    os.makedirs(work, exist_ok=True)
    quick = a.quick
    rt_ticks = 21 if quick else 121          # periods at 2 Hz: 20 (quick), 120 (full)
    lock_ticks = 300                        # the paper's 300-sample mission
    long_ticks = 900 if quick else 2300     # + the same mission, longer: CPU per tick by difference
    n_floor, n_warm = (300, 50) if quick else (5000, 200)
    mach = machine()
    d = a.domain
    log(f"{'quick' if quick else 'full'} run on {mach['cores']} x {mach['cpu']}; DDS domains {d}..{d + DOMAINS - 1}; "
        f"raw data in {work}")

    cores, gb_context = core_benchmarks(build, work, quick)
    tx0 = tx_packets_off_loopback()
    shm = floor(build, work, d, "floor_shm", participant=SHM_PROFILE, count=n_floor, warmup=n_warm)
    udp = floor(build, work, d + 1, "floor_udp", participant=UDP_PROFILE, count=n_floor, warmup=n_warm)
    shm_sig = floor(build, work, d + 2, "floor_signal", wakeup="signal", count=n_floor, warmup=n_warm)
    chain = floor(build, work, d + 3, "chain3_signal", wakeup="signal", hops=3, count=n_floor, warmup=n_warm)
    paper = os.path.join(ROOT, "config", "missions", "cable_tracking_paper.yaml")
    # The 300-tick mission three times (once in --quick), one after the other on one domain: the
    # throughput is the median run's, the latencies are pooled.
    locks = [mission_run(build, os.path.join(work, f"lockstep{i}"), d + 4, paper, "lockstep", lock_ticks)
             for i in range(1 if quick else 3)]
    long_mission = mission_variant(work, "cable_tracking_paper", long_ticks, "lockstep")
    lock_long = mission_run(build, os.path.join(work, "lockstep_long"), d + 5, long_mission, "lockstep", long_ticks)
    lock_alone = mission_run(build, os.path.join(work, "lockstep_without_recorder"), d + 6, paper, "lockstep",
                             lock_ticks, recorder=False)

    def beside_realtime(run):
        # The floors of a 2 Hz loop, in the same minute: the bare clock, and a ping-pong paced at
        # 2 Hz (its processes idle between round trips, as the nodes are).
        rt_dir = os.path.join(work, "realtime")
        probe = run.start("timer_probe", [os.path.join(build, "bench", "auv_bench_timer_probe"),
                                          "--out", os.path.join(rt_dir, "timer_probe.csv"),
                                          "--ticks", str(rt_ticks), "--offset-ms", "125"],
                          os.path.join(rt_dir, "timer_probe.log"), node_env(d + 8))
        t_launch = time.monotonic_ns()
        ping, others = start_pingpong(run, build, rt_dir, d + 8, "floor_paced", count=rt_ticks - 1, warmup=1,
                                      period_ms=int(PERIOD_S * 1000))

        def collect():
            if not probe.wait(60) or probe.rc != 0:
                raise BenchError(f"the timer probe failed: {probe.tail()}")
            paced = pingpong_result("floor_paced", ping, others, t_launch, 60)
            return {"probe": read_csv(os.path.join(rt_dir, "timer_probe.csv")), "paced": paced}
        return collect

    rt_mission = mission_variant(work, "cable_tracking_paper", rt_ticks, "realtime")
    rt = mission_run(build, os.path.join(work, "realtime"), d + 7, rt_mission, "realtime", rt_ticks,
                     beside=beside_realtime)
    tx1 = tx_packets_off_loopback()
    sim_rate, sim_rates = sim_runs(build, work, paper, 3 if quick else 7)

    def c(name, counter="p50_us"):
        return cores[name][counter]

    per_run = [lockstep_figures(r["rows"]) for r in locks]
    ls = {"loop": [x for f in per_run for x in f["loop"]],
          "rate": statistics.median(f["rate"] for f in per_run),
          "rate_without_stalls": statistics.median(f["rate_without_stalls"] for f in per_run),
          "stalls_us": [x for f in per_run for x in f["stalls_us"]],
          "first_loop_us": max(f["first_loop_us"] for f in per_run)}
    ls_alone, ls_long = lockstep_figures(lock_alone["rows"]), lockstep_figures(lock_long["rows"])
    loop = ls["loop"]
    loop_rt = loop_latencies_us(rt["rows"][1:])
    jit = period_jitter_us([r["state_pub_mono_ns"] for r in rt["rows"]], int(PERIOD_S * 1e9))
    jit_probe = period_jitter_us([r["woke_mono_ns"] for r in rt["beside"]["probe"]], int(PERIOD_S * 1e9))
    paced = rt["beside"]["paced"]
    misses = sum(1 for r in rt["rows"] if r["rudder_rx_mono_ns"] == 0 or
                 r["rudder_rx_mono_ns"] - r["state_pub_mono_ns"] > PERIOD_S * 1e9)
    rss = {}
    for run in (*locks, lock_long, lock_alone, rt):
        for k, v in run["rss_mb"].items():
            rss[k] = max(rss.get(k, 0), v)
    startup_runs = [r["startup_s"] for r in (*locks, lock_long, rt)]
    startup = max(startup_runs)
    # CPU per tick of each process: the long run minus the 300-tick one, over the extra ticks
    # (start-up, discovery and shutdown cancel out).
    cpu_tick = {k: (lock_long["cpu_s"][k] - statistics.mean(r["cpu_s"][k] for r in locks)) / (long_ticks - lock_ticks) * 1e6
                for k in lock_long["cpu_s"]}
    cpu_total = sum(cpu_tick.values())

    ga, ga_warm, qp = c("BM_MpcStepGa"), c("BM_MpcStepGaWarm"), c("BM_MpcStepQp")
    guid, plant_step = c("BM_GuidanceStep"), c("BM_PlantStep")
    compute = plant_step + guid + ga
    loop_p50, loop_p99 = pct(loop, 0.5), pct(loop, 0.99)
    base = udp  # the default profile: what the nodes and the loop run on
    ideal_p50 = 1.5 * base["p50_us"] + guid + ga

    figures = []

    def fig(label, key, value, base_label, base, target=None, met=None):
        figures.append({"figure": label, "key": key, "value": value, "baseline": base,
                        "baseline_label": base_label, "ratio": ratio(value, base) if base is not None else None,
                        "target": target, "met": met})

    # The cores
    fig("GA MPC step p50 [us] (problem + exact QP yardstick + GA, Table 1)", "ga_step_us_p50", ga,
        f"its {int(cores['BM_GaCostEvaluations']['evaluations'])} cost evaluations alone", c("BM_GaCostEvaluations"),
        "<= 50 us (issue 12)", ga <= 50)
    fig("GA MPC step p99 [us]", "ga_step_us_p99", c("BM_MpcStepGa", "p99_us"), "GA MPC step p50", ga)
    fig("GA MPC step with warm start p50 [us]", "ga_warm_step_us_p50", ga_warm, "GA MPC step, cold", ga)
    fig("exact QP MPC step p50 [us]", "qp_step_us_p50", qp, "unconstrained solve of the same quadratic",
        c("BM_QpUnconstrained"), "<= 5 us", qp <= 5)
    fig("plant step p50 [us] (one period: 10 RK4 steps)", "plant_step_us_p50", plant_step, "GA MPC step", ga)
    fig("guidance step p50 [us]", "guidance_step_us_p50", guid, "GA MPC step", ga)
    # The floor
    fig("DDS floor, shared memory: round trip p50 [us]", "floor_shm_us_p50", shm["p50_us"], "floor SHM p99", shm["p99_us"])
    fig("DDS floor, shared memory: round trip p99 [us]", "floor_shm_us_p99", shm["p99_us"], "floor SHM p50", shm["p50_us"])
    fig("DDS floor, UDP loopback: round trip p50 [us]", "floor_udp_us_p50", udp["p50_us"], "floor SHM p50", shm["p50_us"])
    fig("DDS floor, UDP loopback: round trip p99 [us]", "floor_udp_us_p99", udp["p99_us"], "floor SHM p99", shm["p99_us"])
    fig("round trip through the nodes' wake-up path (Signal), SHM, p50 [us]", "floor_signal_us_p50",
        shm_sig["p50_us"], "floor UDP (default) p50", base["p50_us"])
    fig("3-hop chain (the loop's hops, no fan-out, no computation), Signal, UDP (default), p50 [us]",
        "chain3_us_p50", chain["p50_us"], "floor UDP (default) p50", base["p50_us"])
    # The loop
    fig(f"loop p50 [us] (state published -> rudder at the plant, lockstep, {len(loop)} ticks)", "loop_us_p50", loop_p50,
        "floor UDP (default) p50", base["p50_us"])
    fig("loop p99 [us] (lockstep)", "loop_us_p99", loop_p99, "floor UDP (default) p99", base["p99_us"],
        "<= 2000 us and <= 3 x floor p99", loop_p99 <= 2000 and loop_p99 <= 3 * base["p99_us"])
    fig("loop p50 [us] against the ideal: 1.5 floor p50 + guidance + GA MPC step", "loop_vs_ideal_us_p50",
        loop_p50, "ideal", ideal_p50)
    fig("loop p50 [us] against the 3-hop chain + guidance + GA MPC step", "loop_vs_chain_us_p50", loop_p50,
        "3-hop chain + computations", chain["p50_us"] + guid + ga)
    fig("loop p50 [us] without auv_recorder (lockstep)", "loop_without_recorder_us_p50", pct(ls_alone["loop"], 0.5),
        "loop p50 with it", loop_p50)
    fig("loop p50 [us], realtime (processes idle between ticks)", "loop_realtime_us_p50", pct(loop_rt, 0.5),
        "floor UDP (default) paced at 2 Hz, p50", paced["p50_us"])
    fig("loop p99 [us], realtime", "loop_realtime_us_p99", pct(loop_rt, 0.99), "floor UDP (default) paced at 2 Hz, p99",
        paced["p99_us"])
    fig("first loop [us] (tick 0: discovery still settling), lockstep", "first_loop_us", ls["first_loop_us"],
        "loop p50", loop_p50)
    # Throughput
    fig(f"lockstep ticks/s ({lock_ticks}-tick mission after discovery, ticks 1..{lock_ticks - 1}; median of {len(locks)})",
        "lockstep_ticks_per_s", ls["rate"], "auv_sim ticks/s", sim_rate, ">= 2000", ls["rate"] >= 2000)
    fig(f"lockstep ticks/s without the acknowledgment-window stalls (every {ACK_WINDOW} ticks)", "lockstep_no_stall_ticks_per_s", ls["rate_without_stalls"],
        "lockstep ticks/s", ls["rate"])
    fig(f"acknowledgment-window stall p50 [us] ({len(ls['stalls_us']) + len(ls_long['stalls_us'])} stalls)",
        "ack_stall_us_p50", pct(ls["stalls_us"] + ls_long["stalls_us"], 0.5),
        "state writer's heartbeat period (config/qos)", heartbeat_period_us(QOS_DEFAULT))
    fig(f"auv_sim ticks/s (same mission, median of {len(sim_rates)}, log files included)", "sim_ticks_per_s",
        sim_rate, "the cores alone: 1 / (plant + guidance + GA MPC step p50)", 1e6 / compute)
    fig("CPU per lockstep tick, all 4 processes [us]", "cpu_per_tick_us", cpu_total,
        "computation per tick (plant + guidance + GA MPC step)", compute)
    for name in ("auv_plant", "auv_guidance", "auv_mpc", "auv_recorder"):
        fig(f"CPU per lockstep tick, {name} [us]", f"cpu_per_tick_{name[4:]}_us", cpu_tick[name],
            "CPU per tick, all", cpu_total)
    fig(f"lockstep ticks/s, {long_ticks}-tick mission", "lockstep_long_ticks_per_s", ls_long["rate"],
        f"{lock_ticks}-tick mission", ls["rate"])
    # Realtime
    fig(f"realtime tick-period jitter p50 [us] ({len(jit)} periods at 2 Hz)", "realtime_jitter_us_p50",
        pct(jit, 0.5), "bare clock p50", pct(jit_probe, 0.5))
    fig("realtime tick-period jitter p99 [us]", "realtime_jitter_us_p99", pct(jit, 0.99), "bare clock p99",
        pct(jit_probe, 0.99), "<= 1000 us", pct(jit, 0.99) <= 1000)
    fig("realtime tick-period jitter max [us]", "realtime_jitter_us_max", max(jit), "bare clock max", max(jit_probe))
    fig("deadline misses (realtime: no rudder within the period)", "deadline_misses", misses, "ticks",
        len(rt["rows"]), "0", misses == 0)
    # Start-up and memory
    fig("start-up [s] (launch of the 4 processes -> first tick)", "startup_s", startup,
        "floor: launch of 2 -> first round trip", base["startup_s"], "<= 2 s", startup <= 2)
    fig("launch -> first loop closed (rudder(0) at the plant, lockstep) [s]", "first_loop_closed_s",
        max(r["first_loop_s"] for r in (*locks, lock_long)), "start-up", startup)
    fig("peak RSS, largest process [MB]", "rss_mb_max", max(rss.values()), "floor ping-pong process",
        base["rss_mb"], "<= 50 MB", max(rss.values()) <= 50)
    for name in ("auv_plant", "auv_guidance", "auv_mpc", "auv_recorder"):
        fig(f"peak RSS {name} [MB]", f"rss_mb_{name[4:]}", rss[name], "floor ping-pong process", base["rss_mb"])

    values = {f["key"]: f["value"] for f in figures}
    result = {k: values[k] for k in KEYS}
    result.update({
        "figures": figures,
        "quick": quick,
        "date": stamp,
        "command": a.command,
        "machine": mach,
        "notes": {
            "ideal_loop_ratio_p50": ratio(ideal_p50, base["p50_us"]),
            "loop_samples": len(loop),
            "floor_round_trips": base["count"],
            "floor_shm_lo_tx_packets": shm["lo_tx_packets"],
            "floor_udp_lo_tx_packets": udp["lo_tx_packets"],
            "off_loopback_tx_packets_during_dds": tx1 - tx0,
            "ga_cost_ratio_p50_cold": cores["BM_GaQuality"].get("cold_cost_ratio_p50"),
            "ga_cost_ratio_p50_warm": cores["BM_GaQuality"].get("warm_cost_ratio_p50"),
            "clock_read_ns": cores["BM_ClockRead"]["real_time"],
            "lockstep_failsafe_ticks": sum(r["metrics"].get("failsafe_ticks", 0) for r in (*locks, lock_long)),
            "realtime_failsafe_ticks": rt["metrics"].get("failsafe_ticks"),
            "realtime_dds_rudder_deadline_misses": rt["dds_deadline_misses"],
            "ack_stalls_us": ls["stalls_us"] + ls_long["stalls_us"],
            "sim_ticks_per_s_runs": sim_rates,
            "startup_s_runs": startup_runs,
            "lockstep_ticks_per_s_runs": [f["rate"] for f in per_run],
            "floor_udp_startup_s": udp["startup_s"],
            "load_avg_at_end": os.getloadavg(),
            "google_benchmark_context": gb_context,
        },
    })
    for k in KEYS:
        if not isinstance(result[k], (int, float)):
            raise BenchError(f"{k} is not a number: {result[k]!r}")

    md = render(result, work)
    print(md)
    with open(os.path.join(out, stamp + ".md"), "w") as f:
        f.write(md)
    with open(os.path.join(out, "latest.json"), "w") as f:
        json.dump(result, f, indent=2)
    log(f"written {os.path.join(out, stamp + '.md')} and {os.path.join(out, 'latest.json')}")
    return 0


def shown_path(path):
    """A path as the report shows it: relative to the repository when inside it."""
    rel = os.path.relpath(path, ROOT)
    return path if rel.startswith("..") else rel


def render(r, work):
    m = r["machine"]
    n = r["notes"]
    lines = [f"### Benchmarks ({'quick' if r['quick'] else 'full'} run, {r['date']})", "",
             f"`{r['command']}` on {m['cores']} x {m['cpu']}, {m['memory']}, {m['os']}, kernel {m['kernel']}, "
             f"{m['compiler']}, Fast DDS {m['fastdds']}, Google Benchmark {m['benchmark']}; "
             f"load average at start {', '.join(f'{x:.2f}' for x in m['load_avg_at_start'])}, "
             f"at the end {', '.join(f'{x:.2f}' for x in n['load_avg_at_end'])}.", "",
             "| figure | value | baseline (same run) | ratio | target |",
             "|---|---|---|---|---|"]
    for f in r["figures"]:
        target = "" if f["target"] is None else f"{f['target']}: {'met' if f['met'] else '**missed**'}"
        lines.append(f"| {f['figure']} (`{f['key']}`) | {fmt(f['value'])} | {f['baseline_label']}: "
                     f"{fmt(f['baseline'])} | {fmt(f['ratio'])} | {target} |")
    lines += ["",
              f"- Ideal loop: three hops are 1.5 floor round trips, plus the guidance and MPC computations: "
              f"ideal ratio to the floor p50 = {n['ideal_loop_ratio_p50']:.2f} "
              f"(1.5 without computation).",
              f"- Loop figures: {n['loop_samples']} lockstep ticks; floor: {n['floor_round_trips']} round trips "
              f"per transport (loopback packets sent meanwhile: SHM {n['floor_shm_lo_tx_packets']}, "
              f"UDP {n['floor_udp_lo_tx_packets']}).",
              f"- GA answer quality (not a speed): cost / exact optimum p50 {n['ga_cost_ratio_p50_cold']:.3f} cold, "
              f"{n['ga_cost_ratio_p50_warm']:.3f} with warm start. One clock read (the per-step timer) "
              f"costs {n['clock_read_ns']:.0f} ns.",
              f"- Failsafe ticks: lockstep {n['lockstep_failsafe_ticks']}, realtime {n['realtime_failsafe_ticks']}; "
              f"DDS rudder deadline misses (realtime) {n['realtime_dds_rudder_deadline_misses']}.",
              f"- Packets sent on non-loopback interfaces during the DDS phases (whole machine): "
              f"{n['off_loopback_tx_packets_during_dds']}.",
              f"- Raw data: {shown_path(work)}.", ""]
    return "\n".join(lines)


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except BenchError as e:
        log(f"failed: {e}")
        sys.exit(1)
