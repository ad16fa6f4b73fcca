#!/usr/bin/python3
"""auv_replay: a flight recorded by auv_sim (bit-identical to the distributed lockstep run) played
back over Fast DDS into a live auv_guidance and auv_mpc. With the same mission every answer is the
recorded one (exit 0, "identical (300 ticks)", the replayed log.csv byte for byte the recorded
one); with another MPC weight it names the first divergent tick (exit 6) and writes the replayed
flight in the same columns; a flight guidance aborted is replayed to the same abort; guidance
and the MPC started by hand are joined (--join); a bad
results folder or a mission that does not fit is named, exit 2, before anything starts."""
import os
import shutil
import subprocess
import sys
import unittest

import missions as m

sys.path.insert(0, os.path.join(m.ROOT, "scripts", "lib"))
import variants  # noqa: E402

EXIT_DIFFERENT = 6  # common/include/auv/common/exit_codes.hpp kExitDifferent
EXIT_USAGE = 2
TICKS = 300  # cable_tracking_paper: the paper's 300 samples (auv_sim: 0.2 s; a replay: a few seconds)
REPLAY_TIMEOUT_S = 120  # a replay of 300 ticks takes seconds; the bound is for a loaded machine


def replay_binary():
    return os.path.join(m.Context.build_dir, "services", "replay", "auv_replay")


def replay(*args, timeout=REPLAY_TIMEOUT_S):
    env = dict(os.environ, AUV_PARENT_PID=str(os.getpid()))
    return subprocess.run([replay_binary(), *args, "--domain", str(m.Context.domain), "--quiet"],
                          capture_output=True, text=True, timeout=timeout, env=env)


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


