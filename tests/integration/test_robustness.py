#!/usr/bin/python3
"""Issue 16: scripts/robustness.sh --quick flies its small grid with auv_sim and writes the table,
the JSON of every cell and the heat-map PNGs; the map says what it saw: Table 1 limit-cycles with
20 % less yaw damping (never reported goal_reached), the shipped default holds there, and the
linear analysis finds Table 1 lightly damped at nominal."""
import json
import os
import shutil
import subprocess
import sys
import unittest

import missions as m


class QuickMap(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = m.temp_dir("auv_robustness_")
        cls.p = subprocess.run([os.path.join(m.ROOT, "scripts", "robustness.sh"), "--quick", "--no-build",
                                "--build-dir", m.Context.build_dir, "--out", cls.out],
                               capture_output=True, text=True, timeout=600)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.out, ignore_errors=True)

    def cells(self):
        with open(os.path.join(self.out, "robustness.json")) as f:
            return json.load(f)

    def test_it_writes_the_table_the_cells_and_the_heat_maps(self):
        self.assertEqual(self.p.returncode, 0, self.p.stderr[-3000:])
        with open(os.path.join(self.out, "robustness.md")) as f:
            table = f.read()
        self.assertIn("## cable, controller paper", table)
        self.assertIn("## Linear analysis", table)
        for mission in ("cable", "waypoints"):
            for what in ("rudder", "track"):
                png = os.path.join(self.out, f"map_{mission}_{what}.png")
                with open(png, "rb") as f:
                    self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", png)
        self.assertEqual(len(self.cells()["cells"]), 64)
        self.assertIn("[64/64]", self.p.stderr)  # progress

    def test_table_one_limit_cycles_with_less_yaw_damping_and_the_default_holds(self):
        by = {(c["mission"], c["controller"], c["plant"], c["world"]): c for c in self.cells()["cells"]}
        for mission in ("cable", "waypoints"):
            for plant in ("linear", "nonlinear"):
                paper = by[(mission, "paper", plant, "nr x0.8")]
                self.assertNotEqual(paper["outcome"], "goal_reached", paper["reason"])
                self.assertGreater(paper["limit_cycle_deg"], 15, paper)
                default = by[(mission, "default", plant, "nr x0.8")]
                self.assertEqual(default["outcome"], "goal_reached", default["reason"])
                self.assertEqual(default["limit_cycle_deg"], 0.0)

    def test_the_linear_analysis_sees_table_one_lightly_damped(self):
        a = {(x["controller"], x["world"]): x for x in self.cells()["analysis"]}
        self.assertLess(a[("paper", "nominal")]["least_damped"]["damping"], 0.1)
        self.assertGreater(a[("default", "nominal")]["least_damped"]["damping"], 0.5)
        self.assertFalse(a[("paper", "1 m/s")]["stable"])


if __name__ == "__main__":
    unittest.main(argv=m.parse_args(sys.argv))
