"""Shared helpers of the integration tests: launch the real processes through the mission launcher,
read what the recorder wrote, and wait on conditions with bounded timeouts."""
import csv
import json
import os
import re
import signal
import sys
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LAUNCHER = os.path.join(ROOT, "scripts", "run_mission.sh")
sys.path.insert(0, os.path.join(ROOT, "scripts", "lib"))
import variants  # noqa: E402


# Exit codes of the launcher, auv_sim and auv_recorder for how a mission ended.
EXIT_GOAL_REACHED, EXIT_TICK_LIMIT, EXIT_ABORTED, EXIT_REFUSED = 0, 3, 4, 5


def assert_flown_to_its_tick_limit(test, metrics, ticks):
    """A mission too short to reach its goal (a 300-tick cable run): every tick flown, and the
    outcome says the ticks ran out, not success."""
    test.assertEqual(metrics["ticks"], ticks)
    test.assertEqual(metrics["outcome"], "tick_limit", metrics.get("reason"))
    test.assertIs(metrics["completed"], False)


class Context:
    """Set from the command line by each test script: the build tree and a DDS domain of its own."""
    build_dir = os.path.join(ROOT, "build")
    domain = 0


def launcher_command(mission, out, *extra):
    return [LAUNCHER, mission, "--no-build", "--build-dir", Context.build_dir, "--no-plots",
            "--domain", str(Context.domain), "--out", out, *extra]


def run_mission(mission, out, *extra, timeout=300):
    """Flies a mission to its end; returns the CompletedProcess (stdout and stderr captured)."""
    return subprocess.run(launcher_command(mission, out, *extra), capture_output=True, text=True,
                          timeout=timeout)


def binary(name):
    folder = {"auv_sim": "sim", "auv_plant": "plant", "auv_mpc": "mpc",
              "auv_guidance": "guidance", "auv_recorder": "recorder", "auv_bridge": "bridge",
              "auv_vehicle_emulator": "vehicle_emulator"}[name]
    return os.path.join(Context.build_dir, "services", folder, name)


def read_log(out):
    with open(os.path.join(out, "log.csv"), newline="") as f:
        return list(csv.DictReader(f))


def read_events(out):
    """events.csv of a flight: what the processes said on auv/event, a dict per row."""
    with open(os.path.join(out, "events.csv"), newline="") as f:
        return list(csv.DictReader(f))


def read_metrics(out):
    with open(os.path.join(out, "metrics.json")) as f:
        return json.load(f)


def read_timing(out):
    with open(os.path.join(out, "timing.csv"), newline="") as f:
        return list(csv.DictReader(f))


