#!/usr/bin/python3
"""Fault 1 of issue 8: a mission that runs out of ticks before its goal is not "completed".
waypoints_current_paper (the paper's pursuit, which makes no allowance for the current) with the
current turned to flow south reaches 6 of its 7 waypoints by the 6000-tick cap. (The shipped
waypoints_current, which estimates the current, reaches all 7 within its 12000-tick cap.) metrics.json must say outcome tick_limit with a reason, completed false, and
auv_sim and the launcher must exit 3 (documented) with a last line saying so. A mission that does
reach its goal says goal_reached and exits 0."""
import os
import shutil
import subprocess
import sys
import unittest

import missions as m

EXIT_TICK_LIMIT = 3


class TickLimitIsNotSuccess(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_fault_outcome_")
        cls.mission = m.mission_variant(cls.dir, "waypoints_current_paper",
                                        [("current: {speed_mps: 1.0, direction_deg: 90.0}",
                                          "current: {speed_mps: 1.0, direction_deg: 180.0}")],
                                        name="waypoints_current_south")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def assert_tick_limit(self, metrics):
        self.assertEqual(metrics["outcome"], "tick_limit", metrics.get("reason"))
        self.assertIs(metrics["completed"], False)
        self.assertEqual(metrics["ticks"], 6000)
        self.assertEqual(metrics["waypoints_reached"], 6)
        self.assertIn("6/7 waypoints", metrics["reason"])

    def test_auv_sim_exits_3_with_tick_limit(self):
        out = os.path.join(self.dir, "sim")
        p = subprocess.run([m.binary("auv_sim"), self.mission, "--out", out, "--quiet"],
                           capture_output=True, text=True, timeout=120)
        self.assertEqual(p.returncode, EXIT_TICK_LIMIT, p.stderr[-2000:])
        self.assert_tick_limit(m.read_metrics(out))
        last = p.stderr.strip().splitlines()[-1]
        self.assertIn("tick_limit", last)
        self.assertIn("6/7 waypoints", last)

    def test_launcher_exits_3_with_tick_limit(self):
        out = os.path.join(self.dir, "run")
        p = m.run_mission(self.mission, out, timeout=300)
        self.assertEqual(p.returncode, EXIT_TICK_LIMIT, p.stderr[-3000:])
        self.assert_tick_limit(m.read_metrics(out))
        last = p.stderr.strip().splitlines()[-1]
        self.assertIn("tick_limit", last)
        self.assertIn("6/7 waypoints", last)

    def test_a_mission_that_reaches_its_goal_says_so(self):
        out = os.path.join(self.dir, "goal")
        p = subprocess.run([m.binary("auv_sim"), "waypoints", "--out", out, "--quiet"],
                           capture_output=True, text=True, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr[-2000:])
        metrics = m.read_metrics(out)
        self.assertEqual(metrics["outcome"], "goal_reached")
        self.assertIs(metrics["completed"], True)
        self.assertIn("7/7 waypoints", metrics["reason"])


if __name__ == "__main__":
    unittest.main(argv=m.parse_args(sys.argv))
