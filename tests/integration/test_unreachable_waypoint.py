#!/usr/bin/python3
"""Issue 17: infeasible is said, not flailed. The shipped waypoints mission in a 2 m/s current
towards the north, across its first leg (towards 76 deg) faster than the vehicle's 1.5 m/s
through the water: no heading makes the leg good. Before, pursuit flew the whole 6000-tick cap,
drifting north, and ended tick_limit. Now guidance estimates the current from the track and the
speed through the water, says waypoint_unreachable (a warning, the heading held into the
current), and after guidance.current.unreachable_abort_s ends the mission aborted with the
reason, in auv_sim and through the real processes alike (the same log). A 1 m/s current from the
same side is feasible and is flown to the goal."""
import math
import os
import shutil
import subprocess
import sys
import unittest

import missions as m

sys.path.insert(0, os.path.join(m.ROOT, "scripts", "lib"))
import variants  # noqa: E402


class UnreachableWaypointIsSaid(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_unreachable_")
        base = os.path.join(m.ROOT, "config", "missions", "waypoints.yaml")
        cls.missions = {
            label: variants.write_mission(base, os.path.join(cls.dir, f"{label}.yaml"), {
                "mission.name": label, "plant.current": {"speed_mps": speed, "direction_deg": 0.0}})
            for label, speed in (("across_2mps", 2.0), ("across_1mps", 1.0))}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def sim(self, label):
        out = os.path.join(self.dir, "sim-" + label)
        p = subprocess.run([m.binary("auv_sim"), self.missions[label], "--out", out, "--quiet"],
                           capture_output=True, text=True, timeout=300)
        return p, out

    def assert_unreachable_said(self, out):
        metrics = m.read_metrics(out)
        self.assertEqual(metrics["outcome"], "aborted", metrics["reason"])
        self.assertIs(metrics["completed"], False)
        self.assertIn("waypoint 1 at (50.0, 200.0) m unreachable", metrics["reason"])
        self.assertRegex(metrics["reason"], r"estimated 2\.0\d m/s towards 0 deg")
        said = [e for e in m.read_events(out) if e["code"] == "waypoint_unreachable"]
        self.assertEqual([e["severity"] for e in said], ["warning", "abort"], said)
        self.assertEqual({e["source"] for e in said}, {"auv_guidance"})
        self.assertIn("holding the heading into the current", said[0]["text"])
        rows = m.read_log(out)
        flown = [r for r in rows if r["missing"] in ("", "0")]
        # Said within two filter time constants (30 s each) of the start, ended one abort time later.
        self.assertLess(int(said[0]["seq"]), 120)
        self.assertLess(len(rows), 120 + 121 + 5)
        # Not flailed: the rudder at its limit in two turns only, a short one when the estimate
        # first gives the crab (after 10 s) and the one into the current after the warning (about
        # 105 deg at full rudder: under 60 ticks); then off it for the hold.
        warned = int(said[0]["seq"])
        at_limit = [int(r["seq"]) for r in flown if abs(math.degrees(float(r["rudder_rad"]))) > 24.0]
        before, after = [s for s in at_limit if s < warned], [s for s in at_limit if s >= warned]
        self.assertLessEqual(len(before), 15, before)
        self.assertTrue(after, "no turn into the current")
        self.assertLess(after[-1] - after[0], 60, after)
        self.assertLess(after[-1], int(flown[-1]["seq"]) - 60, after)
        # After the warning the heading is held into the current (towards 180 deg), within 10 deg.
        held = [float(r["psi_ref_rad"]) for r in flown if int(r["seq"]) > int(said[0]["seq"])]
        self.assertTrue(held)
        for psi_ref in held:
            self.assertLess(abs(abs(math.degrees(psi_ref)) - 180.0), 10.0)
        return metrics

    def test_auv_sim_says_the_waypoint_unreachable_and_aborts(self):
        p, out = self.sim("across_2mps")
        self.assertEqual(p.returncode, m.EXIT_ABORTED, p.stderr[-2000:])
        self.assert_unreachable_said(out)

    def test_the_real_processes_say_it_too_and_fly_the_same(self):
        out = os.path.join(self.dir, "run-across_2mps")
        p = m.run_mission(self.missions["across_2mps"], out, timeout=300)
        self.assertEqual(p.returncode, m.EXIT_ABORTED, p.stderr[-3000:])
        self.assert_unreachable_said(out)
        m.assert_log_equals_auv_sim(self, self.missions["across_2mps"], out, os.path.join(self.dir, "compare"),
                                     m.EXIT_ABORTED)

    def test_a_feasible_current_from_the_same_side_reaches_the_goal(self):
        p, out = self.sim("across_1mps")
        self.assertEqual(p.returncode, m.EXIT_GOAL_REACHED, p.stderr[-2000:])
        metrics = m.read_metrics(out)
        self.assertEqual(metrics["outcome"], "goal_reached", metrics["reason"])
        self.assertFalse([e for e in m.read_events(out) if e["code"] == "waypoint_unreachable"])
        # The target of issue 17: cross-track MSE <= 5 m^2 in a 1 m/s current.
        self.assertLessEqual(metrics["cross_track_mse_m2"], 5.0)


if __name__ == "__main__":
    unittest.main(argv=m.parse_args(sys.argv))
