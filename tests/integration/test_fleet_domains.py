#!/usr/bin/python3
"""A fleet with a DDS domain per vehicle on the lean profile (config/qos/auv_qos.xml,
auv_participant_vehicle: each participant announces itself to 4 ports, not 64): three vehicles on
three domains fly at once through bench/fleet_bench.py, every one to its last tick. It fails if the
profile's reduced discovery loses one of a vehicle's own four processes (the plant then aborts at
its start gate and the log stays empty)."""
import os
import re
import shutil
import subprocess
import sys
import unittest

import missions as m


class FleetDomainPerVehicle(unittest.TestCase):
    def test_three_vehicles_three_domains_lean_profile(self):
        out = m.temp_dir("fleet_domains")
        self.addCleanup(shutil.rmtree, out, ignore_errors=True)
        p = subprocess.run([sys.executable, os.path.join(m.ROOT, "bench", "fleet_bench.py"),
                            "--build-dir", m.Context.build_dir, "--out", out, "--domain", str(m.Context.domain),
                            "--sizes", "3", "--isolation", "domain", "--profile", "auv_participant_vehicle",
                            "--ticks", "60"], capture_output=True, text=True, timeout=300)
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        row = [line for line in p.stdout.splitlines() if line.startswith("| 3 (12) | domain |")]
        self.assertEqual(len(row), 1, p.stdout)
        self.assertIn("| 3/3 |", row[0])
        # Each vehicle's log has its 60 ticks.
        runs = [d for d in os.listdir(out) if os.path.isdir(os.path.join(out, d))]
        self.assertEqual(len(runs), 1, runs)
        for v in (1, 2, 3):
            self.assertEqual(len(m.read_log(os.path.join(out, runs[0], "domain_n3", f"v{v}"))), 60, f"vehicle {v}")
        self.assertTrue(re.search(r"participant profile auv_participant_vehicle", p.stdout), p.stdout)


if __name__ == "__main__":
    m.main(sys.argv)
