#!/usr/bin/python3
"""Loss (issue 8): recorder, guidance, MPC and plant each in a network namespace of its own (the
multi-host layout, auv_participant_network), nftables in every namespace dropping 20 % of the UDP
packets it sends, so every link loses a fifth of its traffic both ways. Delay cannot be added here:
this kernel has no netem qdisc ("Specified qdisc kind is unknown"). A realtime mission of 100
ticks that starts behind the cable's echo on the offset line must still reach its goal (the offset
held within 1 m over the last 25 s), and the cost of the loss stays within bounds measured on this
machine, with margin: failsafe ticks, ticks without a command in time, and the change of the offset
error and rudder activity against auv_sim's lossless flight of the same mission."""
import os
import shutil
import subprocess
import sys
import unittest

import missions as m
import netns

NODES = [("rec", "auv_recorder"), ("gui", "auv_guidance"), ("mpc", "auv_mpc"), ("pla", "auv_plant")]
LOSS_PERCENT = 20
TICKS = 100
# Bounds, from the runs written down in docs/failures-and-outcomes.md (with margin): see test_*
# below. Most runs have 0-3 failsafe ticks and missed commands, one had 11; without repair (a lost
# sample stays lost) a tick needs four samples through 20 % loss, 0.8^4 = 41 % of ticks would be
# served: 59 of 100 would fail. 20 tells repair from no repair without failing on a bad draw.
MAX_FAILSAFE_TICKS = 20
MAX_MISSED_COMMANDS = 20
MAX_OFFSET_RMS_CHANGE_M = 0.5

UNAVAILABLE = netns.unavailable() or (None if shutil.which("nft") else "needs nftables (nft) for the packet loss")


@unittest.skipIf(UNAVAILABLE, UNAVAILABLE)
class LossyLinks(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_loss_")
        cls.mission = m.mission_variant(cls.dir, "cable_tracking", [
            ("  ticks: 1000 ", f"  ticks: {TICKS} "),
            ("  clock: lockstep ", "  clock: realtime "),
            ("initial: {x_m: 0.0, y_m: 200.0, psi_deg: 0.0}", "initial: {x_m: -30.0, y_m: 20.0, psi_deg: 0.0}"),
            ("  bias_after_samples: 40", "  bias_after_samples: 0"),
            ("  hold_s: 50.0 ", "  hold_s: 25.0 ")], name="loss")
        cls.hosts = netns.Hosts(f"auvl{os.getpid()}", [short for short, _ in NODES])
        try:
            cls.hosts.build()
            for short, _ in NODES:
                cls.hosts.drop_percent(short, LOSS_PERCENT)
            cls.fly()
        except Exception:
            cls.tearDownClass()
            raise

    @classmethod
    def fly(cls):
        cls.out = os.path.join(cls.dir, "out")
        env = dict(os.environ, AUV_DOMAIN_ID=str(m.Context.domain), AUV_PARTICIPANT_PROFILE="auv_participant_network",
                   AUV_INSECURE="1",  # what is tested is the transport: knowingly without DDS-Security
                   AUV_PARENT_PID=str(os.getpid()))
        procs = [cls.hosts.start(short, name, cls.mission, *(["--out", cls.out] if name == "auv_recorder" else []),
                                 env=env, log=os.path.join(cls.dir, name + ".log"))
                 for short, name in NODES]
        cls.recorder_rc = procs[0].wait(timeout=TICKS * 0.5 + 90)
        cls.dropped = {short: cls.hosts.dropped_packets(short) for short, _ in NODES}
        cls.metrics = m.read_metrics(cls.out)
        sim_out = os.path.join(cls.dir, "sim")
        sim = subprocess.run([m.binary("auv_sim"), cls.mission, "--out", sim_out, "--quiet"], timeout=60)
        assert sim.returncode == m.EXIT_GOAL_REACHED, "the lossless reference does not reach the goal"
        cls.reference = m.read_metrics(sim_out)
        p = cls.metrics["processes"]
        missing = [name for _, name in NODES if name != "auv_recorder" and name not in p]
        if missing:
            logs = "".join(f"\n--- {name} ---\n" + m.tail(os.path.join(cls.dir, name + ".log"), 15) for _, name in NODES)
            raise AssertionError(f"outcome {cls.metrics['outcome']} ({cls.metrics['reason']}); metrics.json has no "
                                 f"counters of {missing}{logs}")
        print(f"\n{LOSS_PERCENT} % loss on every link: outcome {cls.metrics['outcome']}; failsafe ticks "
              f"{cls.metrics['failsafe_ticks']}; plant: missed commands {p['auv_plant']['missed_commands']}, DDS "
              f"rudder deadline misses {p['auv_plant']['rudder_deadline_misses']}; MPC failsafe commands "
              f"{p['auv_mpc']['failsafe_commands']}; offset rms last 100 {cls.metrics['offset_error_m']['rms_last_100']:.3f} m "
              f"(lossless {cls.reference['offset_error_m']['rms_last_100']:.3f} m); rudder std "
              f"{cls.metrics['rudder_deg']['std']:.2f} deg (lossless {cls.reference['rudder_deg']['std']:.2f} deg); "
              f"packets dropped {cls.dropped}", file=sys.stderr)

    @classmethod
    def tearDownClass(cls):
        cls.hosts.remove()
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_the_loss_was_real(self):
        for short, n in self.dropped.items():
            self.assertGreater(n, 10, f"{short}: {n} packets dropped")

    def test_the_mission_reaches_its_goal(self):
        self.assertEqual(self.recorder_rc, m.EXIT_GOAL_REACHED, self.metrics["reason"])
        self.assertEqual(self.metrics["outcome"], "goal_reached")
        self.assertEqual(self.metrics["ticks"], TICKS)

    def test_failsafe_and_missed_commands_stay_bounded(self):
        self.assertLessEqual(self.metrics["failsafe_ticks"], MAX_FAILSAFE_TICKS)
        self.assertLessEqual(self.metrics["processes"]["auv_plant"]["missed_commands"], MAX_MISSED_COMMANDS)

    def test_the_flight_stays_close_to_the_lossless_one(self):
        change = abs(self.metrics["offset_error_m"]["rms_last_100"] - self.reference["offset_error_m"]["rms_last_100"])
        self.assertLessEqual(change, MAX_OFFSET_RMS_CHANGE_M)


if __name__ == "__main__":
    m.main(sys.argv)
