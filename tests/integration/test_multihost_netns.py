#!/usr/bin/python3
"""The multi-host layout, on one machine: recorder, guidance, MPC and plant each in a network
namespace of its own (four "hosts" on a bridge inside a fifth namespace), with the opt-in
auv_participant_network QoS profile (UDP, multicast discovery, no shared memory). The mission must
complete over the veth links, with the same log as auv_sim. The test creates every namespace it uses
and removes them all, whatever happens; nothing touches the host's own interfaces. Needs root."""
import os
import shutil
import sys
import unittest

import missions as m
import netns

NODES = [("rec", "auv_recorder"), ("gui", "auv_guidance"), ("mpc", "auv_mpc"), ("pla", "auv_plant")]
MISSION = "cable_tracking_paper"


UNAVAILABLE = netns.unavailable()


@unittest.skipIf(UNAVAILABLE, UNAVAILABLE)
class MultiHostOverNetworkNamespaces(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.hosts = netns.Hosts(f"auvt{os.getpid()}", [short for short, _ in NODES])
        cls.dir = m.temp_dir("auv_netns_")
        try:
            cls.hosts.build()
            cls.fly()
        except Exception:
            cls.tearDownClass()
            raise

    @classmethod
    def fly(cls):
        cls.out = os.path.join(cls.dir, "out")
        env = dict(os.environ, AUV_DOMAIN_ID=str(m.Context.domain), AUV_PARTICIPANT_PROFILE="auv_participant_network",
                   AUV_PARENT_PID=str(os.getpid()))
        procs = [cls.hosts.start(short, name, MISSION, *(["--out", cls.out] if name == "auv_recorder" else []),
                                 env=env, log=os.path.join(cls.dir, name + ".log"))
                 for short, name in NODES]
        cls.recorder_rc = procs[0].wait(timeout=120)
        cls.counters = {short: cls.hosts.rx_packets(short) for short, _ in NODES}

    @classmethod
    def tearDownClass(cls):
        cls.hosts.remove()
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_mission_completes_across_the_namespaces(self):
        self.assertEqual(self.recorder_rc, m.EXIT_TICK_LIMIT)
        metrics = m.read_metrics(self.out)
        m.assert_flown_to_its_tick_limit(self, metrics, 300)
        self.assertEqual(metrics["incomplete_ticks"], 0)

    def test_every_process_talked_over_its_link(self):
        # Each "host" sent packets into the bridge: the data really crossed the network, not shared
        # memory. The writers send at least a sample a tick (300 ticks); the recorder, which only
        # reads, sends discovery and acknowledgments.
        for short, count in self.counters.items():
            self.assertGreater(count, 50 if short == "rec" else 300, f"{short}: {count} packets")

    def test_log_is_bit_identical_to_auv_sim(self):
        m.assert_log_equals_auv_sim(self, MISSION, self.out, self.dir, m.EXIT_TICK_LIMIT)


if __name__ == "__main__":
    m.main(sys.argv)
