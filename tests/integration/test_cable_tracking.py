#!/usr/bin/python3
"""The cable-tracking mission flown by the real processes (recorder, guidance, MPC, plant) over
Fast DDS in lockstep: it completes, the rudder stays within +-25 deg, the vehicle ends on the 10 m
offset, there is one log row per tick, the plant is the nonlinear vehicle on a seabed cable, and the
log is bit-identical to auv_sim's."""
import math
import os
import shutil
import subprocess
import sys
import unittest

import missions as m

# Tolerance on the final offset error and on its RMS over the last 100 ticks. Measured with auv_sim
# over GA seeds 1..30 (`auv_sim cable_tracking --sweep seed=1..30`, the GA of issue 12) on the seabed
# cable: |final| <= 0.06 m, RMS <= 0.05 m (on the fleeing point it replaced: 0.05 and 0.08 m; the GA
# before issue 12: 0.56 and 0.61 m). 1 m leaves margin for a coarser
# solver or a lossy link (the loss test's 20 % changes the RMS by less than 0.5 m) while staying a tenth of the 10 m
# bias and a fifth of the 5.3 m hull: a vehicle that had not converged (the paper's 300 samples
# leave it 26 m off) or that converged elsewhere fails it.
OFFSET_TOLERANCE_M = 1.0
RUDDER_LIMIT_RAD = math.radians(25.0)


class CableTrackingLockstep(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = m.temp_dir("auv_cable_")
        cls.flown = m.run_mission("cable_tracking", cls.out, "--clock", "lockstep")
        cls.rows = m.read_log(cls.out) if os.path.exists(os.path.join(cls.out, "log.csv")) else []

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.out, ignore_errors=True)

    def test_mission_completes(self):
        self.assertEqual(self.flown.returncode, 0, self.flown.stderr[-3000:])
        metrics = m.read_metrics(self.out)
        self.assertTrue(metrics["completed"])
        self.assertEqual(metrics["incomplete_ticks"], 0)
        self.assertEqual(metrics["failsafe_ticks"], 0)

    def test_one_log_row_per_tick(self):
        metrics = m.read_metrics(self.out)
        self.assertEqual(len(self.rows), 1000)
        self.assertEqual(metrics["ticks"], 1000)
        self.assertEqual([int(r["seq"]) for r in self.rows], list(range(1000)))
        self.assertEqual(int(self.rows[-1]["mission_complete"]), 1)
        self.assertEqual(sum(int(r["mission_complete"]) for r in self.rows), 1)

    def test_rudder_never_beyond_the_limit(self):
        self.assertTrue(self.rows)
        for r in self.rows:
            self.assertLessEqual(abs(float(r["delta_cmd_rad"])), RUDDER_LIMIT_RAD + 1e-12, r["seq"])
            self.assertLessEqual(abs(float(r["rudder_rad"])), RUDDER_LIMIT_RAD + 1e-12, r["seq"])
        # and the limit is actually used: the chase starts with a hard turn
        self.assertGreater(max(abs(float(r["delta_cmd_rad"])) for r in self.rows), math.radians(20))

    def test_vehicle_ends_on_the_offset(self):
        offset = m.read_metrics(self.out)["offset_error_m"]
        self.assertEqual(offset["bias_m"], 10)
        self.assertLess(abs(offset["final"]), OFFSET_TOLERANCE_M, offset)
        self.assertLess(offset["rms_last_100"], OFFSET_TOLERANCE_M, offset)
        # the same from the raw log: y - y_target over the last 100 ticks is 10 m
        last = self.rows[-100:]
        mean_offset = sum(float(r["y_m"]) - float(r["target_y_m"]) for r in last) / len(last)
        self.assertAlmostEqual(mean_offset, 10.0, delta=OFFSET_TOLERANCE_M)

    def test_it_flies_the_nonlinear_vehicle_on_a_seabed_cable(self):
        # The shipped world disagrees with the MPC's model: the nonlinear plant loses speed in the
        # chase's hard turn (1.23 m/s in auv_sim) and is back at 1.5 m/s on the line; the sonar misses
        # one ping in ten (97 of 1000 in auv_sim).
        u = [float(r["u_mps"]) for r in self.rows]
        self.assertLess(min(u), 1.4)
        self.assertGreater(min(u), 0.8)
        self.assertAlmostEqual(u[-1], 1.5, delta=0.05)
        missed = sum(1 for r in self.rows if r["target_valid"] == "0")
        self.assertTrue(50 < missed < 150, missed)

    def test_log_is_bit_identical_to_auv_sim(self):
        sim_out = m.temp_dir("auv_cable_sim_")
        try:
            subprocess.run([m.binary("auv_sim"), "cable_tracking", "--out", sim_out, "--quiet"],
                           check=True, timeout=60)
            with open(os.path.join(self.out, "log.csv"), "rb") as a, \
                    open(os.path.join(sim_out, "log.csv"), "rb") as b:
                distributed, single = a.read(), b.read()
            self.assertGreater(len(distributed), 100000)
            self.assertEqual(distributed, single)
        finally:
            shutil.rmtree(sim_out, ignore_errors=True)


if __name__ == "__main__":
    unittest.main(argv=m.parse_args(sys.argv))
