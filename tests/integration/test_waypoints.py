#!/usr/bin/python3
"""The waypoint missions flown by the real processes in lockstep, without and with a 1 m/s current:
they complete, every waypoint is reached inside its circle of acceptance, the rudder stays within
+-25 deg, and the log is bit-identical to auv_sim's with the same seed. Through auv_bridge (hardware
in the loop) the flight also ends at the tick guidance marks the mission complete: the vehicle is
not flown on, unlogged, to the mission's tick cap."""
import math
import os
import shutil
import subprocess
import sys
import unittest

import bridge_link as bl
import missions as m

RUDDER_LIMIT_RAD = math.radians(25.0)
ACCEPTANCE_RADIUS_M = 2 * 5.3  # two vehicle lengths


class WaypointMission:
    mission = None

    @classmethod
    def extra(cls, directory):
        return ()

    @classmethod
    def setUpClass(cls):
        cls.out = m.temp_dir(f"auv_{cls.mission}_")
        cls.flown = m.run_mission(cls.mission, cls.out, *cls.extra(cls.out))
        cls.rows = m.read_log(cls.out) if os.path.exists(os.path.join(cls.out, "log.csv")) else []
        cls.metrics = m.read_metrics(cls.out) if os.path.exists(os.path.join(cls.out, "metrics.json")) else {}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.out, ignore_errors=True)

    def test_completes_with_every_waypoint_reached(self):
        self.assertEqual(self.flown.returncode, 0, self.flown.stderr[-3000:])
        self.assertTrue(self.metrics["completed"])
        self.assertEqual(self.metrics["waypoints_total"], 7)
        self.assertEqual(self.metrics["waypoints_reached"], 7)
        # ended because the last waypoint was accepted, well before the sample cap
        self.assertLess(self.metrics["ticks"], 6000)
        self.assertEqual(len(self.rows), self.metrics["ticks"])
        self.assertEqual([int(r["seq"]) for r in self.rows], list(range(len(self.rows))))

    def test_each_waypoint_accepted_inside_its_circle(self):
        distances = self.metrics["waypoint_accept_distance_m"]
        self.assertEqual(len(distances), 7)
        for d in distances:
            self.assertLessEqual(d, ACCEPTANCE_RADIUS_M + 1e-9)

    def test_rudder_never_beyond_the_limit(self):
        self.assertTrue(self.rows)
        for r in self.rows:
            self.assertLessEqual(abs(float(r["delta_cmd_rad"])), RUDDER_LIMIT_RAD + 1e-12, r["seq"])
            self.assertLessEqual(abs(float(r["rudder_rad"])), RUDDER_LIMIT_RAD + 1e-12, r["seq"])

    def test_log_is_bit_identical_to_auv_sim(self):
        sim_out = m.temp_dir(f"auv_{self.mission}_sim_")
        try:
            subprocess.run([m.binary("auv_sim"), self.mission, "--out", sim_out, "--quiet"], check=True, timeout=120)
            with open(os.path.join(self.out, "log.csv"), "rb") as a, open(os.path.join(sim_out, "log.csv"), "rb") as b:
                distributed, single = a.read(), b.read()
            self.assertGreater(len(distributed), 100000)
            self.assertEqual(distributed, single)
        finally:
            shutil.rmtree(sim_out, ignore_errors=True)


class Waypoints(WaypointMission, unittest.TestCase):
    mission = "waypoints"


class WaypointsInCurrent(WaypointMission, unittest.TestCase):
    mission = "waypoints_current"

    def test_the_current_is_applied_and_allowed_for(self):
        # 1 m/s towards +y, mostly along the legs: the mission takes far fewer ticks than without
        # current (3052 here), so the current is really applied; and guidance's estimate of it
        # keeps the track on the legs (issue 17: cross-track MSE <= 5 m^2; the paper's pursuit,
        # waypoints_current_paper, bends it to hundreds of m^2).
        self.assertLess(self.metrics["ticks"], 2500)
        self.assertLessEqual(self.metrics["cross_track_mse_m2"], 5.0)


class WaypointsThroughTheBridge(WaypointMission, unittest.TestCase):
    mission = "waypoints"

    @classmethod
    def extra(cls, directory):
        return bl.bridge_options(bl.write_udp_link(directory))

    def test_log_is_bit_identical_to_auv_sim(self):
        self.skipTest("through the bridge every state carries STATUS_HARDWARE: compared by BridgeSwap instead")

    def test_the_bridge_ends_the_flight_where_guidance_completes_it(self):
        # Every tick the bridge answered is in the log, and no more: the vehicle was not flown on
        # past the last waypoint. Its counters are its final figures.
        bridge = self.metrics["processes"]["auv_bridge"]
        self.assertTrue(bridge["final"], bridge)
        self.assertEqual(bridge["ticks_answered"], self.metrics["ticks"], bridge)
        self.assertIn("mission complete at tick %d (guidance)" % (self.metrics["ticks"] - 1),
                      bl.log_of(self.out, "auv_bridge"))


if __name__ == "__main__":
    unittest.main(argv=m.parse_args(sys.argv))
