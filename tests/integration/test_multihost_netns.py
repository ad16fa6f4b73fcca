#!/usr/bin/python3
"""The multi-host layout, on one machine: recorder, guidance, MPC and plant each in a network
namespace of its own (four "hosts" on a bridge inside a fifth namespace), with the opt-in
auv_participant_network QoS profile (UDP, multicast discovery, no shared memory), secure as that
profile must be: with DDS-Security credentials (scripts/make_security.sh). The mission must complete
over the veth links, with the same log as auv_sim. Without credentials a node refuses the profile
(exit 2, naming what to give) unless told --insecure, which it then says. The test creates every
namespace it uses and removes them all, whatever happens; nothing touches the host's own interfaces.
Needs root."""
import os
import shutil
import subprocess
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
        creds = os.path.join(cls.dir, "credentials")
        subprocess.run([os.path.join(m.ROOT, "scripts", "make_security.sh"), creds], check=True, capture_output=True,
                       timeout=60)
        env = dict(os.environ, AUV_DOMAIN_ID=str(m.Context.domain), AUV_PARTICIPANT_PROFILE="auv_participant_network",
                   AUV_SECURITY_DIR=creds, AUV_PARENT_PID=str(os.getpid()))
        env.pop("AUV_INSECURE", None)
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

    def test_without_credentials_the_profile_is_refused_unless_insecure_is_said(self):
        # Before any DDS entity (auv_mpc --check stops after the configuration and its GA budget).
        env = dict(os.environ, AUV_PARTICIPANT_PROFILE="auv_participant_network")
        for k in ("AUV_SECURITY_DIR", "AUV_INSECURE"):
            env.pop(k, None)
        refused = subprocess.run([m.binary("auv_mpc"), MISSION, "--check"], env=env, capture_output=True, text=True,
                                 timeout=60)
        self.assertEqual(refused.returncode, 2, refused.stderr)
        self.assertIn("auv_participant_network leaves this host", refused.stderr)
        self.assertIn("--security-dir", refused.stderr)
        self.assertIn("--insecure", refused.stderr)
        for how in (["--insecure"], []):
            run_env = dict(env, AUV_INSECURE="1") if not how else env
            said = subprocess.run([m.binary("auv_mpc"), MISSION, "--check", *how], env=run_env, capture_output=True,
                                  text=True, timeout=60)
            self.assertEqual(said.returncode, 0, said.stderr)
            self.assertIn("warning: participant profile auv_participant_network carries the vehicle's control loop "
                          "off this host without DDS-Security", said.stderr)


if __name__ == "__main__":
    m.main(sys.argv)
