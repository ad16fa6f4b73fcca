#!/usr/bin/python3
"""The mission launcher's promises: Ctrl-C stops every process it started, a killed launcher leaves
no orphan, a process that dies fails the mission, a bad mission file is exit code 2 naming the key."""
import os
import shutil
import signal
import subprocess
import sys
import unittest

import missions as m

NODES = {"auv_recorder", "auv_guidance", "auv_mpc", "auv_plant"}


def process_name(pid):
    try:
        with open(f"/proc/{pid}/comm") as f:
            return f.read().strip()
    except OSError:
        return None


class Launcher(unittest.TestCase):
    def setUp(self):
        self.dir = m.temp_dir("auv_launcher_")
        self.out = os.path.join(self.dir, "out")
        self.proc = None

    def tearDown(self):
        if self.proc and self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGKILL)  # the group this test created, nothing else
            self.proc.wait(timeout=10)
        shutil.rmtree(self.dir, ignore_errors=True)

    def start_realtime_mission(self):
        """Starts the default mission at 2 Hz in a process group of its own (as a terminal would),
        waits until it is flying, and returns the PIDs of the four processes."""
        self.proc = subprocess.Popen(m.launcher_command("cable_tracking", self.out, "--clock", "realtime"),
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                     start_new_session=True)
        flying = m.wait_for(lambda: m.rows_in(os.path.join(self.out, "log.csv")) >= 3, timeout=30)
        self.assertTrue(flying, "the mission did not start within 30 s")
        nodes = {pid: process_name(pid) for pid in m.children_of(self.proc.pid)}
        nodes = {pid: n for pid, n in nodes.items() if n in NODES}
        self.assertEqual(set(nodes.values()), NODES)
        return list(nodes)

    def assert_all_gone(self, pids, timeout):
        gone = m.wait_for(lambda: not any(m.alive(p) for p in pids), timeout=timeout)
        self.assertTrue(gone, f"still running: {[p for p in pids if m.alive(p)]}")

    def test_ctrl_c_stops_every_process(self):
        pids = self.start_realtime_mission()
        os.killpg(self.proc.pid, signal.SIGINT)  # what Ctrl-C sends to the foreground group
        _, err = self.proc.communicate(timeout=20)
        self.assertEqual(self.proc.returncode, 130, err[-2000:])
        self.assert_all_gone(pids, timeout=5)
        # what was flown so far is kept
        self.assertGreaterEqual(m.rows_in(os.path.join(self.out, "log.csv")), 3)
        self.assertFalse(m.read_metrics(self.out)["completed"])

    def test_killed_launcher_leaves_no_orphan(self):
        pids = self.start_realtime_mission()
        os.kill(self.proc.pid, signal.SIGKILL)  # no trap can run: the nodes must notice by themselves
        self.proc.communicate(timeout=10)
        self.assert_all_gone(pids, timeout=10)

    def test_a_dying_process_fails_the_mission(self):
        pids = self.start_realtime_mission()
        mpc = next(p for p in pids if process_name(p) == "auv_mpc")
        os.kill(mpc, signal.SIGKILL)
        _, err = self.proc.communicate(timeout=20)
        self.assertEqual(self.proc.returncode, 1)
        self.assertIn("auv_mpc exited early", err)
        self.assert_all_gone(pids, timeout=5)

    def test_bad_mission_file_is_exit_code_2_naming_the_key(self):
        bad = m.mission_variant(self.dir, "cable_tracking", [("population: 100", "population: -3")], name="bad")
        flown = m.run_mission(bad, self.out, timeout=60)
        self.assertEqual(flown.returncode, 2, flown.stderr[-2000:])
        self.assertIn("mpc.ga.population", flown.stderr)
        self.assertIn("out of range", flown.stderr)

    def test_more_participants_on_the_domain_do_not_hide_ours(self):
        # Host-local discovery is unicast to the first participant IDs: four extra participants
        # (monitors, second recorders) on the domain must not push one of the mission's out of
        # reach, and they record the flight to its end too. In realtime (20 ticks, 10 s): a lockstep
        # flight is over in under a second, before a participant whose first reply the starting
        # plant missed (a Fast DDS 2.9 start-up race, seen in captures) announces itself again one
        # leaseAnnouncement (1 s) later; an extra recorder then recorded nothing in 2 of 6 runs here.
        mission = m.mission_variant(self.dir, "cable_tracking_paper", [
            ("  clock: lockstep ", "  clock: realtime ")], name="crowded", ticks=20)
        env = dict(os.environ, AUV_DOMAIN_ID=str(m.Context.domain), AUV_PARENT_PID=str(os.getpid()))
        extra = []
        for i in range(4):
            out = os.path.join(self.dir, f"extra{i}")
            with open(os.path.join(self.dir, f"extra{i}.log"), "w") as log:
                extra.append((out, subprocess.Popen([m.binary("auv_recorder"), mission, "--out", out],
                                                    env=env, stdout=log, stderr=subprocess.STDOUT)))
        try:
            flown = m.run_mission(mission, self.out, timeout=120)
            self.assertEqual(flown.returncode, m.EXIT_TICK_LIMIT, flown.stderr[-2000:])
            m.assert_flown_to_its_tick_limit(self, m.read_metrics(self.out), 20)
            for out, p in extra:  # they recorded it to the end too: everyone heard everyone
                try:
                    rc = p.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    rc = "still running 30 s after the mission"
                self.assertEqual(rc, m.EXIT_TICK_LIMIT, "%s: %s rows; its output ends:\n%s" % (
                    out, m.rows_in(os.path.join(out, "log.csv")), m.tail(out + ".log", 30)))
                self.assertEqual(m.rows_in(os.path.join(out, "log.csv")), 20)
        finally:
            for _, p in extra:  # only the processes this test started, by PID
                if p.poll() is None:
                    p.kill()
                    p.wait(timeout=10)

    def test_unknown_mission_name_is_exit_code_2(self):
        flown = m.run_mission("no_such_mission", self.out, timeout=60)
        self.assertEqual(flown.returncode, 2)
        self.assertIn("no_such_mission", flown.stderr)

    def test_a_folder_with_an_earlier_run_is_refused_unless_replace(self):
        # A failed run into a used folder left the earlier run's goal_reached in place.
        os.makedirs(self.out)
        earlier = '{"outcome": "goal_reached", "completed": true}'
        with open(os.path.join(self.out, "metrics.json"), "w") as f:
            f.write(earlier)
        refused = m.run_mission("cable_tracking_paper", self.out, timeout=60)
        self.assertEqual(refused.returncode, 2, refused.stderr[-2000:])
        self.assertIn("holds the results of an earlier run", refused.stderr)
        with open(os.path.join(self.out, "metrics.json")) as f:
            self.assertEqual(f.read(), earlier)  # untouched
        recorder = subprocess.run([m.binary("auv_recorder"), "cable_tracking_paper", "--out", self.out],
                                  capture_output=True, text=True, timeout=30)
        self.assertEqual(recorder.returncode, 2, recorder.stderr)
        self.assertIn("--replace", recorder.stderr)
        with open(os.path.join(self.out, "stale.png"), "w") as f:
            f.write("an earlier plot")
        replaced = m.run_mission("cable_tracking_paper", self.out, "--replace", timeout=120)
        self.assertEqual(replaced.returncode, m.EXIT_TICK_LIMIT, replaced.stderr[-2000:])
        self.assertEqual(m.read_metrics(self.out)["outcome"], "tick_limit")
        self.assertFalse(os.path.exists(os.path.join(self.out, "stale.png")))

    def test_an_unwritable_results_folder_is_exit_code_2_saying_why(self):
        blocker = os.path.join(self.dir, "a_file")
        with open(blocker, "w") as f:
            f.write("")
        flown = m.run_mission("cable_tracking_paper", os.path.join(blocker, "out"), timeout=60)
        self.assertEqual(flown.returncode, 2, flown.stderr[-2000:])
        self.assertIn("cannot create the results folder", flown.stderr)
        self.assertIn("Not a directory", flown.stderr)


if __name__ == "__main__":
    unittest.main(argv=m.parse_args(sys.argv))
