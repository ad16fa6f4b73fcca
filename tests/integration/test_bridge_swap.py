#!/usr/bin/env python3
"""The hardware-in-the-loop swap: a mission flown through auv_bridge + auv_vehicle_emulator (over UDP,
and over a socat pseudo-terminal pair) gives the same log.csv as the same mission flown with
auv_plant. Tolerance zero: every field of every row is compared as text (the recorder writes
doubles with %.17g and the link carries them with %.17g, so they round-trip exactly); the only
difference allowed is the STATUS_HARDWARE bit (8) that the bridge sets in every state, by design.
Also: malformed lines injected into the serial link are counted by class and change nothing, and a
link gone silent (emulator paused) is reported as link lost, flags the state of the tick in hand
(STATUS_FAILSAFE_RUDDER | STATUS_LINK_LOST, seen in log.csv), and the mission recovers.

Runs the real processes itself on a DDS domain of its own, waits on conditions with bounded
timeouts, and stops only the processes it started, by PID.
    /usr/bin/python3 tests/integration/test_bridge_swap.py --build-dir DIR [--domain N] [unittest args]
"""
import csv
import ctypes
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MISSION = "cable_tracking_paper"  # 300 ticks: the paper's run
STATUS_FAILSAFE_RUDDER, STATUS_HARDWARE, STATUS_LINK_LOST = 1, 8, 16  # idl/auv_msgs.idl
RUN_TIMEOUT_S = 180
EXIT_TICK_LIMIT = 3  # auv_recorder: every tick flown, the goal not reached (the paper's run ends short)


class Context:
    build_dir = os.path.join(ROOT, "build")
    domain = 100 + os.getpid() % 100


def binary(name):
    folder = {"auv_plant": "plant", "auv_mpc": "mpc", "auv_guidance": "guidance",
              "auv_recorder": "recorder", "auv_bridge": "bridge",
              "auv_vehicle_emulator": "vehicle_emulator"}[name]
    return os.path.join(Context.build_dir, "services", folder, name)


def _die_with_parent():
    # Children get SIGTERM if this test process dies, even by SIGKILL: no orphans.
    ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG


def wait_for(condition, timeout, interval=0.05):
    deadline = time.monotonic() + timeout
    while True:
        value = condition()
        if value or time.monotonic() >= deadline:
            return value
        time.sleep(interval)


def free_udp_port():
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def rows_in(path):
    try:
        with open(path) as f:
            return max(0, sum(1 for _ in f) - 1)
    except OSError:
        return 0


class Run:
    """The processes of one mission run. Stops only what it started, by PID."""

    def __init__(self, out):
        self.out = out
        os.makedirs(out, exist_ok=True)
        self.procs = []  # (name, Popen)
        self.env = dict(os.environ, AUV_DOMAIN_ID=str(Context.domain), AUV_PARENT_PID=str(os.getpid()))
        self.env.pop("FASTRTPS_DEFAULT_PROFILES_FILE", None)  # the repository's loopback-only profile

    def start(self, name, args):
        log = open(os.path.join(self.out, name + ".err"), "w")
        p = subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                             env=self.env, preexec_fn=_die_with_parent)
        log.close()
        self.procs.append((name, p))
        return p

    def output(self, name):
        with open(os.path.join(self.out, name + ".err")) as f:
            return f.read()

    def stop(self, timeout=15):
        """SIGTERM to every process still running, then their exit codes {name: code}."""
        for _, p in self.procs:
            if p.poll() is None:
                p.send_signal(signal.SIGCONT)  # a paused one must be able to hear the SIGTERM
                p.terminate()
        codes = {}
        for name, p in self.procs:
            try:
                codes[name] = p.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                p.kill()
                codes[name] = "killed after %d s" % timeout
                p.wait()
        return codes


def start_dds_nodes(run):
    run.start("auv_recorder", [binary("auv_recorder"), MISSION, "--out", run.out])
    run.start("auv_guidance", [binary("auv_guidance"), MISSION])
    run.start("auv_mpc", [binary("auv_mpc"), MISSION])


