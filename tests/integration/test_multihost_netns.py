#!/usr/bin/python3
"""The multi-host layout, on one machine: recorder, guidance, MPC and plant each in a network
namespace of its own (four "hosts" on a bridge inside a fifth namespace), with the opt-in
auv_participant_network QoS profile (UDP, multicast discovery, no shared memory). The mission must
complete over the veth links, with the same log as auv_sim. The test creates every namespace it uses
and removes them all, whatever happens; nothing touches the host's own interfaces. Needs root."""
import os
import shutil
import subprocess
import sys
import unittest

import missions as m

NODES = [("rec", "auv_recorder"), ("gui", "auv_guidance"), ("mpc", "auv_mpc"), ("pla", "auv_plant")]
MISSION = "cable_tracking_paper"


def ip(*args):
    subprocess.run(["ip", *args], check=True, capture_output=True, text=True, timeout=30)


def netns_unavailable():
    """Why network namespaces cannot be made here (None when they can): root is not enough inside an
    unprivileged container."""
    if os.geteuid() != 0:
        return "needs root to create network namespaces (ip netns)"
    if not shutil.which("ip"):
        return "needs iproute2 (ip)"
    probe = f"auvprobe{os.getpid()}"
    made = subprocess.run(["ip", "netns", "add", probe], capture_output=True, text=True, timeout=30)
    if made.returncode != 0:
        return "cannot create a network namespace here: " + made.stderr.strip()
    subprocess.run(["ip", "netns", "del", probe], capture_output=True, timeout=30)
    return None


UNAVAILABLE = netns_unavailable()


@unittest.skipIf(UNAVAILABLE, UNAVAILABLE)
class MultiHostOverNetworkNamespaces(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.prefix = f"auvt{os.getpid()}"
        cls.namespaces = []
        cls.dir = m.temp_dir("auv_netns_")
        cls.procs = []
        try:
            cls.build_network()
            cls.fly()
        except Exception:
            cls.tearDownClass()
            raise

    @classmethod
    def build_network(cls):
        hub = cls.prefix + "hub"
        ip("netns", "add", hub)
        cls.namespaces.append(hub)
        ip("-n", hub, "link", "add", "br0", "type", "bridge")
        ip("-n", hub, "link", "set", "br0", "up")
        for i, (short, _) in enumerate(NODES, start=1):
            ns, inner, outer = cls.prefix + short, f"v{cls.prefix}{short}", f"h{cls.prefix}{short}"
            ip("netns", "add", ns)
            cls.namespaces.append(ns)
            ip("link", "add", inner, "type", "veth", "peer", "name", outer)
            ip("link", "set", inner, "netns", ns)
            ip("link", "set", outer, "netns", hub)
            ip("-n", hub, "link", "set", outer, "master", "br0", "up")
            ip("-n", ns, "addr", "add", f"10.77.0.{i}/24", "dev", inner)
            ip("-n", ns, "link", "set", inner, "up")
            ip("-n", ns, "link", "set", "lo", "up")
            ip("-n", ns, "route", "add", "224.0.0.0/4", "dev", inner)  # DDS discovery multicast

    @classmethod
    def fly(cls):
        cls.out = os.path.join(cls.dir, "out")
        env = dict(os.environ, AUV_DOMAIN_ID=str(m.Context.domain), AUV_PARTICIPANT_PROFILE="auv_participant_network",
                   AUV_PARENT_PID=str(os.getpid()))
        for short, name in NODES:
            cmd = ["ip", "netns", "exec", cls.prefix + short, m.binary(name), MISSION]
            if name == "auv_recorder":
                cmd += ["--out", cls.out]
            log = open(os.path.join(cls.dir, name + ".log"), "w")
            cls.procs.append((name, subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT)))
        recorder = cls.procs[0][1]
        cls.recorder_rc = recorder.wait(timeout=120)
        cls.counters = {short: cls.rx_packets(short) for short, _ in NODES}

    @classmethod
    def rx_packets(cls, short):
        out = subprocess.run(["ip", "-n", cls.prefix + "hub", "-s", "link", "show", f"h{cls.prefix}{short}"],
                             capture_output=True, text=True, check=True).stdout.splitlines()
        rx = next(i for i, line in enumerate(out) if line.strip().startswith("RX:"))
        return int(out[rx + 1].split()[1])

    @classmethod
    def tearDownClass(cls):
        for _, p in cls.procs:  # only the processes this test started, by PID
            if p.poll() is None:
                p.terminate()
        for _, p in cls.procs:
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(timeout=10)
        for ns in reversed(cls.namespaces):
            subprocess.run(["ip", "netns", "del", ns], capture_output=True, timeout=30)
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
        sim_out = os.path.join(self.dir, "sim")
        os.makedirs(sim_out)
        sim = subprocess.run([m.binary("auv_sim"), MISSION, "--out", sim_out, "--quiet"], timeout=60)
        self.assertEqual(sim.returncode, m.EXIT_TICK_LIMIT)
        with open(os.path.join(self.out, "log.csv"), "rb") as a, open(os.path.join(sim_out, "log.csv"), "rb") as b:
            self.assertEqual(a.read(), b.read())


if __name__ == "__main__":
    m.main(sys.argv)
