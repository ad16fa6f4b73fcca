#!/usr/bin/python3
"""Attacks on auv_bridge's vehicle link (issue 9), each flown through the launcher
(scripts/run_mission.sh --plant bridge, lockstep cable_tracking_paper unless said otherwise) with
auv_vehicle_emulator's fault injection, which puts on the link exactly what anyone who can send
from the vehicle's address can put there (the bridge's UDP socket accepts nothing else): a far-future
and a past sequence number, a forged in-range state without and with authentication, a wrongly tagged
one, a replay, a recording of another mission with the same key replayed in both directions, a bad
navigation fix, and a key file others can read.

Each run must fly all its ticks despite the attack (launcher exit 3: these missions are too short
to reach the goal, and say so); the attack is counted under its own class in the bridge's exit
summary (its log) and alike in metrics.json (processes.auv_bridge); and
log.csv shows what it was: identical, field for field, to the auv_plant run of the same mission
(status | STATUS_HARDWARE) where the attack must change nothing, and the STATUS_IMPLAUSIBLE bit on
the row of a state the vehicle could not have reached.
    /usr/bin/python3 tests/integration/test_bridge_attacks.py --build-dir DIR [--domain N] [unittest args]
"""
import os
import re
import shutil
import stat
import sys
import unittest

import bridge_link as bl
import missions as m

MISSION = "cable_tracking_paper"  # 300 ticks, lockstep: deterministic, so compared with auv_plant
RUN_TIMEOUT_S = 240


