#!/usr/bin/python3
"""Fault 2 of issue 8: auv_plant SIGKILLed mid-mission (realtime) and started again used to fly from
tick 0 at the initial position, and the recorder joined the two flights into one log that looked
undisturbed (no failsafe tick, no flag), the MPC sending no failsafe command meanwhile. Now:
- during the plant's absence guidance and the MPC say the vehicle side is missing, and the MPC
  commands neutral (failsafe), counted in metrics.json;
- the restarted plant refuses to fly the vehicle again from tick 0 (exit 5, naming the flight in
  progress), and says why on auv/event;
- the recorder ends the mission as aborted with that reason; the log holds the one flight, whole,
  with no tick going back and nothing spliced."""
import os
import shutil
import subprocess
import sys
import unittest

import missions as m

EXIT_REFUSED = 5


class PlantRestartIsRefused(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_fault_plant_restart_")
        cls.mission = m.mission_variant(cls.dir, "cable_tracking", [("  clock: lockstep ", "  clock: realtime ")],
                                        name="plant_restart", ticks=60)
        cls.flight = m.Flight(cls.dir, cls.mission)
        try:
            procs = cls.flight.start_all()
            assert m.wait_for(lambda: cls.flight.rows() >= 8, timeout=30), "the mission did not start"
            procs["auv_plant"].kill()
            procs["auv_plant"].wait(timeout=10)
            cls.killed_rows = cls.flight.rows()
            # The plant stays away until the MPC has said so (its state deadline is 0.75 s).
            events = os.path.join(cls.flight.out, "events.csv")
            assert m.wait_for(lambda: "auv_mpc" in cls.read(events) and "vehicle_missing" in cls.read(events),
                              timeout=15), "the MPC did not report the missing vehicle side"
            cls.restarted = cls.flight.start("auv_plant")
            cls.restart_rc = cls.restarted.wait(timeout=30)
            cls.restart_output = cls.flight.output(cls.restarted)
            cls.recorder_rc = procs["auv_recorder"].wait(timeout=30)
        finally:
            cls.flight.stop_all()

    @staticmethod
    def read(path):
        try:
            with open(path) as f:
                return f.read()
        except OSError:
            return ""

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_the_restarted_plant_refuses_naming_the_flight(self):
        self.assertEqual(self.restart_rc, EXIT_REFUSED, self.restart_output)
        self.assertIn("refusing to start", self.restart_output)
        self.assertRegex(self.restart_output, r"(in progress|already flown)")

    def test_the_mission_ends_aborted_with_the_reason(self):
        self.assertEqual(self.recorder_rc, m.EXIT_ABORTED)
        metrics = m.read_metrics(self.flight.out)
        self.assertEqual(metrics["outcome"], "aborted")
        self.assertRegex(metrics["reason"], r"(refused to fly vehicle 1 again from tick 0|no new auv/state)")

    def test_the_log_is_the_one_flight_whole(self):
        rows = m.read_log(self.flight.out)
        seqs = [int(r["seq"]) for r in rows]
        self.assertEqual(seqs, list(range(len(seqs))), "ticks in order, none twice: nothing spliced")
        self.assertLessEqual(len(rows), self.killed_rows + 2)
        self.assertEqual(m.read_metrics(self.flight.out)["discontinuities"], 0)

    def test_the_vehicle_side_was_reported_missing_and_the_mpc_went_neutral(self):
        p = m.read_metrics(self.flight.out)["processes"]
        self.assertGreaterEqual(p["auv_mpc"]["vehicle_missing_events"], 1, p)
        self.assertGreaterEqual(p["auv_mpc"]["failsafe_commands"], 1, p)
        self.assertGreaterEqual(p["auv_guidance"]["vehicle_missing_events"], 1, p)
        events = m.read_metrics(self.flight.out)["events"]
        self.assertGreaterEqual(events.get("auv_mpc.vehicle_missing", 0), 1, events)


class AllButTheRecorderRestarted(unittest.TestCase):
    """The plant, guidance and the MPC all SIGKILLed and started again, in that order of restart:
    guidance and the MPC hold no tick of the flight any more, so only the recorder (still writing
    it) remembers it. The restarted plant asks it too: it refuses to fly from tick 0 (before, it
    flew again and the recorder aborted on a state going back to tick 0)."""

    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_fault_all_restart_")
        cls.mission = m.mission_variant(cls.dir, "cable_tracking", [("  clock: lockstep ", "  clock: realtime ")],
                                        name="all_restart", ticks=60)
        cls.flight = m.Flight(cls.dir, cls.mission)
        try:
            procs = cls.flight.start_all()
            assert m.wait_for(lambda: cls.flight.rows() >= 6, timeout=30), "the mission did not start"
            for name in ("auv_plant", "auv_guidance", "auv_mpc"):
                procs[name].kill()
                procs[name].wait(timeout=10)
            cls.killed_rows = cls.flight.rows()
            procs["auv_guidance"] = cls.flight.start("auv_guidance")
            procs["auv_mpc"] = cls.flight.start("auv_mpc")
            cls.restarted = cls.flight.start("auv_plant")
            try:
                cls.restart_rc = cls.restarted.wait(timeout=40)
            except subprocess.TimeoutExpired:
                cls.restart_rc = "still flying after 40 s"
            cls.restart_output = cls.flight.output(cls.restarted)
            cls.recorder_rc = procs["auv_recorder"].wait(timeout=40)
        finally:
            cls.flight.stop_all()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_the_restarted_plant_refuses_naming_the_recorders_tick(self):
        self.assertEqual(self.restart_rc, EXIT_REFUSED, self.restart_output)
        self.assertIn("the recorder has written up to tick", self.restart_output)

    def test_the_log_is_the_one_flight_whole(self):
        self.assertEqual(self.recorder_rc, m.EXIT_ABORTED)
        rows = m.read_log(self.flight.out)
        seqs = [int(r["seq"]) for r in rows]
        self.assertEqual(seqs, list(range(len(seqs))), "ticks in order, none twice: nothing spliced")
        self.assertLessEqual(len(rows), self.killed_rows + 2)


if __name__ == "__main__":
    unittest.main(argv=m.parse_args(sys.argv))
