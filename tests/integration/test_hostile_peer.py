#!/usr/bin/python3
"""A hostile peer on the vehicle's partition: a Cyclone DDS participant that is none of the
project's processes (tests/integration/interop/cyclone_forger.c) writes, for every tick it hears,
a state 500 m off, a target, a heading reference 2 rad off that says the mission is complete, a
hard-over rudder command and an abort event, all well-formed, in range and for the tick in hand.
Only this vehicle's processes count (their discovery announcement says who they are): the lockstep
mission flies bit-identical to auv_sim to its tick limit, and each process says (and counts) the
forged samples it dropped. Skipped, saying why, without Cyclone DDS."""
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time
import unittest

import cyclone
import missions as m

TICKS = 400


@unittest.skipIf(cyclone.UNAVAILABLE, cyclone.UNAVAILABLE)
class HostilePeerIsIgnored(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_hostile_")
        cls.forger = None
        cls.procs = []
        try:
            cls.exe = cyclone.build(cls.dir, "cyclone_forger")
            cls.fly()
        except Exception:
            cls.tearDownClass()
            raise

    @classmethod
    def fly(cls):
        cls.forger_log = os.path.join(cls.dir, "forger.log")
        with open(os.path.join(cls.dir, "forger.out"), "w") as out, open(cls.forger_log, "w") as err:
            cls.forger = subprocess.Popen([cls.exe, str(m.Context.domain), "vehicle_1", "1", "150"],
                                          stdout=out, stderr=err, env=cyclone.environment())
        cls.mission = m.mission_variant(cls.dir, "cable_tracking", [],
                                        name="hostile", ticks=TICKS)
        cls.out = os.path.join(cls.dir, "out")
        env = dict(os.environ, AUV_DOMAIN_ID=str(m.Context.domain), AUV_PARENT_PID=str(os.getpid()))

        def start(name, *extra):
            with open(os.path.join(cls.dir, f"{name}.log"), "w") as log:
                cls.procs.append(subprocess.Popen([m.binary(name), cls.mission, *extra], env=env, stdout=log,
                                                  stderr=subprocess.STDOUT))
            return cls.procs[-1]

        recorder = start("auv_recorder", "--out", cls.out)
        start("auv_guidance")
        start("auv_plant")
        # Lockstep flies a tick in milliseconds, so the forger is put in place before the flight:
        # the plant waits at its start gate for the MPC (the forger's reader of auv/state stands in
        # for no process there) while the forger, forging a made-up tick 0 meanwhile, is matched by
        # the plant (its state heard; its rudder and reference readers, created with the state
        # writer), the recorder and guidance. A forged tick 0 must not stop the plant's start either
        # (another writer's state: "a flight in progress"). Then the MPC, and the flight.
        def forger_log():
            with open(cls.forger_log) as f:
                return f.read()

        def matched(text, what, readers):
            counts = re.findall(rf"{re.escape(what)} matched by (\d+) readers", text)
            return bool(counts) and int(counts[-1]) >= readers

        def in_place():
            text = forger_log()
            return "hears 1 writers of auv/state" in text and matched(text, "auv/state", 2) and \
                matched(text, "auv/rudder", 2) and matched(text, "auv/heading_ref", 2)
        assert m.wait_for(in_place, timeout=30), "the forger is not in place: " + m.tail(cls.forger_log, 12)
        start("auv_mpc")
        cls.recorder_rc = recorder.wait(timeout=120)
        # The processes fly on until stopped: each says, by then, that it dropped the forgeries (one
        # that matched the forger late gets them from its history). Asked of their logs below.
        m.wait_for(lambda: all(cls.dropped_forgeries(name) for name in cls.NODES), timeout=30)
        m.stop_processes(cls.procs + [cls.forger])

    NODES = ["auv_recorder", "auv_guidance", "auv_mpc", "auv_plant"]

    @classmethod
    def dropped_forgeries(cls, name):
        with open(os.path.join(cls.dir, f"{name}.log"), errors="replace") as f:
            return "from an unnamed participant" in f.read()

    @classmethod
    def tearDownClass(cls):
        m.stop_processes(cls.procs + ([cls.forger] if cls.forger else []))
        shutil.rmtree(cls.dir, ignore_errors=True)

    def forged_ticks(self):
        with open(os.path.join(self.dir, "forger.out")) as f:
            return len(f.read().split())

    def test_the_flight_is_the_one_auv_sim_flies(self):
        self.assertEqual(self.recorder_rc, m.EXIT_TICK_LIMIT, m.tail(os.path.join(self.dir, "auv_recorder.log"), 20))
        m.assert_log_equals_auv_sim(self, self.mission, self.out, self.dir, m.EXIT_TICK_LIMIT)
        metrics = m.read_metrics(self.out)
        m.assert_flown_to_its_tick_limit(self, metrics, TICKS)
        self.assertEqual(metrics["aborts"], [], metrics["aborts"])
        self.assertEqual(metrics["discontinuities"], 0)

    def test_the_peer_really_forged_and_every_process_dropped_it(self):
        # The forger heard the flight and wrote for its ticks, so the check above is not of a quiet bus.
        self.assertGreaterEqual(self.forged_ticks(), 10, m.tail(self.forger_log, 20))
        # Every process said it dropped samples of that participant (naming it) ...
        for name in self.NODES:
            self.assertTrue(self.dropped_forgeries(name), name + ": " + m.tail(os.path.join(self.dir, f"{name}.log"), 10))
        # ... and counted them in metrics.json: those whose readers matched the forger before the
        # flight (the wait above) had forgeries in hand by their last tick. (The MPC, started last,
        # may match it only after the flight: its log above says it dropped them.)
        processes = m.read_metrics(self.out)["processes"]
        for name, counter in [("auv_guidance", "samples_not_from_vehicle_side"),
                              ("auv_plant", "commands_not_from_mpc"),
                              ("auv_plant", "refs_not_from_guidance"),
                              ("auv_recorder", "samples_not_from_this_vehicle")]:
            self.assertGreater(processes[name][counter], 0, f"{name}.{counter}: {processes[name]}")


@unittest.skipIf(cyclone.UNAVAILABLE, cyclone.UNAVAILABLE)
class CopiedAnnouncementUnderTheLauncher(unittest.TestCase):
    """The forger announces itself as this vehicle's auv_mpc (a copy of its announcement, started
    'later' so the real MPC does not defer to it) before the launcher starts a realtime mission.
    The launcher tells the recorder and the plant the pids of the guidance and MPC it started:
    neither takes a forged command as the MPC's (before, the first claimant was admitted: the
    recorder took the forger for the MPC and dropped the real one's samples). The plant refuses to
    fly when it has heard the claim by its start gate (exit 5, nothing flown); when discovery brings
    the forger later (Cyclone answers a new participant after a few hundred ms), the flight goes on
    with the real MPC's commands and every forged one is dropped and said (claim_conflict)."""

    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_copied_claim_")
        cls.forger = None
        try:
            exe = cyclone.build(cls.dir, "cyclone_forger")
            copied = (f"auv program=auv_mpc vehicle=1 host={socket.gethostname()} pid={os.getpid()} "
                      f"started_ns={4 * 10**18} side=control")
            cls.forger_log = os.path.join(cls.dir, "forger.log")
            with open(os.path.join(cls.dir, "forger.out"), "w") as out, open(cls.forger_log, "w") as err:
                cls.forger = subprocess.Popen([exe, str(m.Context.domain), "vehicle_1", "1", "120", copied],
                                              stdout=out, stderr=err, env=cyclone.environment())
            assert m.wait_for(lambda: "forging vehicle 1" in m.tail(cls.forger_log, 5), timeout=30), \
                m.tail(cls.forger_log, 10)
            mission = m.mission_variant(cls.dir, "cable_tracking_paper", [],
                                        name="copied_claim", ticks=24)
            cls.out = os.path.join(cls.dir, "out")
            cls.flown = m.run_mission(mission, cls.out, "--clock", "realtime", timeout=120)
        except Exception:
            cls.tearDownClass()
            raise

    @classmethod
    def tearDownClass(cls):
        m.stop_processes([cls.forger] if cls.forger else [])
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_no_forged_command_counts_and_the_claim_is_named(self):
        said = (self.flown.stdout + self.flown.stderr)[-3000:]
        with open(os.path.join(self.out, "logs", "auv_plant.log")) as f:
            plant = f.read()
        if self.flown.returncode == m.EXIT_REFUSED:
            self.assertIn("refusing to start, nothing was flown: auv_mpc of vehicle 1 is claimed by", plant)
            self.assertIn(f"pid {os.getpid()} on", plant)  # the forger's claim, named
            self.assertEqual(m.rows_in(os.path.join(self.out, "log.csv")), 0)
            return
        self.assertEqual(self.flown.returncode, m.EXIT_TICK_LIMIT, said)
        self.assertGreater(len(open(os.path.join(self.dir, "forger.out")).read().split()), 5, "the forger forged")
        plant_counters = m.read_metrics(self.out)["processes"]["auv_plant"]
        self.assertGreater(plant_counters["commands_not_from_mpc"], 0, plant_counters)
        self.assertEqual(plant_counters["commanding_writer_changes"], 0, plant_counters)
        conflicts = [(e["source"], e["text"]) for e in m.read_events(self.out) if e["code"] == "claim_conflict"]
        for source in ("auv_plant", "auv_recorder"):
            named = [t for s, t in conflicts if s == source]
            self.assertTrue(named, f"{source} said no claim_conflict: {conflicts}")
            self.assertIn("not the auv_mpc the launcher started", named[0])

@unittest.skipIf(cyclone.UNAVAILABLE, cyclone.UNAVAILABLE)
class AFloodThatCostsTicksIsNamed(unittest.TestCase):
    """Realtime, the forger writing a hard-over command (among its other forgeries) for every tick it
    hears, and the MPC stopped (SIGSTOP) for 2.5 s mid-flight: the ticks the plant then flies without
    an answer came while forged commands were dropped. The plant says so (warning "flood", rate-
    limited) and counts them (flooded_ticks), and the outcome's reason says how many ticks the flood
    cost."""
    TICKS = 40

    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_flood_")
        cls.forger = None
        cls.procs = []
        try:
            exe = cyclone.build(cls.dir, "cyclone_forger")
            cls.fly(exe)
        except Exception:
            cls.tearDownClass()
            raise

    @classmethod
    def fly(cls, exe):
        forged = os.path.join(cls.dir, "forger.out")
        with open(forged, "w") as out, open(os.path.join(cls.dir, "forger.log"), "w") as err:
            cls.forger = subprocess.Popen([exe, str(m.Context.domain), "vehicle_1", "1", "120"], stdout=out,
                                          stderr=err, env=cyclone.environment())
        mission = m.mission_variant(cls.dir, "cable_tracking_paper", [("clock: lockstep", "clock: realtime")],
                                    name="flood", ticks=cls.TICKS)
        cls.out = os.path.join(cls.dir, "out")
        env = dict(os.environ, AUV_DOMAIN_ID=str(m.Context.domain), AUV_PARENT_PID=str(os.getpid()))
        procs = {}
        for name, extra in [("auv_recorder", ["--out", cls.out]), ("auv_guidance", []), ("auv_mpc", []),
                            ("auv_plant", [])]:
            with open(os.path.join(cls.dir, f"{name}.log"), "w") as log:
                procs[name] = subprocess.Popen([m.binary(name), mission, *extra], env=env, stdout=log,
                                               stderr=subprocess.STDOUT)
        cls.procs = list(procs.values())

        def forged_ticks():
            with open(forged) as f:
                return len(f.read().split())
        assert m.wait_for(lambda: forged_ticks() >= 10, timeout=60), "the forger heard no flight"
        procs["auv_mpc"].send_signal(signal.SIGSTOP)
        time.sleep(2.5)  # the fault itself: the MPC stopped for five periods (not a wait for anything)
        procs["auv_mpc"].send_signal(signal.SIGCONT)
        cls.recorder_rc = procs["auv_recorder"].wait(timeout=120)
        m.stop_processes(cls.procs + [cls.forger])

    @classmethod
    def tearDownClass(cls):
        m.stop_processes(cls.procs + ([cls.forger] if cls.forger else []))
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_the_ticks_lost_are_named_a_flood_in_the_events_and_the_reason(self):
        self.assertEqual(self.recorder_rc, m.EXIT_TICK_LIMIT, m.tail(os.path.join(self.dir, "auv_recorder.log"), 20))
        metrics = m.read_metrics(self.out)
        floods = [e for e in m.read_events(self.out) if e["code"] == "flood"]
        self.assertTrue(floods, [e["code"] for e in m.read_events(self.out)])
        self.assertTrue(all(e["source"] == "auv_plant" for e in floods), floods)
        self.assertIn("commands the vehicle does not take arrived", floods[0]["text"])
        lost = metrics["processes"]["auv_plant"]["flooded_ticks"]  # the warnings are rate-limited
        self.assertGreaterEqual(lost, len(floods))
        self.assertIn(f"; {lost} tick{'' if lost == 1 else 's'} lost to a flood", metrics["reason"])


if __name__ == "__main__":
    m.main(sys.argv)
