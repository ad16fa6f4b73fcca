#!/usr/bin/python3
"""A fleet split over several hosts through one Fast DDS Discovery Server: four network-namespace
"hosts" and the server in a fifth, on a bridge with no multicast route anywhere, every process on
the participant profile auv_participant_discovery_server. Four vehicles on one domain (each in its
partition), and each vehicle's four processes on four different hosts: host i runs vehicle v's
recorder, guidance, MPC or plant by (v + i) mod 4, so every host carries one process of every
vehicle and every link of every loop crosses the bridge. Each vehicle flies its 60 lockstep ticks
bit-identical to its own auv_sim run. Namespaces made and removed by the test; needs root and
fastdds-tools (skipped, saying why, without)."""
import os
import shutil
import subprocess
import sys
import unittest

import missions as m
import netns

PROGRAMS = ["auv_recorder", "auv_guidance", "auv_mpc", "auv_plant"]
HOSTS = ["h1", "h2", "h3", "h4"]
VEHICLES = [1, 2, 3, 4]
TICKS = 60
PORT = 11811


UNAVAILABLE = netns.discovery_server_unavailable()


def host_of(vehicle, program):
    """Where vehicle's program runs: each host one process of each vehicle, each vehicle on all four."""
    return HOSTS[(vehicle - 1 + PROGRAMS.index(program)) % len(HOSTS)]


@unittest.skipIf(UNAVAILABLE, UNAVAILABLE)
class FleetOverHostsThroughOneServer(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.hosts = netns.Hosts(f"auvf{os.getpid()}", ["srv"] + HOSTS, multicast=False)
        cls.dir = m.temp_dir("auv_fleet_hosts_")
        try:
            cls.hosts.build()
            cls.fly()
        except Exception:
            cls.tearDownClass()
            raise

    @classmethod
    def fly(cls):
        cls.mission = m.mission_variant(cls.dir, "cable_tracking_paper", [], name="fleet_hosts", ticks=TICKS)
        server = cls.hosts.address("srv")
        cls.server_log = os.path.join(cls.dir, "server.log")
        cls.hosts.start_discovery_server("srv", PORT, cls.server_log)
        env = dict(os.environ, AUV_DOMAIN_ID=str(m.Context.domain), AUV_PARENT_PID=str(os.getpid()),
                   AUV_PARTICIPANT_PROFILE="auv_participant_discovery_server",
                   AUV_INSECURE="1",  # what is tested is the transport: knowingly without DDS-Security
                   AUV_DISCOVERY_SERVER=f"{server}:{PORT}")
        cls.recorders = {}
        for v in VEHICLES:
            for program in PROGRAMS:
                out = ["--out", cls.out(v)] if program == "auv_recorder" else []
                p = cls.hosts.start(host_of(v, program), program, cls.mission, "--vehicle", str(v), *out, env=env,
                                    log=cls.log(v, program))
                if program == "auv_recorder":
                    cls.recorders[v] = p
        cls.recorder_rc = {v: p.wait(timeout=240) for v, p in cls.recorders.items()}
        cls.server_rx = cls.hosts.rx_packets("srv")

    @classmethod
    def out(cls, vehicle):
        return os.path.join(cls.dir, f"v{vehicle}")

    @classmethod
    def log(cls, vehicle, program):
        return os.path.join(cls.dir, f"v{vehicle}_{program}.log")

    @classmethod
    def tearDownClass(cls):
        cls.hosts.remove()
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_every_host_runs_one_process_of_every_vehicle(self):
        for h in HOSTS:
            self.assertEqual(sorted(v for v in VEHICLES for p in PROGRAMS if host_of(v, p) == h), VEHICLES, h)

    def test_no_namespace_has_a_multicast_route(self):
        for short in ["srv"] + HOSTS:
            routes = self.hosts.routes(short)
            self.assertNotIn("224.0.0.0/4", routes, short)
            self.assertNotIn("default", routes, short)

    def test_every_vehicle_flies_every_tick(self):
        for v in VEHICLES:
            with self.subTest(vehicle=v):
                self.assertEqual(self.recorder_rc[v], m.EXIT_TICK_LIMIT, m.tail(self.log(v, "auv_recorder"), 30))
                metrics = m.read_metrics(self.out(v))
                m.assert_flown_to_its_tick_limit(self, metrics, TICKS)
                self.assertEqual(metrics["incomplete_ticks"], 0)
                self.assertEqual(metrics["discontinuities"], 0)
                # Knowingly without DDS-Security: every process said so, on auv/event too (the
                # recorder hears its own samples only once its reader matched its writer: its log).
                for program in ("auv_plant", "auv_guidance", "auv_mpc"):
                    self.assertGreaterEqual(metrics["events"].get(program + ".insecure", 0), 1, program)
                with open(self.log(v, "auv_recorder")) as f:
                    self.assertIn("warning: participant profile auv_participant_discovery_server carries", f.read())

    def test_each_log_is_bit_identical_to_its_own_auv_sim_run(self):
        for v in VEHICLES:
            with self.subTest(vehicle=v):
                sim = os.path.join(self.dir, f"sim{v}")
                os.makedirs(sim)
                rc = subprocess.run([m.binary("auv_sim"), self.mission, "--vehicle", str(v), "--out", sim, "--quiet"],
                                    timeout=60).returncode
                self.assertEqual(rc, m.EXIT_TICK_LIMIT)
                with open(os.path.join(self.out(v), "log.csv"), "rb") as a, \
                        open(os.path.join(sim, "log.csv"), "rb") as b:
                    self.assertEqual(a.read(), b.read(), f"vehicle {v}: not auv_sim's flight")

    def test_discovery_went_through_the_server(self):
        # The server's host sent packets into the bridge: its answers to the sixteen clients.
        self.assertGreater(self.server_rx, 16 * 5, self.server_rx)


if __name__ == "__main__":
    m.main(sys.argv)