def mission_variant(directory, base, replacements, name=None, ticks=None):
    """Writes a copy of config/missions/<base>.yaml into directory with text replacements
    (a list of (old, new)); the relative vehicle/model references are made absolute. ticks: flown
    for that many samples (scripts/lib/variants.py cut_short: the goal window and the bias cut to
    fit, as the loader requires)."""
    with open(os.path.join(ROOT, "config", "missions", base + ".yaml")) as f:
        text = f.read()
    if ticks is not None:
        text = variants.cut_short(text, ticks)
    for old, new in replacements:
        if old not in text:
            raise AssertionError(f"test setup: {old!r} not in {base}.yaml")
        text = text.replace(old, new, 1)
    text = re.sub(r"\.\./(vehicles|models)/", os.path.join(ROOT, "config", r"\1") + "/", text)
    path = os.path.join(directory, (name or base) + ".yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def wait_for(condition, timeout, interval=0.05, what="condition"):
    """Polls condition() until it is true or the timeout expires; returns its last value."""
    deadline = time.monotonic() + timeout
    while True:
        value = condition()
        if value or time.monotonic() >= deadline:
            return value
        time.sleep(interval)


def children_of(pid):
    """PIDs whose parent is pid (read from /proc: no name matching)."""
    kids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            if int(fields[1]) == pid:
                kids.append(int(entry))
        except (OSError, IndexError, ValueError):
            continue
    return kids


def alive(pid):
    """True while pid exists and is not a zombie."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            state = f.read().rsplit(")", 1)[1].split()[0]
        return state != "Z"
    except OSError:
        return False


def assert_log_equals_auv_sim(test, mission, out, directory, expected_rc):
    """auv_sim flies the same mission into directory/sim: its exit code is expected_rc and the
    distributed flight's log.csv (in out) is byte for byte its log.csv."""
    sim_out = os.path.join(directory, "sim")
    os.makedirs(sim_out)
    sim = subprocess.run([binary("auv_sim"), mission, "--out", sim_out, "--quiet"], timeout=60)
    test.assertEqual(sim.returncode, expected_rc)
    with open(os.path.join(out, "log.csv"), "rb") as a, open(os.path.join(sim_out, "log.csv"), "rb") as b:
        test.assertEqual(a.read(), b.read())


def stop_processes(procs, timeout=15):
    """Stops what a test started, by PID: SIGTERM (after SIGCONT: a paused process must hear it),
    then SIGKILL for any still alive after timeout."""
    for p in procs:
        if p.poll() is None:
            p.send_signal(signal.SIGCONT)
            p.terminate()
    for p in procs:
        try:
            p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait(timeout=10)


def tail(path, lines):
    """The last lines of a process's log, for a failure message ("" if it has none)."""
    try:
        with open(path, errors="replace") as f:
            return "".join(f.readlines()[-lines:])
    except OSError as e:
        return f"(no log: {e})\n"


def rows_in(path):
    try:
        with open(path) as f:
            return max(0, sum(1 for _ in f) - 1)
    except OSError:
        return 0


def parse_args(argv):
    """--build-dir DIR --domain N, then the unittest arguments."""
    rest = []
    i = 1
    while i < len(argv):
        if argv[i] == "--build-dir":
            Context.build_dir = argv[i + 1]
            i += 2
        elif argv[i] == "--domain":
            Context.domain = int(argv[i + 1])
            i += 2
        else:
            rest.append(argv[i])
            i += 1
    return [argv[0]] + rest


def temp_dir(prefix):
    return tempfile.mkdtemp(prefix=prefix)


class Flight:
    """The processes of one mission started directly (no launcher), so a test can kill, restart or
    pause any of them. Each process's output goes to DIR/<name>-<n>.log; every process dies with
    the test (AUV_PARENT_PID: the nodes set PR_SET_PDEATHSIG)."""

    def __init__(self, directory, mission, domain=None, extra_env=None):
        self.dir = directory
        self.mission = mission
        self.out = os.path.join(directory, "out")
        self.env = dict(os.environ, AUV_DOMAIN_ID=str(Context.domain if domain is None else domain),
                        AUV_PARENT_PID=str(os.getpid()), **(extra_env or {}))
        self.procs = []  # (name, Popen, log path)

    def start(self, name, *extra):
        log = os.path.join(self.dir, f"{name}-{len(self.procs)}.log")
        args = [binary(name), self.mission, *extra]
        if name == "auv_recorder" and "--out" not in extra:
            args += ["--out", self.out]
        with open(log, "w") as f:
            p = subprocess.Popen(args, env=self.env, stdout=f, stderr=subprocess.STDOUT)
        self.procs.append((name, p, log))
        return p

    def start_all(self, *extra):
        """Recorder, guidance, MPC and plant, as the launcher starts them."""
        return {n: self.start(n, *extra) for n in ("auv_recorder", "auv_guidance", "auv_mpc", "auv_plant")}

    def rows(self):
        return rows_in(os.path.join(self.out, "log.csv"))

    def output(self, proc):
        for _, p, log in self.procs:
            if p is proc:
                with open(log) as f:
                    return f.read()
        return ""

    def stop_all(self, timeout=10):
        stop_processes([p for _, p, _ in self.procs], timeout)


EXIT_SKIPPED = 77  # ctest's SKIP_RETURN_CODE of the tests that need what a machine may not have


def main(argv):
    """unittest.main, but a run in which everything was skipped exits 77, so that ctest shows the
    test as skipped (with the reason in its output), not as passed."""
    import unittest
    program = unittest.main(argv=parse_args(argv), exit=False)
    result = program.result
    if result.skipped and len(result.skipped) >= result.testsRun and not (result.failures or result.errors):
        for _, why in result.skipped:
            print(f"skipped: {why}", file=sys.stderr)
        sys.exit(EXIT_SKIPPED)
    sys.exit(0 if result.wasSuccessful() else 1)