def finish(run, during=None):
    """Waits (bounded) for the recorder to end the mission, then stops the rest. Returns the exit
    codes and raises AssertionError, with the processes' last output, unless all are 0."""
    recorder = run.procs[0][1]
    try:
        if during:
            during()
        recorder.wait(timeout=RUN_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        pass
    finally:
        codes = run.stop()
    if codes != {name: (EXIT_TICK_LIMIT if name == "auv_recorder" else 0) for name, _ in run.procs}:
        raise AssertionError("exit codes %s; outputs:\n%s" % (
            codes, "\n".join("-- %s\n%s" % (n, run.output(n)[-1500:]) for n, _ in run.procs)))
    return codes


def read_log(out):
    with open(os.path.join(out, "log.csv"), newline="") as f:
        return list(csv.reader(f))


def write_udp_link(directory):
    path = os.path.join(directory, "udp.yaml")
    with open(os.path.join(ROOT, "config", "bridge", "udp.yaml")) as f:
        text = f.read()
    text = text.replace("port: 10110", "port: %d" % free_udp_port(), 1)
    text = text.replace("port: 10111", "port: %d" % free_udp_port(), 1)
    with open(path, "w") as f:
        f.write(text)
    return path


class BridgeSwap(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        for name in ("auv_plant", "auv_bridge", "auv_vehicle_emulator", "auv_mpc", "auv_guidance", "auv_recorder"):
            if not os.access(binary(name), os.X_OK):
                raise unittest.SkipTest(name + " is not built in " + Context.build_dir)
        cls.tmp = tempfile.mkdtemp(prefix="auv_bridge_swap_")
        # The reference: the same mission with auv_plant, flown first (the runs share the domain,
        # one after the other).
        cls.plant_out = os.path.join(cls.tmp, "plant")
        run = Run(cls.plant_out)
        start_dds_nodes(run)
        run.start("auv_plant", [binary("auv_plant"), MISSION])
        finish(run)
        cls.plant_rows = read_log(cls.plant_out)

    @classmethod
    def tearDownClass(cls):
        if hasattr(cls, "tmp"):
            if not os.environ.get("AUV_KEEP_TEST_OUTPUT"): shutil.rmtree(cls.tmp, ignore_errors=True)

    def assert_same_log(self, out, link_lost_allowed=False):
        """Every field of every row identical as text; status is the plant's | STATUS_HARDWARE, or
        with link_lost_allowed also | STATUS_FAILSAFE_RUDDER | STATUS_LINK_LOST. Returns the seqs
        of the rows flagged link lost."""
        plant, bridge = self.plant_rows, read_log(out)
        self.assertEqual(bridge[0], plant[0], "header")
        self.assertEqual(len(plant), 301, "the reference run is complete")
        self.assertEqual(len(bridge), len(plant), "rows")
        status = plant[0].index("status")
        lost = []
        for p, b in zip(plant[1:], bridge[1:]):
            expected = int(p[status]) | STATUS_HARDWARE
            flagged = expected | STATUS_FAILSAFE_RUDDER | STATUS_LINK_LOST
            if link_lost_allowed and int(b[status]) == flagged:
                lost.append(int(p[0]))
            else:
                self.assertEqual(int(b[status]), expected, "status at seq " + p[0])
            self.assertEqual(b[:status] + b[status + 1:], p[:status] + p[status + 1:], "row seq " + p[0])
        return lost

    def fly_bridge(self, out, bridge_args, emulator_args, during=None):
        run = Run(out)
        start_dds_nodes(run)
        run.start("auv_vehicle_emulator", [binary("auv_vehicle_emulator"), MISSION] + emulator_args)
        run.start("auv_bridge", [binary("auv_bridge"), MISSION] + bridge_args)
        finish(run, during and (lambda: during(run)))
        return run

    def test_udp_swap_matches_the_plant_bit_for_bit(self):
        out = os.path.join(self.tmp, "bridge_udp")
        link = write_udp_link(self.tmp)
        run = self.fly_bridge(out, ["--link", link], ["--link", link])
        self.assert_same_log(out)
        self.assertIn("300 ticks answered, 0 failsafe ticks", run.output("auv_bridge"))
        self.assertIn("dropped lines: 0 (none)", run.output("auv_bridge"))
        self.assertIn("300 ticks flown, 300 demands applied (0 failsafe)", run.output("auv_vehicle_emulator"))

    def test_serial_swap_over_a_pty_pair_matches_and_drops_every_malformed_line(self):
        if not shutil.which("socat"):
            self.skipTest("socat is not installed")
        out = os.path.join(self.tmp, "bridge_pty")
        os.makedirs(out, exist_ok=True)
        bridge_tty, vehicle_tty = os.path.join(out, "bridge.tty"), os.path.join(out, "vehicle.tty")
        with open(os.path.join(out, "socat.err"), "w") as socat_log:
            socat = subprocess.Popen(["socat", "pty,raw,echo=0,link=" + bridge_tty, "pty,raw,echo=0,link=" + vehicle_tty],
                                     stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=socat_log,
                                     preexec_fn=_die_with_parent)
        try:
            self.assertTrue(wait_for(lambda: os.path.exists(bridge_tty) and os.path.exists(vehicle_tty), 10),
                            "socat made no pty pair")
            link = os.path.join(ROOT, "config", "bridge", "serial.yaml")

            # Malformed lines written into the vehicle's end of the line mid-mission: they reach the
            # bridge mixed with the emulator's sentences. In lockstep a sentence they happen to break
            # is repeated 250 ms later, so the flight must stay identical.
            def nmea(body):
                x = 0
                for c in body:
                    x ^= ord(c)
                return "$%s*%02X" % (body, x)
            good = nmea("PAUVN,5,2.5,1,2,0.1,1.5,0,0,0,0,0,0")
            garbage = {
                "bad_checksum": good[:-2] + ("00" if not good.endswith("00") else "11"),
                "truncated": good[:20],
                "missing_field": nmea("PAUVN,5,2.5,1,2,0.1,1.5,0,0,0,0,0"),
                "not_a_number": nmea("PAUVN,5,2.5,north,2,0.1,1.5,0,0,0,0,0,0"),
                "unknown_sentence": nmea("GPGGA,123519,4807.038,N"),
                "too_long": "$" + "9" * 700,
                "non_finite": nmea("PAUVN,5,2.5,NaN,2,0.1,1.5,0,0,0,0,0,0"),
                "out_of_range": nmea("PAUVN,5,2.5,1,2,7.5,1.5,0,0,0,0,0,0"),
            }

            def inject(run):
                self.assertTrue(wait_for(lambda: rows_in(os.path.join(out, "log.csv")) >= 50, 60), "no progress")
                fd = os.open(vehicle_tty, os.O_WRONLY | os.O_NOCTTY)
                try:
                    for line in garbage.values():
                        os.write(fd, (line + "\r\n").encode())
                finally:
                    os.close(fd)

            run = self.fly_bridge(out, ["--link", link, "--device", bridge_tty],
                                  ["--link", link, "--device", vehicle_tty], during=inject)
        finally:
            socat.terminate()
            socat.wait(timeout=10)
        self.assert_same_log(out)
        summary = re.search(r"dropped lines: \d+ \((.*)\)", run.output("auv_bridge"))
        self.assertIsNotNone(summary, run.output("auv_bridge"))
        counts = dict((k, int(v)) for k, v in re.findall(r"(\w+) (\d+)", summary.group(1)))
        for cls in garbage:
            self.assertGreaterEqual(counts.get(cls, 0), 1, "%s not counted: %s" % (cls, summary.group(1)))
        self.assertIn("300 ticks answered", run.output("auv_bridge"))

    def test_silent_link_is_reported_and_the_mission_recovers(self):
        out = os.path.join(self.tmp, "bridge_silent")
        link = write_udp_link(self.tmp)

        def pause_the_vehicle(run):
            emulator = dict(run.procs)["auv_vehicle_emulator"]
            self.assertTrue(wait_for(lambda: rows_in(os.path.join(out, "log.csv")) >= 100, 60), "no progress")
            emulator.send_signal(signal.SIGSTOP)
            try:
                lost = wait_for(lambda: "no valid sentence from the vehicle" in run.output("auv_bridge"), 10)
            finally:
                emulator.send_signal(signal.SIGCONT)
            self.assertTrue(lost, "the bridge did not report the silent link:\n" + run.output("auv_bridge"))

        run = self.fly_bridge(out, ["--link", link], ["--link", link], during=pause_the_vehicle)
        self.assertIn("link lost 1 times", run.output("auv_bridge"))
        self.assertIn("the vehicle speaks again", run.output("auv_bridge"))
        # The flight is unchanged (lockstep: the vehicle waited, paused, between two ticks); the tick
        # in hand during the silence was re-published flagged failsafe + link lost, and the recorder
        # (which writes a tick once the next state is in) kept that last word on it.
        lost = self.assert_same_log(out, link_lost_allowed=True)
        self.assertEqual(len(lost), 1, "ticks flagged link lost: %s" % lost)


def main(argv):
    rest = [argv[0]]
    i = 1
    while i < len(argv):
        if argv[i] == "--build-dir":
            Context.build_dir = os.path.abspath(argv[i + 1])
            i += 2
        elif argv[i] == "--domain":
            Context.domain = int(argv[i + 1])
            i += 2
        else:
            rest.append(argv[i])
            i += 1
    unittest.main(argv=rest, verbosity=2)


if __name__ == "__main__":
    main(sys.argv)
