#!/usr/bin/python3
"""Faults of DESIGN section 7, in realtime: the MPC is killed mid-mission (the plant holds the rudder
one tick, then goes neutral with the failsafe bit set), then restarted; it rejoins the running
mission, commands return and the failsafe clears. No tick is lost from the log meanwhile."""
import os
import shutil
import signal
import subprocess
import sys
import unittest

import missions as m

TICKS = 40


class RestartedProcessRejoins(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_restart_")
        cls.mission = m.mission_variant(cls.dir, "cable_tracking", [("  clock: lockstep ", "  clock: realtime ")],
                                        name="restart40", ticks=TICKS)
        cls.out = os.path.join(cls.dir, "out")
        cls.env = dict(os.environ, AUV_DOMAIN_ID=str(m.Context.domain), AUV_PARENT_PID=str(os.getpid()))
        cls.procs = {}
        cls.logs = []
        try:
            cls.run_scenario()
        finally:
            cls.stop_all()

    @classmethod
    def start(cls, name, *extra):
        log = open(os.path.join(cls.dir, f"{name}-{len(cls.logs)}.log"), "w")
        cls.logs.append(log)
        cls.procs.setdefault(name, []).append(
            subprocess.Popen([m.binary(name), cls.mission, *extra], env=cls.env, stdout=log, stderr=subprocess.STDOUT))
        return cls.procs[name][-1]

    @classmethod
    def run_scenario(cls):
        log = os.path.join(cls.out, "log.csv")
        recorder = cls.start("auv_recorder", "--out", cls.out)
        cls.start("auv_guidance")
        mpc = cls.start("auv_mpc")
        cls.start("auv_plant")
        assert m.wait_for(lambda: m.rows_in(log) >= 8, timeout=30), "the mission did not start"
        mpc.send_signal(signal.SIGKILL)
        mpc.wait(timeout=10)
        cls.killed_at = m.rows_in(log)
        # Wait until the plant has gone neutral (the failsafe shows in the log), then restart.
        assert m.wait_for(lambda: m.rows_in(log) >= cls.killed_at + 4, timeout=30), "the plant stopped ticking"
        cls.start("auv_mpc")
        cls.recorder_rc = recorder.wait(timeout=TICKS * 0.5 + 30)

    @classmethod
    def stop_all(cls):
        for plist in cls.procs.values():
            for p in plist:
                if p.poll() is None:
                    p.terminate()
        for plist in cls.procs.values():
            for p in plist:
                try:
                    p.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    p.kill()
        for log in cls.logs:
            log.close()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def setUp(self):
        self.rows = m.read_log(self.out)

    def test_mission_completes_with_every_tick(self):
        self.assertEqual(self.recorder_rc, m.EXIT_TICK_LIMIT)  # 40 ticks: short of the offset
        self.assertEqual(len(self.rows), TICKS)
        self.assertEqual([int(r["seq"]) for r in self.rows], list(range(TICKS)))
        metrics = m.read_metrics(self.out)
        self.assertEqual(metrics["ticks_skipped"], 0)
        # the ticks flown without an MPC are in the log, marked as missing their command
        self.assertGreaterEqual(metrics["ticks_missing_samples"], 2)

    def test_plant_went_neutral_with_the_failsafe_bit(self):
        failsafe = [r for r in self.rows if int(r["status"]) & 1]
        self.assertGreaterEqual(len(failsafe), 3)
        # The neutral command slews the actual rudder to zero at 20 deg/s (10 deg a tick), so from
        # any deflection within 25 deg it is there on the third failsafe tick and stays there.
        for r in failsafe[2:]:
            self.assertEqual(float(r["rudder_rad"]), 0.0, r["seq"])
        # The failsafe bit of row k+1 is the plant's decision for period k, taken because no usable
        # rudder(k) came in time: the row before each failsafe row has no rudder (missing bit 4), the
        # MPC's own failsafe command, or a command that reached the recorder too late to fly: less
        # than a tenth of a period before state(k+1) did (commands come about 0.5 s before it; a
        # restarted MPC's first answers under load can come after it).
        by_seq = {int(r["seq"]): r for r in self.rows}
        timing = {int(t["seq"]): t for t in m.read_timing(self.out)}
        for r in failsafe:
            k = int(r["seq"]) - 1
            before = by_seq[k]
            lead_s = (int(timing[k + 1]["state_rx_mono_ns"]) - int(timing[k]["rudder_rx_mono_ns"])) / 1e9
            self.assertTrue(int(before["missing"]) & 4 or int(before["failsafe"]) or lead_s < 0.05,
                            f"tick {k + 1} failsafe, but rudder({k}) = {before['delta_cmd_rad']} came {lead_s:.3f} s "
                            f"before state({k + 1}); auv_plant's log ends with:\n" +
                            m.tail(os.path.join(self.dir, "auv_plant-3.log"), 15))

    def test_commands_return_and_the_failsafe_clears(self):
        last = self.rows[-5:]
        for r in last:
            self.assertEqual(int(r["status"]) & 1, 0, r["seq"])
            self.assertEqual(int(r["failsafe"]), 0, r["seq"])
        # and the restarted MPC really steers: its commands are not all neutral
        self.assertTrue(any(abs(float(r["delta_cmd_rad"])) > 1e-3 for r in last))


if __name__ == "__main__":
    unittest.main(argv=m.parse_args(sys.argv))