class LinkAttacks(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        for p in ("bridge/auv_bridge", "vehicle_emulator/auv_vehicle_emulator", "plant/auv_plant"):
            if not os.access(os.path.join(m.Context.build_dir, "services", p), os.X_OK):
                raise unittest.SkipTest(p + " is not built in " + m.Context.build_dir)
        cls.tmp = m.temp_dir("auv_bridge_attacks_")
        cls.key = bl.make_key(cls.tmp)
        cls.plant_out = os.path.join(cls.tmp, "plant")
        flown = m.run_mission(MISSION, cls.plant_out, timeout=RUN_TIMEOUT_S)
        if flown.returncode != m.EXIT_TICK_LIMIT:  # the paper's 300 ticks end short of the offset
            raise AssertionError("the auv_plant reference run failed:\n" + flown.stderr[-3000:])
        cls.reference = m.read_log(cls.plant_out)

    @classmethod
    def tearDownClass(cls):
        if hasattr(cls, "tmp") and not os.environ.get("AUV_KEEP_TEST_OUTPUT"):
            shutil.rmtree(cls.tmp, ignore_errors=True)

    def fly(self, name, attacks="", key=None, mission=MISSION, expect_exit=m.EXIT_TICK_LIMIT, vehicle_args=()):
        """Flies the mission through the bridge with these attacks; returns (out, summary counts)."""
        out = os.path.join(self.tmp, name)
        os.makedirs(out, exist_ok=True)
        link = bl.write_udp_link(out)
        vehicle = (["--attack", attacks] if attacks else []) + list(vehicle_args)
        flown = m.run_mission(mission, out, *bl.bridge_options(link, key, vehicle), timeout=RUN_TIMEOUT_S)
        bridge_log = bl.log_of(out, "auv_bridge")
        self.assertEqual(flown.returncode, expect_exit, "launcher exit code; its stderr:\n%s\nbridge log:\n%s" %
                         (flown.stderr[-2000:], bridge_log[-3000:]))
        if expect_exit != m.EXIT_TICK_LIMIT:
            return out, None
        # Every tick flown (the goal is out of reach of these short missions), and metrics.json
        # shows each attack class as the bridge counted it.
        m.assert_flown_to_its_tick_limit(self, m.read_metrics(out), len(m.read_log(out)))
        counts = bl.summary(bridge_log)
        bl.assert_metrics_show(self, out, counts)
        return out, counts

    def assert_log_is_the_reference(self, out):
        """Every field of every row as auv_plant's, status | STATUS_HARDWARE: the attack changed nothing."""
        rows = m.read_log(out)
        self.assertEqual(len(rows), len(self.reference), "rows")
        for ref, row in zip(self.reference, rows):
            self.assertEqual(int(row["status"]), int(ref["status"]) | bl.STATUS_HARDWARE, "status at seq " + ref["seq"])
            self.assertEqual({k: v for k, v in row.items() if k != "status"},
                             {k: v for k, v in ref.items() if k != "status"}, "row seq " + ref["seq"])

    def assert_only(self, counts, **expected):
        """The classes named have exactly these counts; every other attack class is 0."""
        attack_classes = ("future_seq", "past_seq", "implausible", "unauthenticated", "bad_tag", "link_lost",
                          "rudder_mismatch", "foreign_hello")
        for k in attack_classes:
            if k not in expected:
                self.assertEqual(counts.get(k, 0), 0, "%s: %s" % (k, counts))
        for k, v in expected.items():
            self.assertEqual(counts.get(k, 0), v, "%s: %s" % (k, counts))
        self.assertEqual(counts["ticks_answered"], len(self.reference))

    def test_far_future_seq_is_counted_and_neither_advances_nor_ends_the_mission(self):
        out, counts = self.fly("future", "future@40")
        self.assert_only(counts, future_seq=1)
        self.assert_log_is_the_reference(out)

    def test_past_seq_is_counted_and_dropped(self):
        out, counts = self.fly("past", "past@60")
        self.assert_only(counts, past_seq=1)
        self.assert_log_is_the_reference(out)

    def test_forged_state_without_authentication_is_flagged_implausible_and_not_used(self):
        # The forgery (seq 81, 500 m off) arrives while tick 80 is in hand: published flagged, rejected
        # by guidance and the MPC, and the vehicle's real state of tick 81 is still taken, so the
        # log (which keeps the last state of each tick) is the reference's.
        out, counts = self.fly("forged_noauth", "forged@80")
        self.assert_only(counts, implausible=1)
        self.assert_log_is_the_reference(out)
        self.assertIn("rejected a state sample", bl.log_of(out, "auv_guidance"))

    def test_forged_or_wrongly_tagged_state_with_authentication_is_rejected_and_counted(self):
        out, counts = self.fly("forged_auth", "forged@80,badtag@120", key=self.key)
        self.assert_only(counts, unauthenticated=1, bad_tag=1)
        self.assert_log_is_the_reference(out)
        self.assertNotIn("rejected a state sample", bl.log_of(out, "auv_guidance"))  # nothing reached DDS

    def test_replay_with_authentication_falls_to_the_sequence_rules(self):
        # The vehicle's own tagged lines of tick 95 and of tick 100, sent again at tick 100: the
        # first two are past; the second two repeat the tick in hand, and are dropped as duplicates
        # by the pump when the originals are still waiting, or reach the logic as a repeated $PAUVN
        # and a repeated $PAUVS.
        out, counts = self.fly("replay_auth", "replay@100", key=self.key)
        self.assert_only(counts, past_seq=2)
        self.assertGreaterEqual(counts["duplicates"] + counts["repeated_nav"] + counts["repeated_seq"], 2, counts)
        self.assert_log_is_the_reference(out)

    def test_a_recording_of_another_mission_is_refused_in_both_directions(self):
        # Mission A (the reference mission from 2 m further west, 40 ticks) flies with the key and
        # an eavesdropper's recording of its link; then mission B (the reference mission) flies with
        # the same key and that recording replayed into it: A's vehicle lines of each tick reach the
        # bridge just before B's own (A's states of the same ticks, plausible from B's), and A's
        # bridge lines of each tick (A's rudder demands) reach B's vehicle before B's bridge's. Each
        # must be refused as tagged under another session's key, counted, and B fly its own demands.
        ticks_a = 40
        mission_a = m.mission_variant(self.tmp, MISSION, [("y_m: 200.0", "y_m: 198.0")], name="mission_a",
                                      ticks=ticks_a)
        recording = os.path.join(self.tmp, "mission_a.lines")
        self.fly("recorded_a", key=self.key, mission=mission_a, vehicle_args=["--record-lines", recording])
        with open(recording) as f:
            entries = [line.rstrip("\n").split(" ", 2) for line in f if line.strip()]
        sent = [e[2] for e in entries if e[0].isdigit() and e[1] == "tx"]
        taken = [e[2] for e in entries if e[0].isdigit() and e[1] == "rx" and e[2].startswith("$PAUVR,")]
        self.assertEqual(len(sent), 2 * ticks_a, "A's $PAUVN and $PAUVS of each tick, once each")
        self.assertGreaterEqual(len(taken), ticks_a, "A's $PAUVR of each tick")
        self.assertTrue(all(line.startswith(("$PAUVN,", "$PAUVS,")) for line in sent), sent[:3])

        hellos = [e[2] for e in entries if e[0] == "hello" and e[1] == "tx"]
        self.assertEqual(len(hellos), 1, "A's hello, the same line each time it was said")

        # A's hello is replayed before B's own (the bridge answers both: the session is the one the
        # first tick sentence is tagged for, so it cannot be taken over) and once more after B's
        # session is settled (then it is another run's: counted, said, not answered).
        out, counts = self.fly("replayed_into_b", key=self.key, vehicle_args=["--replay-lines", recording])
        self.assert_only(counts, bad_tag=len(sent), foreign_hello=1)  # every line of A, and nothing else
        self.assert_log_is_the_reference(out)  # B flew its own states and its own demands
        vehicle_log = bl.log_of(out, "auv_vehicle_emulator")
        self.assertIn("dropped lines: %d (bad_tag %d)" % (len(taken), len(taken)), vehicle_log)
        self.assertIn("0 ticks without a demand", vehicle_log)
        # A's bridge's answer, and B's bridge's to A's hello when that reached it (not when it was sent
        # before B's bridge listened).
        ignored = re.search(r"(\d+) hello answers of another run ignored", vehicle_log)
        self.assertTrue(ignored and int(ignored.group(1)) >= 1, vehicle_log[-2000:])
        codes = [e["code"] for e in m.read_events(out) if e["source"] == "auv_bridge"]
        self.assertEqual(codes.count("foreign_hello"), 1, codes)
        self.assertIn("bad_tag", codes)

    def test_a_vehicle_flying_a_forged_demand_is_said(self):
        # Without a key a forger's $PAUVR can reach the vehicle first; the vehicle flies it at tick
        # 150 (25 deg the other way). The bridge sees the vehicle's rudder of tick 151 where none of
        # its demands could have put it, and says so (before, nothing compared the two).
        out, counts = self.fly("hijack", "hijack@150")
        self.assertEqual(counts["rudder_mismatch"], 1, counts)
        events = [e for e in m.read_events(out) if e["code"] == "rudder_mismatch"]
        self.assertEqual(len(events), 1, events)
        self.assertEqual(events[0]["source"], "auv_bridge")
        self.assertEqual(int(events[0]["seq"]), 151, events[0])
        self.assertIn("it flies a demand this bridge did not send", events[0]["text"])

    def test_key_file_others_can_read_is_refused(self):
        readable = os.path.join(self.tmp, "readable.key")
        shutil.copyfile(self.key, readable)
        os.chmod(readable, 0o644)
        out, _ = self.fly("readable_key", key=readable, expect_exit=2)
        text = bl.log_of(out, "auv_bridge") + bl.log_of(out, "auv_vehicle_emulator")
        self.assertIn(readable, text)
        self.assertIn("mode 0644", text)
        self.assertEqual(stat.S_IMODE(os.stat(self.key).st_mode), 0o600, "make_link_key.sh writes 0600")

    def test_bad_navigation_fix_in_realtime_is_flagged_in_the_log(self):
        # A vehicle whose own navigation reports tick 10 500 m off (a bad fix) in realtime: that state
        # is published flagged STATUS_IMPLAUSIBLE, so its row in log.csv carries the bit; guidance and
        # the MPC do not answer it; tick 11 (back on track) is reachable from tick 9 and is taken.
        ticks = 24
        mission = m.mission_variant(self.tmp, MISSION, [("clock: lockstep", "clock: realtime")], name="glitch_rt",
                                    ticks=ticks)
        out, counts = self.fly("glitch_rt", "glitch@10", key=self.key, mission=mission)
        self.assertEqual(counts["implausible"], 1, counts)
        self.assertEqual(counts["link_lost"], 0, counts)
        rows = m.read_log(out)
        flagged = [int(r["seq"]) for r in rows if int(r["status"]) & bl.STATUS_IMPLAUSIBLE]
        self.assertEqual(flagged, [10], "rows flagged implausible")
        by_seq = {int(r["seq"]): r for r in rows}
        self.assertGreater(float(by_seq[10]["x_m"]) - float(by_seq[9]["x_m"]), 490, "the bad fix is what the row shows")
        self.assertNotEqual(by_seq[10]["missing"], "0", "no reference or rudder answers a flagged state")
        self.assertEqual(sorted(by_seq), list(range(ticks)), "every tick has its row")


def main(argv):
    unittest.main(argv=m.parse_args(argv), verbosity=2)


if __name__ == "__main__":
    main(sys.argv)
