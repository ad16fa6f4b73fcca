#!/usr/bin/python3
"""Faults 5 and 6 of issue 8: in lockstep, a dead process used to leave the plant waiting (up to an
hour a tick) without a word, and a start-up timeout was followed by a mission that hung. Now:
- the MPC killed mid-mission: the plant says each second which tick waits for what and which
  readers are matched, then after mission.stall_timeout_s ends the mission (exit 4), and the
  recorder ends it with outcome aborted and that reason;
- the MPC never started: the start-up gives up after --startup-timeout naming what is missing;
- guidance and MPC matched but silent (paused after discovery, as a network that drops the data):
  the loop does not close on tick 0, and the start-up says so instead of starting anyway."""
import os
import shutil
import signal
import sys
import time
import unittest

import missions as m

# The plant reports a waiting tick each second, at most one line every 2 s (health.warn): with a 6 s
# stall, lines at 1, 3 and 5 s. The dead MPC's liveliness (1 s lease) is lost about a second after
# its last command, which races the first line; the later ones say so. (With 3 s only the first
# line came before the stall, and under ASan it once still named auv_mpc as matched.)
STALL_S = 6


class LockstepStall(unittest.TestCase):
    def setUp(self):
        self.dir = m.temp_dir("auv_fault_stall_")
        self.mission = m.mission_variant(self.dir, "cable_tracking", [
            ("  ticks: 1000 ", "  ticks: 100000 "),
            ("  stall_timeout_s: 10.0 ", f"  stall_timeout_s: {STALL_S}.0 ")], name="stall")
        self.flight = m.Flight(self.dir, self.mission)

    def tearDown(self):
        self.flight.stop_all()
        shutil.rmtree(self.dir, ignore_errors=True)

    def assert_aborted(self, recorder, *patterns):
        self.assertEqual(recorder.wait(timeout=60), m.EXIT_ABORTED, self.flight.output(recorder)[-2000:])
        metrics = m.read_metrics(self.flight.out)
        self.assertEqual(metrics["outcome"], "aborted")
        self.assertIs(metrics["completed"], False)
        for p in patterns:
            self.assertRegex(metrics["reason"], p)
        return metrics

    def test_a_dead_mpc_is_reported_then_the_mission_aborts(self):
        procs = self.flight.start_all()
        self.assertTrue(m.wait_for(lambda: self.flight.rows() >= 200, timeout=30), "the mission did not start")
        procs["auv_mpc"].kill()
        procs["auv_mpc"].wait(timeout=10)
        killed_at = time.monotonic()
        self.assertEqual(procs["auv_plant"].wait(timeout=STALL_S + 30), m.EXIT_ABORTED)
        self.assertGreaterEqual(time.monotonic() - killed_at, STALL_S - 0.5)
        out = self.flight.output(procs["auv_plant"])
        waiting = [line for line in out.splitlines() if "lockstep waits" in line]
        self.assertGreaterEqual(len(waiting), 1, out[-2000:])
        # its liveliness is lost within about a second of the kill: a later report says so
        self.assertGreaterEqual(len(waiting), 2, "\n".join(waiting))
        self.assertIn("missing: auv_mpc", waiting[-1], "\n".join(waiting))
        metrics = self.assert_aborted(procs["auv_recorder"], r"auv_plant: stall", r"missing: auv_mpc")
        # what was flown is in the log, whole
        self.assertGreaterEqual(metrics["ticks"], 200)
        self.assertGreaterEqual(metrics["events"].get("auv_plant.waiting", 0), 1)

    def test_a_missing_mpc_fails_the_start_up(self):
        procs = {n: self.flight.start(n, "--startup-timeout", "3") for n in ("auv_recorder", "auv_guidance")}
        plant = self.flight.start("auv_plant", "--startup-timeout", "3")
        self.assertEqual(plant.wait(timeout=60), m.EXIT_ABORTED, self.flight.output(plant)[-2000:])
        self.assertIn("missing: auv_mpc", self.flight.output(plant))
        self.assert_aborted(procs["auv_recorder"], r"auv_plant: start-up", r"missing: auv_mpc")

    def test_matched_but_silent_peers_fail_the_start_up(self):
        # The MPC's commands expire on the way (a lifespan of 1 ns on the plant's rudder reader): the
        # endpoints match but no sample is taken, as on a network that passes discovery and drops
        # the data.
        with open(os.path.join(m.ROOT, "config", "qos", "auv_qos.xml")) as f:
            qos = f.read()
        marker = '<data_reader profile_name="rudder_reader">\n      <qos>'
        self.assertIn(marker, qos)
        lossy = os.path.join(self.dir, "lossy_qos.xml")
        with open(lossy, "w") as f:
            f.write(qos.replace(marker, marker + "<lifespan><duration><sec>0</sec><nanosec>1</nanosec></duration></lifespan>"))
        recorder = self.flight.start("auv_recorder", "--startup-timeout", "3")
        self.flight.start("auv_guidance")
        self.flight.start("auv_mpc")
        plant = self.flight.start("auv_plant", "--startup-timeout", "3", "--qos", lossy)
        self.assertEqual(plant.wait(timeout=60), m.EXIT_ABORTED, self.flight.output(plant)[-2000:])
        out = self.flight.output(plant)
        self.assertIn("the loop did not close: no auv/rudder for tick 0", out)
        self.assertIn("auv/rudder writers: auv_mpc", out)  # matched, yet silent
        self.assert_aborted(recorder, r"auv_plant: start-up: the loop did not close")


if __name__ == "__main__":
    unittest.main(argv=m.parse_args(sys.argv))
