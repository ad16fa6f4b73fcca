#!/usr/bin/python3
"""mission.mcap as a viewer reads it. A lockstep flight through the launcher: the indexed reader of
@mcap/core opens the file by its footer and summary, seeks through the chunk and message indexes,
checks the CRCs, and @foxglove/omgidl-serialization decodes every message with the file's own
omgidl schemas; every topic is there, and every tick of log.csv equals its decoded samples field by
field (events.csv: the same events). Then a realtime flight with two recorders: the one stopped by
SIGTERM still finishes an indexed file; the one killed by SIGKILL leaves one without a footer whose
whole chunks the stream reader recovers, each recovered tick equal to log.csv.

The npm packages (tests/integration/mcap/package-lock.json, exact versions) are installed once into
the build tree by `npm ci`, again only when the lock file changes. Skipped, saying why, without node
and npm, or when npm cannot install them (no registry)."""
import json
import os
import shutil
import signal
import subprocess
import sys
import unittest

import missions as m

SOURCE = os.path.join(m.ROOT, "tests", "integration", "mcap")
MAGIC = b"\x89MCAP0\r\n"


def node_dir():
    return os.path.join(m.Context.build_dir, "tests", "integration", "mcap-node")


def install_packages():
    """npm ci into the build tree unless what is there came from this lock file. Returns (ran npm,
    why it could not: "" when the packages are in place)."""
    where = node_dir()
    os.makedirs(where, exist_ok=True)
    with open(os.path.join(SOURCE, "package-lock.json"), "rb") as f:
        lock = f.read()
    stamp = os.path.join(where, "installed-from.lock")
    # The script is copied beside its node_modules: Node resolves an ES module's imports from its file.
    shutil.copy(os.path.join(SOURCE, "check_mission_mcap.mjs"), where)
    if os.path.isdir(os.path.join(where, "node_modules")) and os.path.exists(stamp):
        with open(stamp, "rb") as f:
            if f.read() == lock:
                return False, ""
    for name in ("package.json", "package-lock.json"):
        shutil.copy(os.path.join(SOURCE, name), where)
    done = subprocess.run(["npm", "ci", "--no-audit", "--no-fund", "--loglevel=error"], cwd=where,
                          capture_output=True, text=True, timeout=300)
    if done.returncode != 0:
        return True, f"npm ci failed ({done.stderr.strip()[-400:]})"
    with open(stamp, "wb") as f:
        f.write(lock)
    return True, ""


def check(mode, results, *options):
    """Runs the Node checker; returns (CompletedProcess, its JSON figures or None)."""
    done = subprocess.run(["node", os.path.join(node_dir(), "check_mission_mcap.mjs"), mode, results, *options],
                          capture_output=True, text=True, timeout=120)
    lines = done.stdout.strip().splitlines()
    return done, (json.loads(lines[-1]) if lines else None)


def require_node():
    missing = [tool for tool in ("node", "npm") if shutil.which(tool) is None]
    if missing:
        raise unittest.SkipTest(f"{' and '.join(missing)} not installed (Debian: apt-get install nodejs npm)")
    _, why = install_packages()
    if why:
        raise unittest.SkipTest(why)