class Replay(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_replay_")
        cls.recorded = os.path.join(cls.dir, "recorded")
        os.makedirs(cls.recorded)
        # The shipped mission by name: its mission.yaml names the vehicle relative to config/missions/.
        sim = subprocess.run([m.binary("auv_sim"), "cable_tracking_paper", "--out", cls.recorded, "--quiet"],
                             capture_output=True, text=True, timeout=60)
        assert sim.returncode == m.EXIT_TICK_LIMIT, sim.stderr
        cls.rows = m.read_log(cls.recorded)
        assert len(cls.rows) == TICKS, len(cls.rows)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def explain(self, r):
        return f"exit {r.returncode}\nstdout:\n{r.stdout[-3000:]}\nstderr:\n{r.stderr[-3000:]}"

    def test_the_same_mission_is_identical(self):
        out = os.path.join(self.dir, "same")
        r = replay(self.recorded, "--out", out)
        self.assertEqual(r.returncode, 0, self.explain(r))
        self.assertIn(f"identical ({TICKS} ticks)", r.stdout)
        # Open loop with the same answers is the recorded flight itself, byte for byte.
        self.assertEqual(read_bytes(os.path.join(out, "log.csv")), read_bytes(os.path.join(self.recorded, "log.csv")))
        self.assertEqual(m.read_metrics(out)["ticks"], TICKS)
        for name in ("auv_guidance", "auv_mpc"):  # the children it started, and stopped
            self.assertTrue(os.path.getsize(os.path.join(out, "logs", name + ".log")) > 0, name)

    def test_another_mpc_weight_names_the_first_divergent_tick(self):
        variant = m.mission_variant(self.dir, "cable_tracking_paper", [("q: 1.0 ", "q: 2.0 ")], name="q2")
        out = os.path.join(self.dir, "q2")
        r = replay(self.recorded, "--mission", variant, "--out", out)
        self.assertEqual(r.returncode, EXIT_DIFFERENT, self.explain(r))
        # Tick 0 already: the heading error weighs twice, so the cost J differs from the first
        # answer on (the GA's rudder, 21.3 deg recorded, from tick 2: measured).
        self.assertIn("the first divergent tick is 0 (cost", r.stdout, self.explain(r))
        self.assertRegex(r.stdout, r"\n  cost +\d+ ticks differ, from tick 0;")
        self.assertRegex(r.stdout, r"\n  delta_cmd_rad +\d+ ticks differ")
        self.assertNotIn("psi_ref_rad", r.stdout)  # guidance is the same: its references are not
        # The replayed flight in the recorded columns: the recorded states, the new commands.
        rows = m.read_log(out)
        self.assertEqual(list(rows[0].keys()), list(self.rows[0].keys()))
        self.assertEqual(len(rows), TICKS)
        self.assertEqual([r["x_m"] for r in rows], [r["x_m"] for r in self.rows])
        self.assertEqual([r["psi_ref_rad"] for r in rows], [r["psi_ref_rad"] for r in self.rows])
        self.assertNotEqual([r["delta_cmd_rad"] for r in rows], [r["delta_cmd_rad"] for r in self.rows])
        with open(os.path.join(out, "mission.yaml")) as f:
            self.assertIn("q: 2.0", f.read())

    def test_a_flight_guidance_aborted_replays_to_the_same_abort(self):
        # The waypoints in a 2 m/s current across the first leg (as test_unreachable_waypoint.py):
        # guidance ends the mission at tick 181 without answering it. Live, it ends it at the same
        # tick: the replay logs that tick without answers, as the recorder did.
        mission = variants.write_mission(
            os.path.join(m.ROOT, "config", "missions", "waypoints.yaml"), os.path.join(self.dir, "across.yaml"),
            {"mission.name": "across", "plant.current": {"speed_mps": 2.0, "direction_deg": 0.0}})
        recorded = os.path.join(self.dir, "across")
        os.makedirs(recorded)
        sim = subprocess.run([m.binary("auv_sim"), mission, "--out", recorded, "--quiet"], capture_output=True,
                             text=True, timeout=60)
        self.assertEqual(sim.returncode, m.EXIT_ABORTED, sim.stderr)
        last = m.read_log(recorded)[-1]
        self.assertEqual(last["missing"], "6")  # no reference, no command: the abort's tick
        r = replay(recorded)
        self.assertEqual(r.returncode, 0, self.explain(r))
        self.assertIn(f"identical ({int(last['seq']) + 1} ticks)", r.stdout)
        self.assertIn(f"auv_guidance ended the mission at tick {last['seq']}", r.stderr)
        self.assertEqual(read_bytes(os.path.join(recorded, "replay", "log.csv")),
                         read_bytes(os.path.join(recorded, "log.csv")))
        codes = [e["code"] for e in m.read_events(os.path.join(recorded, "replay"))]
        self.assertIn("waypoint_unreachable", codes)

    def test_joins_guidance_and_mpc_started_by_hand(self):
        out = os.path.join(self.dir, "join")
        os.makedirs(out)
        mission = m.mission_variant(self.dir, "cable_tracking_paper", [], name="join")
        flight = m.Flight(out, mission)
        try:
            flight.start("auv_guidance", "--without-recorder")
            flight.start("auv_mpc", "--without-recorder")
            r = replay(self.recorded, "--join", "--mission", mission, "--out", os.path.join(out, "replay"))
            self.assertEqual(r.returncode, 0, self.explain(r))
            self.assertIn(f"identical ({TICKS} ticks)", r.stdout)
        finally:
            flight.stop_all()

    def test_a_bad_results_folder_is_named(self):
        missing = os.path.join(self.dir, "no-such-flight")
        r = replay(missing)
        self.assertEqual(r.returncode, EXIT_USAGE, self.explain(r))
        self.assertIn(missing, r.stderr)
        self.assertFalse(os.path.exists(missing))  # nothing made in its place

        torn = os.path.join(self.dir, "torn")
        shutil.copytree(self.recorded, torn)
        log = os.path.join(torn, "log.csv")
        with open(log, "rb+") as f:
            f.truncate(os.path.getsize(log) - 25)  # the recorder killed mid-row
        r = replay(torn)
        self.assertEqual(r.returncode, EXIT_USAGE, self.explain(r))
        self.assertIn(log + f":{TICKS + 1}: the last line is torn", r.stderr)

        no_log = os.path.join(self.dir, "no-log")
        shutil.copytree(self.recorded, no_log)
        os.remove(os.path.join(no_log, "log.csv"))
        r = replay(no_log)
        self.assertEqual(r.returncode, EXIT_USAGE, self.explain(r))
        self.assertIn(os.path.join(no_log, "log.csv"), r.stderr)

    def test_a_mission_that_does_not_fit_is_named(self):
        for name, change, said in (
                ("vehicle2", ("vehicle_id: 1 ", "vehicle_id: 2 "), "the recording is of vehicle 1"),
                ("period", ("sample_period_s: 0.5 ", "sample_period_s: 0.25 "), "another sample period")):
            with self.subTest(name):
                variant = m.mission_variant(self.dir, "cable_tracking_paper", [change], name=name)
                r = replay(self.recorded, "--mission", variant, "--out", os.path.join(self.dir, "misfit-" + name))
                self.assertEqual(r.returncode, EXIT_USAGE, self.explain(r))
                self.assertIn(said, r.stderr)
                self.assertIn(os.path.join(self.recorded, "log.csv"), r.stderr)


if __name__ == "__main__":
    m.main(sys.argv)
