#!/usr/bin/python3
"""A hostile peer on the vehicle's partition: a Cyclone DDS participant that is none of the
project's processes (tests/integration/interop/cyclone_forger.c) writes, for every tick it hears,
a state 500 m off, a target, a heading reference 2 rad off that says the mission is complete, a
hard-over rudder command and an abort event, all well-formed, in range and for the tick in hand.
Only this vehicle's processes count (their discovery announcement says who they are): the lockstep
mission flies bit-identical to auv_sim to its tick limit, and each process counts the forged
samples it dropped. Skipped, saying why, without Cyclone DDS."""
import os
import shutil
import subprocess
import sys
import unittest

import missions as m
from test_interop_cyclone import UNAVAILABLE

TICKS = 400


@unittest.skipIf(UNAVAILABLE, UNAVAILABLE)
class HostilePeerIsIgnored(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_hostile_")
        cls.forger = None
        cls.procs = []
        try:
            cls.build_forger()
            cls.fly()
        except Exception:
            cls.tearDownClass()
            raise

    @classmethod
    def build_forger(cls):
        gen = subprocess.run(["idlc", "-l", "c", os.path.join(m.ROOT, "idl", "auv_msgs.idl")], cwd=cls.dir,
                             capture_output=True, text=True, timeout=60)
        if gen.returncode != 0:
            raise AssertionError("idlc failed: " + gen.stderr)
        cls.exe = os.path.join(cls.dir, "cyclone_forger")
        cc = subprocess.run(["cc", "-O1", "-Wall", "-I", cls.dir, "-o", cls.exe,
                             os.path.join(m.ROOT, "tests", "integration", "interop", "cyclone_forger.c"),
                             os.path.join(cls.dir, "auv_msgs.c"), "-lddsc"],
                            capture_output=True, text=True, timeout=120)
        if cc.returncode != 0:
            raise AssertionError("cc failed: " + cc.stderr)

    @classmethod
    def fly(cls):
        cyclone_env = dict(os.environ,
                           CYCLONEDDS_URI="file://" + os.path.join(m.ROOT, "config", "interop", "cyclonedds.xml"))
        cls.forger_log = os.path.join(cls.dir, "forger.log")
        with open(os.path.join(cls.dir, "forger.out"), "w") as out, open(cls.forger_log, "w") as err:
            cls.forger = subprocess.Popen([cls.exe, str(m.Context.domain), "vehicle_1", "1", str(TICKS - 1), "120"],
                                          stdout=out, stderr=err, env=cyclone_env)
        cls.mission = m.mission_variant(cls.dir, "cable_tracking", [("  ticks: 1000 ", f"  ticks: {TICKS} ")],
                                        name="hostile")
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
        # Lockstep flies a tick in milliseconds: the forger must be in place before the flight
        # starts, hearing the plant's state. The plant waits for the MPC (its start gate); the MPC
        # then gets the forger's samples as soon as they match (transient local keeps them).
        def forger_hears_the_plant():
            with open(cls.forger_log) as f:
                return "hears 1 writers of auv/state" in f.read()
        assert m.wait_for(forger_hears_the_plant, timeout=30), "the forger never heard the plant: " + \
            m.tail(cls.forger_log, 10)
        start("auv_mpc")
        cls.recorder_rc = recorder.wait(timeout=120)
        m.stop_processes(cls.procs + [cls.forger])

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
        # The forger heard the flight and wrote for most of its ticks (lockstep ticks come fast: it
        # may miss some), so the check above is not of a quiet bus.
        self.assertGreaterEqual(self.forged_ticks(), 10, m.tail(self.forger_log, 20))
        processes = m.read_metrics(self.out)["processes"]
        for name, counter in [("auv_guidance", "samples_not_from_vehicle_side"),
                              ("auv_mpc", "samples_not_from_vehicle_side"),
                              ("auv_mpc", "refs_not_from_guidance"),
                              ("auv_plant", "commands_not_from_mpc"),
                              ("auv_plant", "refs_not_from_guidance"),
                              ("auv_recorder", "samples_not_from_this_vehicle")]:
            self.assertGreater(processes[name][counter], 0, f"{name}.{counter}: {processes[name]}")


if __name__ == "__main__":
    m.main(sys.argv)
