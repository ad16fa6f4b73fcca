#!/usr/bin/python3
"""cmake --install into a fresh prefix, then the installed tree run from / (nothing of the source or
build tree in reach): auv_sim flies cable_tracking to goal_reached with the log of the build tree's
auv_sim byte for byte; the installed launcher (auv_run_mission) flies it with the four processes
over DDS, plots included; no installed file names the source or build tree; AUV_CONFIG_DIR points
every program at a site configuration, and only there."""
import json
import os
import shutil
import subprocess
import sys
import unittest

import install_tree
import missions as m

PROGRAMS = ["auv_bridge", "auv_echo", "auv_guidance", "auv_identify", "auv_loop_analysis", "auv_monitor",
            "auv_mpc", "auv_params", "auv_plant", "auv_recorder", "auv_sim", "auv_vehicle_emulator"]


def metrics(out):
    with open(os.path.join(out, "metrics.json")) as f:
        return json.load(f)


def same_bytes(a, b):
    with open(a, "rb") as fa, open(b, "rb") as fb:
        return fa.read() == fb.read()


class InstallPrefixRun(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = m.temp_dir("auv_install_")
        cls.prefix = os.path.join(cls.tmp, "prefix")
        cls.installed = install_tree.install(cls.prefix)
        cls.env = install_tree.env_without_site_config()
        # The reference: the build tree's auv_sim (the same code, not installed).
        cls.reference = os.path.join(cls.tmp, "reference")
        cls.reference_run = subprocess.run([m.binary("auv_sim"), "cable_tracking", "--out", cls.reference, "--quiet"],
                                           capture_output=True, text=True, timeout=300, env=cls.env)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def bin(self, name):
        return os.path.join(self.prefix, "bin", name)

    def run_installed(self, args, env=None, timeout=300):
        return subprocess.run(args, cwd="/", capture_output=True, text=True, timeout=timeout,
                              env=env if env is not None else self.env)

    def test_installs_every_program_the_config_and_the_units(self):
        self.assertEqual(self.installed.returncode, 0, self.installed.stdout[-2000:] + self.installed.stderr[-2000:])
        for p in PROGRAMS:
            self.assertTrue(os.access(self.bin(p), os.X_OK), p)
        self.assertTrue(os.access(self.bin("auv_run_mission"), os.X_OK))
        share = os.path.join(self.prefix, "share", "auv")
        for f in ["config/missions/cable_tracking.yaml", "config/qos/auv_qos.xml", "config/bridge/udp.yaml",
                  "config/vehicles/nps_auv.yaml", "scripts/run_mission.sh", "scripts/plot_mission.py",
                  "scripts/lib/log_tail.py", "scripts/lib/mission_outcome.py"]:
            self.assertTrue(os.path.isfile(os.path.join(share, f)), f)
        self.assertFalse(os.path.exists(os.path.join(share, "config", "systemd")), "unit templates are not config")
        units = os.path.join(self.prefix, "lib", "systemd", "system")
        for u in ["auv-recorder@.service", "auv-guidance@.service", "auv-mpc@.service", "auv-plant@.service",
                  "auv-bridge@.service", "auv-vehicle@.target"]:
            self.assertTrue(os.path.isfile(os.path.join(units, u)), u)
        with open(os.path.join(units, "auv-plant@.service")) as f:
            self.assertIn("ExecStart=" + self.bin("auv_plant") + " ", f.read())

    def test_no_installed_file_names_the_source_or_build_tree(self):
        if install_tree.sanitized_build():
            self.skipTest("a sanitizer build (AUV_SANITIZE) is not for installing: AddressSanitizer keeps each "
                          "source file's absolute path in the program, whatever -ffile-prefix-map says")
        self.assertEqual(self.installed.returncode, 0)
        found = install_tree.files_naming(self.prefix, install_tree.machine_paths())
        self.assertEqual(found, [], "installed files that name this machine's source or build tree")

    def test_auv_sim_flies_from_the_root_directory(self):
        self.assertEqual(self.reference_run.returncode, 0, self.reference_run.stderr[-2000:])
        out = os.path.join(self.tmp, "sim")
        r = self.run_installed([self.bin("auv_sim"), "cable_tracking", "--out", out, "--quiet"])
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        self.assertEqual(metrics(out)["outcome"], "goal_reached")
        for f in ["log.csv", "events.csv"]:
            self.assertTrue(same_bytes(os.path.join(out, f), os.path.join(self.reference, f)), f)

    def test_installed_launcher_flies_the_processes_from_the_root_directory(self):
        out = os.path.join(self.tmp, "run")
        r = self.run_installed([self.bin("auv_run_mission"), "cable_tracking", "--out", out,
                                "--domain", str(m.Context.domain)], timeout=400)
        self.assertEqual(r.returncode, 0, r.stderr[-3000:])
        self.assertIn("cable_tracking: outcome goal_reached", r.stderr.strip().splitlines()[-1])
        self.assertEqual(metrics(out)["outcome"], "goal_reached")
        self.assertTrue(os.path.getsize(os.path.join(out, "trajectory.png")) > 0)
        # The distributed lockstep flight reproduces auv_sim's log bit for bit, installed too.
        self.assertEqual(self.reference_run.returncode, 0)
        self.assertTrue(same_bytes(os.path.join(out, "log.csv"), os.path.join(self.reference, "log.csv")))

    def test_site_config_is_the_only_place_when_set(self):
        site = os.path.join(self.tmp, "site")
        shutil.copytree(os.path.join(self.prefix, "share", "auv", "config"), site)
        shutil.copy(os.path.join(site, "missions", "cable_tracking_paper.yaml"),
                    os.path.join(site, "missions", "site_only.yaml"))
        out = os.path.join(self.tmp, "site_run")
        r = self.run_installed([self.bin("auv_sim"), "site_only", "--out", out, "--quiet"],
                               env=dict(self.env, AUV_CONFIG_DIR=site))
        self.assertEqual(r.returncode, m.EXIT_TICK_LIMIT, r.stderr[-2000:])  # the paper's 300 ticks
        self.assertEqual(metrics(out)["ticks"], 300)
        # Without the override the installed tree has no such mission.
        r = self.run_installed([self.bin("auv_sim"), "site_only", "--out", out + "2", "--quiet"])
        self.assertEqual(r.returncode, 2)
        self.assertIn("no mission named 'site_only'", r.stderr)
        # An override that is not there is an error, not a fall back to the shipped files.
        r = self.run_installed([self.bin("auv_sim"), "cable_tracking", "--out", out + "3", "--quiet"],
                               env=dict(self.env, AUV_CONFIG_DIR=os.path.join(self.tmp, "nowhere")))
        self.assertEqual(r.returncode, 2)
        self.assertIn("AUV_CONFIG_DIR=" + os.path.join(self.tmp, "nowhere") + " is not a folder", r.stderr)


if __name__ == "__main__":
    m.main(sys.argv)
