#!/usr/bin/python3
"""Fault 4 of issue 8: auv_guidance killed and restarted mid-mission in lockstep sometimes never
answered again, and the plant then logged the MPC's failsafe commands for the old tick as "NaN,
inf or beyond 90 deg". Now guidance and the MPC are each killed (SIGKILL) and restarted ten times
during one lockstep mission: every restart rejoins, the mission reaches its goal with every tick,
its log is bit-identical to auv_sim's (the cores of the paper's mission need no history: the GA
is seeded per tick, pure pursuit of the fleeing point looks at the tick in hand), and no rejection
is mislabelled as an invalid value. It flies cable_tracking_paper's fleeing point: on the seabed
cable of cable_tracking, guidance keeps history (the cable line it estimates from its echoes),
which a restarted guidance rebuilds from new echoes, so that flight differs from auv_sim's by
design."""
import os
import shutil
import subprocess
import sys
import unittest

import missions as m

RESTARTS = 10
TICKS = 3000


class RestartsInLockstep(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_fault_restart_")
        cls.mission = m.mission_variant(cls.dir, "cable_tracking_paper", [],
                                        name="restart_lockstep", ticks=TICKS)
        cls.flight = m.Flight(cls.dir, cls.mission)
        try:
            cls.run_scenario()
        finally:
            cls.flight.stop_all()

    @classmethod
    def run_scenario(cls):
        f = cls.flight
        procs = f.start_all()
        cls.restarted = []
        step = TICKS // (2 * RESTARTS + 2)
        for i in range(2 * RESTARTS):
            name = "auv_guidance" if i < RESTARTS else "auv_mpc"
            at = step * (i + 1)
            assert m.wait_for(lambda: f.rows() >= at, timeout=60), \
                f"restart {i}: the mission stalled before tick {at} ({f.rows()} rows)"
            procs[name].kill()
            procs[name].wait(timeout=10)
            cls.restarted.append((name, f.rows()))
            procs[name] = f.start(name)
        cls.recorder_rc = procs["auv_recorder"].wait(timeout=120)
        cls.plant_output = f.output(procs["auv_plant"])
        cls.recorder_output = f.output(procs["auv_recorder"])

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_every_restart_rejoined_and_the_goal_was_reached(self):
        # What the recorder said, in every failure's message: a CI failure must say which rule.
        said = f"restarts (process, rows then): {self.restarted}\nauv_recorder said:\n" + self.recorder_output[-3000:]
        self.assertEqual(len(self.restarted), 2 * RESTARTS)
        self.assertEqual(self.recorder_rc, m.EXIT_GOAL_REACHED, said)
        metrics = m.read_metrics(self.flight.out)
        self.assertEqual(metrics["outcome"], "goal_reached", metrics["reason"] + "\n" + said)
        self.assertEqual(metrics["ticks"], TICKS, said)
        rows = m.read_log(self.flight.out)
        self.assertEqual([int(r["seq"]) for r in rows], list(range(TICKS)))
        # A killed writer's last sample may have reached the plant and not yet the recorder: that
        # row says so (missing), at most one per kill.
        missing = [(r["seq"], r["missing"]) for r in rows if r["missing"] != "0"]
        self.assertLessEqual(metrics["ticks_missing_samples"], 2 * RESTARTS,
                             f"rows missing samples (seq, flags): {missing}\n{said}")

    def test_no_rejection_is_mislabelled(self):
        self.assertNotIn("NaN, inf or beyond 90 deg", self.plant_output)

    def test_the_flight_is_bit_identical_to_auv_sim(self):
        """Every row that has all its samples is auv_sim's, byte for byte; a row flagged missing
        (a sample that died with its killed writer) has auv_sim's state: the flight is unchanged."""
        sim_out = os.path.join(self.dir, "sim")
        sim = subprocess.run([m.binary("auv_sim"), self.mission, "--out", sim_out, "--quiet"], timeout=120)
        self.assertEqual(sim.returncode, m.EXIT_GOAL_REACHED)
        with open(os.path.join(self.flight.out, "log.csv")) as a, open(os.path.join(sim_out, "log.csv")) as b:
            flown, single = a.read().splitlines(), b.read().splitlines()
        self.assertEqual(len(flown), len(single))
        header = flown[0].split(",")
        state_columns = header.index("status") + 1  # seq .. status: the vehicle's state
        missing = header.index("missing")
        for a_row, b_row in zip(flown[1:], single[1:]):
            a_fields = a_row.split(",")
            if a_fields[missing] == "0":
                self.assertEqual(a_row, b_row)
            else:
                self.assertEqual(a_fields[:state_columns], b_row.split(",")[:state_columns])


if __name__ == "__main__":
    unittest.main(argv=m.parse_args(sys.argv))
