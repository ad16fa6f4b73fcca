#!/usr/bin/python3
"""Faults 3 and 8 of issue 8: configurations that used to be accepted, or to abort every process,
are rejected before any DDS entity exists, with exit code 2 and a message naming the file, the key
and the reason: a directory as a model path, a duplicate key (both lines named), a GA budget that
cannot fit in a sample period, a yaw model without control authority (f = 0) or unstable, and a
vehicle whose Eq. 17 model is unstable (a damping coefficient of the wrong sign; the eigenvalue
named), an alias bomb, a second YAML document, a NUL in a path. Each through auv_sim and through
the launcher (all four processes)."""
import os
import re
import shutil
import subprocess
import sys
import time
import unittest

import missions as m

EXIT_CONFIG = 2


class BadConfigurationIsRejected(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_fault_config_")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def file(self, name, text):
        path = os.path.join(self.dir, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def variant(self, name, replacements, base="cable_tracking_paper"):
        return m.mission_variant(self.dir, base, replacements, name=name)

    def assert_rejected(self, mission, *patterns):
        """auv_sim and the launcher both exit 2 at once, naming every pattern (regular expressions)."""
        t0 = time.monotonic()
        sim = subprocess.run([m.binary("auv_sim"), mission, "--out", os.path.join(self.dir, "sim"), "--quiet"],
                             capture_output=True, text=True, timeout=60)
        self.assertEqual(sim.returncode, EXIT_CONFIG, sim.stderr)
        for p in patterns:
            self.assertRegex(sim.stderr, p)
        run = m.run_mission(mission, os.path.join(self.dir, "run"), timeout=120)
        self.assertEqual(run.returncode, EXIT_CONFIG, run.stderr[-3000:])
        for p in patterns:
            self.assertRegex(run.stderr, p)
        self.assertLess(time.monotonic() - t0, 30, "rejected only after a long wait")
        return sim.stderr

    def test_a_directory_as_the_model_path(self):
        models = os.path.join(m.ROOT, "config", "models")
        mission = self.variant("dir_model", [("model: ../models/nps_auv_u1_5.yaml", "model: " + models)])
        self.assert_rejected(mission, r"mpc\.model", r"is a directory")

    def test_a_missing_model_file(self):
        mission = self.variant("no_model", [("model: ../models/nps_auv_u1_5.yaml", "model: ../models/none.yaml")])
        self.assert_rejected(mission, r"mpc\.model", r"no such file")

    def test_a_duplicate_key_names_both_lines(self):
        mission = self.variant("dup", [("  q: 1.0 ", "  q: 2.0\n  q: 1.0 ")])
        with open(mission) as f:
            lines = [i + 1 for i, line in enumerate(f) if re.match(r"\s+q:", line)]
        self.assertEqual(len(lines), 2)
        self.assert_rejected(mission, r"mpc\.q", rf"line {lines[0]}", rf"line {lines[1]}", r"duplicate")

    def test_a_ga_budget_that_cannot_fit_a_sample_period(self):
        mission = self.variant("budget", [("population: 100", "population: 100000"),
                                          ("generations: 10", "generations: 100000")])
        self.assert_rejected(mission, r"mpc\.ga", r"sample period", r"evaluation")
        # The launcher asks the MPC (auv_mpc --check) before any process is on DDS: none was started.
        self.assertEqual(os.listdir(os.path.join(self.dir, "run", "logs")), [])

    def yaw_model(self, name, replacements):
        with open(os.path.join(m.ROOT, "config", "models", "nps_auv_u1_5.yaml")) as f:
            text = f.read()
        for old, new in replacements:
            self.assertIn(old, text)
            text = text.replace(old, new)
        path = self.file(name + ".yaml", text)
        return self.variant(name + "_mission", [("model: ../models/nps_auv_u1_5.yaml", "model: " + path)])

    def test_a_yaw_model_without_control_authority(self):
        mission = self.yaw_model("no_authority", [("f: -0.07217", "f: 0.0")])
        self.assert_rejected(mission, r"no_authority\.yaml", r"\bf\b", r"authority")

    def test_an_unstable_yaw_model(self):
        mission = self.yaw_model("unstable_yaw", [("d: -0.22002", "d: 0.22002")])
        self.assert_rejected(mission, r"unstable_yaw\.yaml", r"unstable", r"eigenvalue")

    def test_an_unstable_vehicle(self):
        with open(os.path.join(m.ROOT, "config", "vehicles", "nps_auv.yaml")) as f:
            text = f.read()
        self.assertIn("  nr: -1.6e-2", text)
        vehicle = self.file("unstable_vehicle.yaml", text.replace("  nr: -1.6e-2", "  nr: 1.6e-2"))
        mission = self.variant("unstable_vehicle_mission", [("vehicle: ../vehicles/nps_auv.yaml", "vehicle: " + vehicle)])
        self.assert_rejected(mission, r"unstable_vehicle\.yaml", r"unstable", r"eigenvalue [-+0-9.]+")

    def test_an_alias_bomb_is_refused_at_once(self):
        # 600 bytes that expand to 10^10 nodes: every process used to hang on it.
        lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
        lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]" for i in range(1, 10)]
        self.assert_rejected(self.file("bomb.yaml", "\n".join(lines) + "\n"), r"bomb\.yaml", r"alias")

    def test_a_second_yaml_document_is_refused(self):
        mission = self.variant("two_docs", [])
        with open(mission, "a") as f:
            f.write("---\nmission: {ticks: 5}\n")
        self.assert_rejected(mission, r"two_docs\.yaml", r"2 YAML documents")

    def test_a_nul_in_a_path_is_refused(self):
        mission = self.variant("nul_path", [("vehicle: ../vehicles/nps_auv.yaml",
                                             'vehicle: "../vehicles/nps_auv.yaml\\0.bak"')])
        self.assert_rejected(mission, r"vehicle", r"control character")


class DivergenceAborts(unittest.TestCase):
    """The other half of fault 3: a sound model integrated far too coarsely (one RK4 step of 5 s)
    diverges in flight. The state is checked at every step: the mission ends aborted, naming the
    impossible state, with no NaN row in the log, through auv_sim and through the real processes
    (which end at once, not at the launcher's timeout)."""

    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_fault_diverge_")
        cls.mission = m.mission_variant(cls.dir, "cable_tracking_paper", [
            ("  sample_period_s: 0.5 ", "  sample_period_s: 5.0 "),
            ("  inner_steps: 10 ", "  inner_steps: 1 "),
            ("  stall_timeout_s: 10.0 ", "  stall_timeout_s: 30.0 ")], name="diverge")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def assert_no_nan_rows(self, out):
        with open(os.path.join(out, "log.csv")) as f:
            self.assertNotIn("nan", f.read().lower())

    def test_auv_sim_aborts(self):
        out = os.path.join(self.dir, "sim")
        p = subprocess.run([m.binary("auv_sim"), self.mission, "--out", out, "--quiet"], capture_output=True,
                           text=True, timeout=60)
        self.assertEqual(p.returncode, m.EXIT_ABORTED, p.stderr)
        metrics = m.read_metrics(out)
        self.assertEqual(metrics["outcome"], "aborted")
        self.assertIn("integration diverged", metrics["reason"])
        self.assert_no_nan_rows(out)

    def test_the_distributed_run_aborts_at_once(self):
        out = os.path.join(self.dir, "run")
        t0 = time.monotonic()
        p = m.run_mission(self.mission, out, timeout=120)
        self.assertEqual(p.returncode, m.EXIT_ABORTED, p.stderr[-2000:])
        self.assertLess(time.monotonic() - t0, 30)
        metrics = m.read_metrics(out)
        self.assertEqual(metrics["outcome"], "aborted")
        self.assertIn("auv_plant: the simulated state is impossible", metrics["reason"])
        self.assert_no_nan_rows(out)


if __name__ == "__main__":
    unittest.main(argv=m.parse_args(sys.argv))
