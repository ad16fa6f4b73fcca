#!/usr/bin/python3
"""Several vehicles on one DDS domain (issue 10), each isolated by its partition:
- the shipped fleet of three (scripts/run_fleet.sh, lockstep, at once): every vehicle reaches its
  goal and each log is bit-identical to its own auv_sim run (same mission, vehicle id and start);
- two launches of the same mission in the same place with different vehicle ids, at once: both
  logs bit-identical to auv_sim (neither hears the other);
- a second launch for a vehicle already flying: refused before it starts anything (exit 5, naming
  who serves the vehicle), and the first flight goes on untouched."""
import os
import re
import shutil
import subprocess
import sys
import unittest

import missions as m

EXIT_REFUSED = 5
FLEET = os.path.join(m.ROOT, "config", "fleets", "three_vehicles.yaml")
DOMAINS_PER_VEHICLE = 123


def sim_log(mission, out, *extra):
    p = subprocess.run([m.binary("auv_sim"), mission, "--out", out, "--quiet", *extra], capture_output=True,
                       text=True, timeout=120)
    with open(os.path.join(out, "log.csv"), "rb") as f:
        return p.returncode, f.read()


def flown_log(out):
    with open(os.path.join(out, "log.csv"), "rb") as f:
        return f.read()


class Fleet(unittest.TestCase):
    def setUp(self):
        self.dir = m.temp_dir("auv_fleet_")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def test_three_vehicles_at_once_each_as_auv_sim(self):
        self.fly_fleet_each_as_auv_sim(m.Context.domain, [], f"on DDS domain {m.Context.domain}")

    def test_a_domain_per_vehicle_each_as_auv_sim(self):
        # Vehicle i on domain N + i with the lean profile: the same flights, bit for bit. Domains
        # 123..125 (tests/integration/CMakeLists.txt), not this test's own and the two after it.
        self.fly_fleet_each_as_auv_sim(DOMAINS_PER_VEHICLE, ["--domain-per-vehicle"],
                                       f"on DDS domains {DOMAINS_PER_VEHICLE}..{DOMAINS_PER_VEHICLE + 2} (one each, "
                                       "profile auv_participant_vehicle)")

    def fly_fleet_each_as_auv_sim(self, domain, extra, where):
        out = os.path.join(self.dir, "fleet")
        p = subprocess.run([os.path.join(m.ROOT, "scripts", "run_fleet.sh"), FLEET, "--no-build", "--build-dir",
                            m.Context.build_dir, "--domain", str(domain), "--out", out, "--no-plots", *extra],
                           capture_output=True, text=True, timeout=600)
        self.assertEqual(p.returncode, 0, p.stderr[-3000:])
        self.assertIn(where, p.stderr)
        self.assertIn("3/3 vehicles reached their goal", p.stderr)
        with open(FLEET) as f:
            text = f.read()
        vehicles = re.findall(r"- name: (\w+)\n\s+id: (\d+)\n\s+mission: (\w+)(?:\n\s+start: \{x_m: ([-\d.]+), y_m: ([-\d.]+), psi_deg: ([-\d.]+)\})?", text)
        self.assertEqual(len(vehicles), 3)
        for name, vid, mission, *start in vehicles:
            extra = ["--vehicle", vid] + (["--start", ",".join(start)] if start[0] else [])
            rc, single = sim_log(mission, os.path.join(self.dir, "sim_" + name), *extra)
            self.assertEqual(rc, m.EXIT_GOAL_REACHED, name)
            self.assertEqual(flown_log(os.path.join(out, name)), single, f"{name}: not auv_sim's flight")
            self.assertEqual(m.read_metrics(os.path.join(out, name))["discontinuities"], 0)

    def test_two_vehicles_flying_the_same_mission_in_the_same_place_never_hear_each_other(self):
        runs = {}
        for vid in (1, 2):
            out = os.path.join(self.dir, f"v{vid}")
            runs[vid] = (out, subprocess.Popen(m.launcher_command("cable_tracking", out, "--vehicle", str(vid)),
                                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True))
        rc, single = sim_log("cable_tracking", os.path.join(self.dir, "sim"))
        self.assertEqual(rc, m.EXIT_GOAL_REACHED)
        for vid, (out, p) in runs.items():
            _, err = p.communicate(timeout=300)
            self.assertEqual(p.returncode, m.EXIT_GOAL_REACHED, err[-2000:])
            self.assertEqual(flown_log(out), single, f"vehicle {vid}")
            metrics = m.read_metrics(out)
            self.assertEqual(metrics["processes"]["auv_plant"]["second_writer_commands"], 0)
            self.assertEqual(metrics["processes"]["auv_recorder"]["foreign_samples"], 0)

    def test_a_second_launch_of_a_flying_vehicle_is_refused(self):
        mission = m.mission_variant(self.dir, "cable_tracking", [("  clock: lockstep ", "  clock: realtime ")],
                                    name="refused", ticks=24)
        first_out, second_out = os.path.join(self.dir, "first"), os.path.join(self.dir, "second")
        first = subprocess.Popen(m.launcher_command(mission, first_out), stdout=subprocess.DEVNULL,
                                 stderr=subprocess.PIPE, text=True)
        try:
            self.assertTrue(m.wait_for(lambda: m.rows_in(os.path.join(first_out, "log.csv")) >= 2, timeout=30),
                            "the first launch did not start flying")
            second = m.run_mission(mission, second_out, timeout=60)
            self.assertEqual(second.returncode, EXIT_REFUSED, second.stderr[-2000:])
            self.assertIn("is already served", second.stderr)
            self.assertRegex(second.stderr, r"served on DDS domain \d+ by auv_(plant|guidance|mpc) \(pid \d+")
            self.assertFalse(os.path.exists(os.path.join(second_out, "log.csv")), "the refused launch started processes")
            _, err = first.communicate(timeout=120)
        finally:
            if first.poll() is None:
                first.kill()
        self.assertEqual(first.returncode, m.EXIT_TICK_LIMIT, err[-2000:])  # 24 ticks: short of the goal
        metrics = m.read_metrics(first_out)
        m.assert_flown_to_its_tick_limit(self, metrics, 24)
        self.assertEqual(metrics["discontinuities"], 0)
        self.assertEqual(metrics["processes"]["auv_plant"]["second_writer_commands"], 0)


if __name__ == "__main__":
    m.main(sys.argv)
