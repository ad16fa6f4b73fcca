#!/usr/bin/python3
"""Two launches of one vehicle at the same instant: exactly one flies and the other refuses before
starting anything, every time. Before, of 8 such tries 5 were clean, 2 had both launches refused
(each one's guidance or MPC deferred to the other's) and in 1 the loser's guidance answered the
winner's ticks. Now each launch's preflight also counts the other launch's preflight: the earlier
one goes on (ties: the smaller GUID prefix), the later one exits 5 saying "nothing was started"."""
import os
import shutil
import subprocess
import sys
import unittest

import missions as m

TRIES = 6


class SimultaneousLaunches(unittest.TestCase):
    def setUp(self):
        self.dir = m.temp_dir("auv_simultaneous_")
        self.mission = m.mission_variant(self.dir, "cable_tracking_paper", [],
                                         name="simultaneous", ticks=60)

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def test_exactly_one_of_two_simultaneous_launches_flies(self):
        outcomes = []
        for k in range(TRIES):
            launches = [subprocess.Popen(m.launcher_command(self.mission, os.path.join(self.dir, f"try{k}_{side}")),
                                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
                        for side in "ab"]
            said = [p.communicate(timeout=180) for p in launches]
            codes = [p.returncode for p in launches]
            outcomes.append(codes)
            detail = f"try {k}: exit codes {codes}\n" + "\n".join(err[-1500:] for _, err in said)
            self.assertEqual(sorted(codes), [m.EXIT_TICK_LIMIT, m.EXIT_REFUSED], detail)
            loser = codes.index(m.EXIT_REFUSED)
            self.assertIn("nothing was started", said[loser][1], detail)
            winner_out = os.path.join(self.dir, f"try{k}_{'ab'[1 - loser]}")
            self.assertEqual(m.rows_in(os.path.join(winner_out, "log.csv")), 60, detail)
            metrics = m.read_metrics(winner_out)
            self.assertEqual(metrics["outcome"], "tick_limit", detail)
            self.assertEqual(metrics["ticks_missing_samples"], 0, detail)
            # Nobody else's answers got in: the flight is auv_sim's, byte for byte.
            sim_dir = os.path.join(self.dir, f"sim{k}")
            m.assert_log_equals_auv_sim(self, self.mission, winner_out, sim_dir, m.EXIT_TICK_LIMIT)
            # The loser started no process: its results folder holds no flight.
            self.assertEqual(m.rows_in(os.path.join(self.dir, f"try{k}_{'ab'[loser]}", "log.csv")), 0, detail)
        print(f"exit codes of {TRIES} tries: {outcomes}")


if __name__ == "__main__":
    unittest.main(argv=m.parse_args(sys.argv))
