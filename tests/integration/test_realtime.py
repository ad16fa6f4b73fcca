#!/usr/bin/python3
"""The realtime clock: a 20-tick mission flown by the real processes at 2 Hz wall-clock time.
Ticks must be T = 0.5 s apart, tick by tick and over the whole run (absolute deadlines do not drift)."""
import os
import shutil
import signal
import sys
import time
import unittest

import missions as m

TICKS = 20
PERIOD_NS = 500_000_000
# Measured here at the recorder (plant publish + DDS delivery + recorder wake-up): within +-4.4 ms of
# 500 ms over 39 intervals with two compilers loading both cores. 20 ms is 4 % of T and about 5x the
# worst seen, so a loaded CI machine passes, while a lockstep clock (ticks about 1 ms apart), a
# skipped or doubled tick, or a relative sleep that drifts tick after tick fails.
TOLERANCE_NS = 20_000_000


# Tick 0 goes out twice: once as the plant's start-up handshake (the loop is closed once before the
# mission clock starts), then at the clock's start; the recorder keeps the first arrival, so the
# spacing is measured from tick 1 on.
FIRST_TIMED_TICK = 1


class RealtimeClock(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_realtime_")
        mission = m.mission_variant(cls.dir, "cable_tracking", [],
                                    name="realtime20", ticks=TICKS)
        cls.out = os.path.join(cls.dir, "out")
        cls.flown = m.run_mission(mission, cls.out, "--clock", "realtime", timeout=TICKS * 0.5 + 60)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_flies_every_tick(self):
        # 20 ticks cannot reach the cable's offset: the launcher says the ticks ran out (exit 3)
        self.assertEqual(self.flown.returncode, m.EXIT_TICK_LIMIT, self.flown.stderr[-3000:])
        self.assertEqual(len(m.read_log(self.out)), TICKS)
        m.assert_flown_to_its_tick_limit(self, m.read_metrics(self.out), TICKS)

    def test_ticks_are_half_a_second_apart(self):
        received = [int(r["state_rx_mono_ns"]) for r in m.read_timing(self.out)]
        self.assertEqual(len(received), TICKS)
        received = received[FIRST_TIMED_TICK:]
        for k, (a, b) in enumerate(zip(received, received[1:]), start=FIRST_TIMED_TICK):
            self.assertLess(abs((b - a) - PERIOD_NS), TOLERANCE_NS, f"ticks {k} and {k + 1}: {(b - a) / 1e6:.3f} ms apart")

    def test_no_drift_over_the_run(self):
        received = [int(r["state_rx_mono_ns"]) for r in m.read_timing(self.out)][FIRST_TIMED_TICK:]
        span = received[-1] - received[0]
        self.assertLess(abs(span - (len(received) - 1) * PERIOD_NS), TOLERANCE_NS, f"span {span / 1e9:.4f} s")

    def test_no_failsafe_in_realtime(self):
        # At 2 Hz every rudder command arrives well within its deadline.
        self.assertEqual(m.read_metrics(self.out)["failsafe_ticks"], 0)


class RealtimeAfterAPause(unittest.TestCase):
    """The plant stopped 2 s (SIGSTOP: a starved machine) in a realtime flight: on resume it does
    not fly the ticks due meanwhile in a burst (it flew 10 in one millisecond): the schedule slides
    by the periods missed, said as a warning `behind` and counted (`periods_skipped`)."""
    TICKS = 30
    PAUSE_S = 2.0

    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_realtime_pause_")
        mission = m.mission_variant(cls.dir, "cable_tracking", [("  clock: lockstep ", "  clock: realtime ")],
                                    name="pause30", ticks=cls.TICKS)
        cls.flight = m.Flight(cls.dir, mission)
        try:
            procs = cls.flight.start_all()
            rows = m.wait_for(lambda: cls.flight.rows() >= 6, 60, what="six ticks written")
            assert rows, "the flight did not reach tick 6 within 60 s"
            os.kill(procs["auv_plant"].pid, signal.SIGSTOP)
            time.sleep(cls.PAUSE_S)
            os.kill(procs["auv_plant"].pid, signal.SIGCONT)
            cls.recorder_rc = procs["auv_recorder"].wait(timeout=cls.TICKS * 0.5 + 60)
        finally:
            cls.flight.stop_all()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_every_tick_is_flown(self):
        self.assertEqual(self.recorder_rc, m.EXIT_TICK_LIMIT)
        self.assertEqual(len(m.read_log(self.flight.out)), self.TICKS)

    def test_no_burst_of_ticks_after_the_pause(self):
        # The tick that waited flies missing at the resume and the next goes out then: ticks are
        # then a period apart again, never less than half of one.
        received = [int(r["state_rx_mono_ns"]) for r in m.read_timing(self.flight.out)][FIRST_TIMED_TICK:]
        close = [k for k, (a, b) in enumerate(zip(received, received[1:]), start=FIRST_TIMED_TICK)
                 if b - a < PERIOD_NS // 2]
        self.assertEqual(close, [], "ticks less than half a period apart")

    def test_the_slide_is_said_and_counted(self):
        behind = [e for e in m.read_events(self.flight.out) if e["code"] == "behind"]
        self.assertGreaterEqual(len(behind), 1, "no 'behind' event")
        self.assertEqual(behind[0]["source"], "auv_plant")
        skipped = m.read_metrics(self.flight.out)["processes"]["auv_plant"]["periods_skipped"]
        self.assertGreaterEqual(skipped, 3)  # 2 s stopped: 3 or 4 whole periods, more on a loaded machine
        self.assertLessEqual(skipped, 8)


if __name__ == "__main__":
    unittest.main(argv=m.parse_args(sys.argv))
