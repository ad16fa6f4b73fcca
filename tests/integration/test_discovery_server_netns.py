#!/usr/bin/python3
"""Discovery without multicast: a Fast DDS Discovery Server (fast-discovery-server, fastdds-tools) in
a network namespace of its own, and recorder, guidance, MPC and plant each in another, on a bridge
with no multicast route anywhere; every process uses the participant profile
auv_participant_discovery_server with AUV_DISCOVERY_SERVER pointing at the server's address. The
300-tick mission flies every tick (its normal end is the tick limit, exit 3), bit-identical to
auv_sim. Namespaces made and removed by the test; needs root and fastdds-tools."""
import os
import shutil
import sys
import unittest

import missions as m
import netns

NODES = [("rec", "auv_recorder"), ("gui", "auv_guidance"), ("mpc", "auv_mpc"), ("pla", "auv_plant")]
MISSION = "cable_tracking_paper"
PORT = 11811


UNAVAILABLE = netns.discovery_server_unavailable()


@unittest.skipIf(UNAVAILABLE, UNAVAILABLE)
class DiscoveryServerWithoutMulticast(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.hosts = netns.Hosts(f"auvd{os.getpid()}", ["srv"] + [short for short, _ in NODES], multicast=False)
        cls.dir = m.temp_dir("auv_dserver_")
        try:
            cls.hosts.build()
            cls.fly()
        except Exception:
            cls.tearDownClass()
            raise

    @classmethod
    def fly(cls):
        server = cls.hosts.address("srv")
        env = dict(os.environ, AUV_DOMAIN_ID=str(m.Context.domain), AUV_PARENT_PID=str(os.getpid()),
                   AUV_PARTICIPANT_PROFILE="auv_participant_discovery_server",
                   AUV_INSECURE="1",  # what is tested is the transport: knowingly without DDS-Security
                   AUV_DISCOVERY_SERVER=f"{server}:{PORT}")
        # The control: the same processes before the server runs find nobody (no multicast, and a
        # client talks to its servers only), so the plant gives up at its start-up timeout.
        cls.control_log = os.path.join(cls.dir, "control_auv_plant.log")
        control = [cls.hosts.start(short, name, MISSION, "--startup-timeout", "3",
                                   *(["--out", os.path.join(cls.dir, "control")] if name == "auv_recorder" else []),
                                   env=env, log=os.path.join(cls.dir, "control_" + name + ".log"))
                   for short, name in NODES]
        cls.control_plant_rc = control[3].wait(timeout=60)
        for p in control:
            if p.poll() is None:
                p.terminate()
            p.wait(timeout=30)
        cls.server_log = os.path.join(cls.dir, "server.log")
        cls.server = cls.hosts.start_discovery_server("srv", PORT, cls.server_log)
        cls.out = os.path.join(cls.dir, "out")
        procs = [cls.hosts.start(short, name, MISSION, *(["--out", cls.out] if name == "auv_recorder" else []),
                                 env=env, log=os.path.join(cls.dir, name + ".log"))
                 for short, name in NODES]
        cls.recorder_rc = procs[0].wait(timeout=120)
        cls.server_rx = cls.hosts.rx_packets("srv")

    @classmethod
    def tearDownClass(cls):
        cls.hosts.remove()
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_no_namespace_has_a_multicast_route(self):
        for short in ["srv"] + [s for s, _ in NODES]:
            routes = self.hosts.routes(short)
            self.assertNotIn("224.0.0.0/4", routes, short)
            self.assertNotIn("default", routes, short)

    def test_mission_flies_every_tick(self):
        self.assertEqual(self.recorder_rc, m.EXIT_TICK_LIMIT, open(os.path.join(self.dir, "auv_recorder.log")).read())
        metrics = m.read_metrics(self.out)
        m.assert_flown_to_its_tick_limit(self, metrics, 300)
        self.assertEqual(metrics["incomplete_ticks"], 0)

    def test_without_the_server_nobody_is_discovered(self):
        log = open(self.control_log).read()
        self.assertEqual(self.control_plant_rc, m.EXIT_ABORTED, log)
        self.assertIn("missing: ", log)

    def test_discovery_went_through_the_server(self):
        # The server's host sent packets into the bridge (its answers to the four clients).
        self.assertGreater(self.server_rx, 20, self.server_rx)

    def test_log_is_bit_identical_to_auv_sim(self):
        m.assert_log_equals_auv_sim(self, MISSION, self.out, self.dir, m.EXIT_TICK_LIMIT)


if __name__ == "__main__":
    m.main(sys.argv)
