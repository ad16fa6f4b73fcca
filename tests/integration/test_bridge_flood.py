#!/usr/bin/python3
"""A flood on auv_bridge's vehicle link (issue 9): auv_vehicle_emulator sends 50 000 junk datagrams/s
for 10 s from the vehicle's own UDP socket, interleaved with its valid sentences, during a 40-tick
realtime mission flown through the launcher (--plant bridge), with authentication on and off.

The link must never count as lost, the vehicle must get every tick's demand, the mission must
fly every tick (launcher exit 3, the tick limit of a short mission; metrics.json counting alike;
every row in log.csv, none flagged), every junk datagram must be read and counted as dropped, or
counted as dropped by the kernel, and the bridge's CPU over the flood (utime + stime from
/proc/<pid>/stat of the launcher's child auv_bridge) must stay below CPU_BOUND of one core.
    /usr/bin/python3 tests/integration/test_bridge_flood.py --build-dir DIR [--domain N] [unittest args]
"""
import os
import re
import shutil
import subprocess
import sys
import time
import unittest

import bridge_link as bl
import missions as m

TICKS = 40
RATE, SECONDS, FROM_TICK = 50000, 10, 5
# The bridge's CPU over the 10 s flood, as a fraction of one core: measured here at 0.068-0.082
# with a key and 0.127-0.150 without (a quarter of the junk is well formed and reaches the sequence
# rules), on two cores shared with the emulator's flood, the DDS nodes, the kernel's loopback and
# another build. 0.5 leaves 3x room for a loaded machine and fails a reader that spins (1.0).
CPU_BOUND = 0.5
# A flood is a flood well below the rate asked for: the emulator's thread sends less than RATE when
# the machine is busy (27 700-29 900/s measured beside two busy cores and three builds). 10 000/s
# is still 5 000 times the vehicle's own sentences; the counts are checked on what was sent.
MIN_RATE = 10000


def cpu_seconds(pid):
    with open("/proc/%d/stat" % pid) as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")  # utime + stime


