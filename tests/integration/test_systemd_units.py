#!/usr/bin/python3
"""The vehicle computer's systemd units, as cmake --install writes them into a prefix: systemd-analyze
verify accepts every one (instanced for vehicle 1: no warning, every ExecStart executable), and the
restart policy respects the programs' exit codes: a crash restarts a process, a refusal (5), a bad
configuration (2) or a mission over (3, 4) does not, and the recorder is never restarted. Skipped,
saying why, where systemd-analyze is not installed."""
import os
import re
import shutil
import subprocess
import sys
import unittest

import install_tree
import missions as m

UNITS = ["auv-recorder@.service", "auv-guidance@.service", "auv-mpc@.service", "auv-plant@.service",
         "auv-bridge@.service", "auv-vehicle@.target"]
RESTARTED = ["auv-guidance@.service", "auv-mpc@.service", "auv-plant@.service", "auv-bridge@.service"]
SYSTEMD_ANALYZE = shutil.which("systemd-analyze")


def directives(path):
    """key -> [values] of a unit file (comments and sections dropped)."""
    out = {}
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line[0] in "#;[" or "=" not in line:
                continue
            k, v = line.split("=", 1)
            out.setdefault(k, []).append(v)
    return out


class SystemdUnits(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = m.temp_dir("auv_units_")
        cls.prefix = os.path.join(cls.tmp, "prefix")
        cls.installed = install_tree.install(cls.prefix)
        cls.units = os.path.join(cls.prefix, "lib", "systemd", "system")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def unit(self, name):
        return directives(os.path.join(self.units, name))

    @unittest.skipUnless(SYSTEMD_ANALYZE, "systemd-analyze is not installed (Debian package systemd; "
                         "scripts/bootstrap.sh --tests installs it)")
    def test_systemd_analyze_verifies_every_unit(self):
        self.assertEqual(self.installed.returncode, 0, self.installed.stderr[-2000:])
        instances = [os.path.join(self.units, u.replace("@.", "@1.")) for u in UNITS]
        env = dict(os.environ, SYSTEMD_UNIT_PATH=self.units + ":")
        r = subprocess.run([SYSTEMD_ANALYZE, "verify", "--man=no", *instances], capture_output=True, text=True,
                           timeout=60, env=env)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertEqual((r.stdout + r.stderr).strip(), "", "systemd-analyze verify warned")

    def test_a_verify_that_fails_is_seen(self):
        """The check above can fail: a unit naming a missing program and a bad value is rejected."""
        if not SYSTEMD_ANALYZE:
            self.skipTest("systemd-analyze is not installed (Debian package systemd)")
        bad = os.path.join(self.tmp, "bad")
        os.makedirs(bad)
        with open(os.path.join(self.units, "auv-mpc@.service")) as f:
            text = f.read().replace("/bin/auv_mpc", "/bin/auv_no_such_program")
        with open(os.path.join(bad, "auv-bad@.service"), "w") as f:
            f.write(re.sub(r"(?m)^Restart=on-failure$", "Restart=sometimes", text))
        r = subprocess.run([SYSTEMD_ANALYZE, "verify", "--man=no", os.path.join(bad, "auv-bad@1.service")],
                           capture_output=True, text=True, timeout=60, env=dict(os.environ, SYSTEMD_UNIT_PATH=bad + ":"))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("auv_no_such_program", r.stdout + r.stderr)

    def test_restart_policy_respects_the_exit_codes(self):
        self.assertEqual(self.installed.returncode, 0)
        for u in RESTARTED:
            d = self.unit(u)
            self.assertEqual(d["Restart"], ["on-failure"], u)
            self.assertEqual(set(d["RestartPreventExitStatus"][0].split()), {"2", "3", "4", "5"}, u)
            self.assertIn("auv-recorder@%i.service", d["BindsTo"], u)
        self.assertEqual(self.unit("auv-recorder@.service")["Restart"], ["no"])

    def test_logs_go_to_the_journal_and_each_process_serves_its_vehicle(self):
        self.assertEqual(self.installed.returncode, 0)
        for u in UNITS[:-1]:
            d = self.unit(u)
            self.assertEqual(d["StandardOutput"], ["journal"], u)
            self.assertEqual(d["StandardError"], ["journal"], u)
            self.assertIn("--vehicle %i", d["ExecStart"][0], u)
            self.assertTrue(d["ExecStart"][0].startswith(os.path.join(self.prefix, "bin", "auv_")), u)
        target = self.unit("auv-vehicle@.target")
        self.assertEqual(target["Wants"][0].split(),
                         ["auv-recorder@%i.service", "auv-guidance@%i.service", "auv-mpc@%i.service"])
        self.assertIn("auv-bridge@%i.service", self.unit("auv-plant@.service")["Conflicts"])


if __name__ == "__main__":
    m.main(sys.argv)
