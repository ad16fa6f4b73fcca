#!/usr/bin/python3
"""Issue 16: a limit cycle is never goal_reached. The paper's controller (Table 1) on the linear
plant of a vehicle whose yaw damping nr is 20 % lower than its model's flies a +/-25 deg rudder
limit cycle on the offset line; over 1000 ticks it used to be reported goal_reached, exit 0.
auv_sim and the distributed run (the recorder) must both say tick_limit, exit 3, with a reason
naming the limit cycle's amplitude and period, and an auv/event limit_cycle in events.csv. The
nominal vehicle flown the same way is calm and does reach its goal."""
import os
import shutil
import subprocess
import sys
import unittest

import missions as m

sys.path.insert(0, os.path.join(m.ROOT, "scripts", "lib"))
import variants  # noqa: E402


class LimitCycleIsNotTheGoal(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_limit_cycle_")
        base = os.path.join(m.ROOT, "config", "missions", "cable_tracking_paper.yaml")
        vehicle = os.path.join(m.ROOT, "config", "vehicles", "nps_auv.yaml")
        cls.missions = {}
        for label, nr in (("nominal", 1.0), ("nr08", 0.8)):
            v = variants.write_vehicle(vehicle, os.path.join(cls.dir, f"vehicle_{label}.yaml"), {"nr": nr})
            cls.missions[label] = variants.write_mission(
                base, os.path.join(cls.dir, f"paper_{label}.yaml"),
                {"mission.ticks": 1000, "mission.name": f"paper_{label}", "vehicle": v})

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def sim(self, label):
        out = os.path.join(self.dir, "sim-" + label)
        p = subprocess.run([m.binary("auv_sim"), self.missions[label], "--out", out, "--quiet"],
                           capture_output=True, text=True, timeout=120)
        return p, out

    def assert_limit_cycle_said(self, metrics, out, source):
        self.assertEqual(metrics["outcome"], "tick_limit", metrics["reason"])
        self.assertIs(metrics["completed"], False)
        self.assertIn("limit cycle", metrics["reason"])
        self.assertRegex(metrics["reason"], r"rudder \+/-2[0-5]\.\d deg, period \d+\.\d s")
        self.assertIs(metrics["limit_cycle"]["seen"], True)
        self.assertIs(metrics["limit_cycle"]["in_goal_window"], True)
        self.assertGreater(metrics["limit_cycle"]["amplitude_deg"], 20)
        said = [e for e in m.read_events(out) if e["code"] == "limit_cycle"]
        self.assertTrue(said, "no limit_cycle event in events.csv")
        self.assertEqual(said[0]["source"], source)
        self.assertIn("period", said[0]["text"])

    def test_auv_sim_says_tick_limit_with_the_limit_cycle(self):
        p, out = self.sim("nr08")
        self.assertEqual(p.returncode, m.EXIT_TICK_LIMIT, p.stderr[-2000:])
        metrics = m.read_metrics(out)
        self.assert_limit_cycle_said(metrics, out, "auv_sim")
        self.assertIn("limit cycle", p.stderr.strip().splitlines()[-1])

    def test_the_nominal_vehicle_is_calm_and_reaches_its_goal(self):
        p, out = self.sim("nominal")
        self.assertEqual(p.returncode, m.EXIT_GOAL_REACHED, p.stderr[-2000:])
        metrics = m.read_metrics(out)
        self.assertEqual(metrics["outcome"], "goal_reached", metrics["reason"])
        # Table 1 rings on the approach even on the nominal vehicle (damping 0.06): an oscillation
        # may be seen there, never in the goal's window.
        self.assertIs(metrics["limit_cycle"]["in_goal_window"], False, metrics["limit_cycle"])
        self.assertLess(metrics["calm"]["rudder_swing_deg"], metrics["calm"]["rudder_swing_max_deg"])

    def test_the_recorder_says_it_too(self):
        out = os.path.join(self.dir, "run-nr08")
        p = m.run_mission(self.missions["nr08"], out, timeout=300)
        self.assertEqual(p.returncode, m.EXIT_TICK_LIMIT, p.stderr[-3000:])
        self.assert_limit_cycle_said(m.read_metrics(out), out, "auv_recorder")
        self.assertIn("limit cycle", p.stderr.strip().splitlines()[-1])


if __name__ == "__main__":
    unittest.main(argv=m.parse_args(sys.argv))