class McapLockstep(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        require_node()
        cls.dir = m.temp_dir("auv_mcap_")
        # 240 ticks: past the bias (tick 40); a warning after 0.5 s without an echo puts events on
        # auv/event (two missed pings in a row: tick 127 with the shipped sonar seed).
        mission = m.mission_variant(cls.dir, "cable_tracking", [("  echo_lost_warn_s: 5.0 ", "  echo_lost_warn_s: 0.5 ")],
                                    name="mcap", ticks=240)
        cls.out = os.path.join(cls.dir, "out")
        cls.flown = m.run_mission(mission, cls.out, "--clock", "lockstep")
        cls.checked, cls.figures = check("indexed", cls.out)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_the_mission_flew_to_its_tick_limit(self):
        self.assertEqual(self.flown.returncode, m.EXIT_TICK_LIMIT, self.flown.stderr[-3000:])
        m.assert_flown_to_its_tick_limit(self, m.read_metrics(self.out), 240)

    def test_the_indexed_reader_decodes_every_message_and_log_csv_agrees(self):
        self.assertEqual(self.checked.returncode, 0, self.checked.stderr[-3000:])
        f = self.figures
        self.assertGreaterEqual(f["chunks"], 1)
        self.assertGreater(f["seek_window_messages"], 0)
        self.assertTrue(f["last_state_is_last_row"])
        self.assertEqual(f["ticks_compared"], len(m.read_log(self.out)))
        self.assertEqual(f["events_compared"], len(m.read_events(self.out)))
        self.assertGreaterEqual(f["events_compared"], 1)

    def test_every_topic_is_there_with_every_tick(self):
        self.assertIsNotNone(self.figures, self.checked.stderr[-3000:])
        topics = self.figures["topics"]
        self.assertEqual(set(topics), {"auv/state", "auv/target", "auv/heading_ref", "auv/rudder", "auv/event",
                                       "auv/counters"})
        # Each tick's state, contact, reference and command (the plant sends tick 0 twice).
        for topic in ("auv/state", "auv/target", "auv/heading_ref", "auv/rudder"):
            self.assertIn(topics[topic], (240, 241), topic)

    def test_the_file_begins_and_ends_with_the_magic(self):
        with open(os.path.join(self.out, "mission.mcap"), "rb") as f:
            data = f.read()
        self.assertEqual(data[:8], MAGIC)
        self.assertEqual(data[-8:], MAGIC)

    def test_a_second_run_installs_nothing(self):
        ran_npm, why = install_packages()
        self.assertEqual(why, "")
        self.assertFalse(ran_npm)


class McapStoppedAndKilled(unittest.TestCase):
    """Realtime, two recorders of the same flight: SIGKILL to one, SIGTERM to the other, once each
    has logged 6 ticks."""

    @classmethod
    def setUpClass(cls):
        require_node()
        cls.dir = m.temp_dir("auv_mcap_kill_")
        mission = m.mission_variant(cls.dir, "cable_tracking", [("  clock: lockstep ", "  clock: realtime ")],
                                    name="mcap_kill", ticks=60)
        cls.flight = m.Flight(cls.dir, mission)
        cls.killed_out = os.path.join(cls.dir, "killed")
        try:
            cls.killed = cls.flight.start("auv_recorder", "--out", cls.killed_out)
            cls.stopped = cls.flight.start_all()["auv_recorder"]
            cls.stopped_out = cls.flight.out

            # 6 ticks at 2 Hz: the samples of the first ticks are in chunks flushed since (once a second).
            def ready(out):
                return m.rows_in(os.path.join(out, "log.csv")) >= 6 and os.path.exists(os.path.join(out, "mission.mcap"))

            assert m.wait_for(lambda: ready(cls.stopped_out) and ready(cls.killed_out), timeout=60), \
                "the recorders logged no 6 ticks within 60 s"
            cls.killed.send_signal(signal.SIGKILL)
            cls.stopped.send_signal(signal.SIGTERM)
            cls.killed.wait(timeout=10)
            cls.stopped_rc = cls.stopped.wait(timeout=30)
        finally:
            cls.flight.stop_all()
        cls.stopped_check = check("indexed", cls.stopped_out, "--may-lack=auv/event")  # nothing to say
        cls.killed_check = check("recover", cls.killed_out)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_a_stopped_recorder_finishes_an_indexed_file(self):
        self.assertEqual(self.stopped_rc, m.EXIT_ABORTED)
        done, figures = self.stopped_check
        # The samples of the flight so far, the ticks of its log.csv among them.
        self.assertIsNotNone(figures, done.stderr[-3000:])
        self.assertGreaterEqual(figures["ticks_compared"], 6)
        self.assertEqual(figures["ticks_compared"], len(m.read_log(self.stopped_out)))
        self.assertEqual(done.returncode, 0, done.stderr[-3000:])

    def test_a_killed_recorder_leaves_whole_chunks_without_a_footer(self):
        with open(os.path.join(self.killed_out, "mission.mcap"), "rb") as f:
            data = f.read()
        self.assertEqual(data[:8], MAGIC)
        self.assertNotEqual(data[-8:], MAGIC)
        done, figures = self.killed_check
        self.assertEqual(done.returncode, 0, done.stderr[-3000:])
        self.assertFalse(figures["footer"])
        self.assertFalse(figures["data_end"])
        self.assertEqual(figures["bytes_left"], 0)  # whole chunks only: nothing torn
        self.assertGreater(figures["messages"], 0)
        self.assertGreater(figures["ticks_compared"], 0)


if __name__ == "__main__":
    m.main(sys.argv)