class LinkFlood(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        for p in ("bridge/auv_bridge", "vehicle_emulator/auv_vehicle_emulator"):
            if not os.access(os.path.join(m.Context.build_dir, "services", p), os.X_OK):
                raise unittest.SkipTest(p + " is not built in " + m.Context.build_dir)
        cls.tmp = m.temp_dir("auv_bridge_flood_")
        cls.mission = m.mission_variant(cls.tmp, "cable_tracking_paper", [("clock: lockstep", "clock: realtime")],
                                        name="flood_rt", ticks=TICKS)

    @classmethod
    def tearDownClass(cls):
        if hasattr(cls, "tmp") and not os.environ.get("AUV_KEEP_TEST_OUTPUT"):
            shutil.rmtree(cls.tmp, ignore_errors=True)

    def fly_through_a_flood(self, name, key):
        out = os.path.join(self.tmp, name)
        os.makedirs(out, exist_ok=True)
        link = bl.write_udp_link(out)
        options = bl.bridge_options(link, key, ["--flood", "%d:%d@%d" % (RATE, SECONDS, FROM_TICK)])
        launcher = subprocess.Popen(m.launcher_command(self.mission, out, *options), stdout=subprocess.PIPE,
                                    stderr=subprocess.PIPE, text=True)
        try:
            emulator_log = lambda: bl.log_of(out, "auv_vehicle_emulator")
            bridge = m.wait_for(lambda: [p for p in m.children_of(launcher.pid) if comm(p) == "auv_bridge"], 30)
            self.assertTrue(bridge, "no auv_bridge under the launcher")
            bridge = bridge[0]
            self.assertTrue(m.wait_for(lambda: "flood: sending" in emulator_log(), 60, interval=0.01), "no flood")
            cpu0, t0 = cpu_seconds(bridge), time.monotonic()
            self.assertTrue(m.wait_for(lambda: "flood: sent" in emulator_log(), SECONDS + 30, interval=0.01),
                            "the flood did not end")
            cpu1, t1 = cpu_seconds(bridge), time.monotonic()
            stdout, stderr = launcher.communicate(timeout=TICKS * 0.5 + 120)
        finally:
            if launcher.poll() is None:
                launcher.terminate()  # the launcher stops what it started
                launcher.wait(timeout=30)
        cpu = (cpu1 - cpu0) / (t1 - t0)
        sent = re.search(r"flood: sent (\d+) datagrams in ([\d.]+) s \(([\d.]+) datagrams/s\)", emulator_log())
        print("\n%s: bridge CPU %.3f of a core over %.2f s of flood, %s datagrams at %s/s" %
              (name, cpu, t1 - t0, sent.group(1), sent.group(3)), file=sys.stderr)
        self.assertEqual(launcher.returncode, m.EXIT_TICK_LIMIT, stderr[-3000:])  # flown to its end, short of the goal
        return out, bl.summary(bl.log_of(out, "auv_bridge")), int(sent.group(1)), float(sent.group(3)), cpu

    def check(self, name, key):
        out, counts, sent, rate, cpu = self.fly_through_a_flood(name, key)
        print("%s: %d of the flood's datagrams dropped by the kernel" % (name, counts["kernel_dropped"]), file=sys.stderr)
        self.assertGreaterEqual(rate, MIN_RATE, "the flood's rate")
        self.assertEqual(counts["link_lost"], 0, counts)
        self.assertEqual(counts["ticks_answered"], TICKS, counts)
        self.assertIn("%d ticks flown, %d demands applied (0 failsafe), 0 ticks without a demand" % (TICKS, TICKS),
                      bl.log_of(out, "auv_vehicle_emulator"))
        m.assert_flown_to_its_tick_limit(self, m.read_metrics(out), TICKS)
        bl.assert_metrics_show(self, out, counts)
        rows = m.read_log(out)
        self.assertEqual([int(r["seq"]) for r in rows], list(range(TICKS)), "every tick in log.csv")
        for r in rows:
            self.assertEqual(int(r["status"]) & (bl.STATUS_LINK_LOST | bl.STATUS_FAILSAFE_RUDDER | bl.STATUS_IMPLAUSIBLE),
                             0, "status at seq " + r["seq"])
            self.assertEqual(r["missing"], "0", "samples missing at seq " + r["seq"])
        # Every junk datagram accounted for: read and dropped as junk (with a key, a well-formed junk
        # line is unauthenticated; without, those of far-future ticks reach the sequence rules as
        # future_seq, or the pump's full queue as overflowed when the main loop falls behind), or
        # dropped by the kernel on a full receive buffer and counted so (SO_RXQ_OVFL). How many of
        # each depends on how busy the machine is (beside two busy cores and three builds: 6015
        # kernel drops, 1239 overflowed of 382 483), that each one is counted does not. Every tick
        # flown (above) shows no vehicle sentence was among them.
        self.assertEqual(counts["dropped_total"] + counts["future_seq"] + counts["overflowed"] + counts["kernel_dropped"],
                         sent, counts)
        self.assertLess(cpu, CPU_BOUND, "bridge CPU over the flood, fraction of one core")
        return counts

    def test_flood_with_authentication(self):
        counts = self.check("flood_auth", bl.make_key(self.tmp))
        self.assertEqual(counts["future_seq"], 0, counts)
        self.assertGreater(counts.get("unauthenticated", 0), 0, counts)
        self.assertGreater(counts.get("bad_tag", 0), 0, counts)

    def test_flood_without_authentication(self):
        counts = self.check("flood_noauth", None)
        self.assertGreater(counts["future_seq"], 0, counts)


def comm(pid):
    try:
        with open("/proc/%d/comm" % pid) as f:
            return f.read().strip()
    except OSError:
        return ""


def main(argv):
    unittest.main(argv=m.parse_args(argv), verbosity=2)


if __name__ == "__main__":
    main(sys.argv)
