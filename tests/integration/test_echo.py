#!/usr/bin/python3
"""auv_echo during a 30-tick realtime mission (through the launcher): --list names every topic's
writers and readers with their QoS and what they match (the monitor's wildcard readers included, no
writer of the tools'), states printed as JSON are the log's rows field for field, text lines for the
commands, nothing for another vehicle; tools on the domain do not make a launch refuse; every
program answers --help, --example and --interface."""
import json
import os
import shutil
import subprocess
import sys
import unittest

import missions as m

TICKS = 30


def tool(name):
    return os.path.join(m.Context.build_dir, "services", name.replace("auv_", ""), name)


class EchoDuringAMission(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_echo_")
        cls.env = dict(os.environ, AUV_DOMAIN_ID=str(m.Context.domain), AUV_PARENT_PID=str(os.getpid()))
        cls.procs = []
        try:
            cls.fly()
        except Exception:
            cls.tearDownClass()
            raise

    @classmethod
    def run_tool(cls, *args, timeout=60):
        return subprocess.run([tool("auv_echo"), *args], capture_output=True, text=True, timeout=timeout, env=cls.env)

    @classmethod
    def fly(cls):
        # A monitor on the domain first: a reader of every vehicle (partition vehicle_*).
        with open(os.path.join(cls.dir, "monitor.log"), "w") as f:
            cls.procs.append(subprocess.Popen([tool("auv_monitor"), "--port", "0"], env=cls.env, stdout=f,
                                              stderr=subprocess.STDOUT))
        # The tools are not a vehicle's processes: the launch's preflight does not refuse.
        cls.preflight = subprocess.run([m.binary("auv_recorder"), "cable_tracking_paper", "--preflight"],
                                       capture_output=True, text=True, timeout=30, env=cls.env)
        mission = m.mission_variant(cls.dir, "cable_tracking_paper", [], "short", ticks=TICKS)
        cls.out = os.path.join(cls.dir, "out")
        cls.launcher = subprocess.Popen(m.launcher_command(mission, cls.out, "--clock", "realtime"),
                                        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=cls.env)
        cls.procs.append(cls.launcher)
        if not m.wait_for(lambda: m.rows_in(os.path.join(cls.out, "log.csv")) >= 2, 60):
            raise AssertionError("the mission did not start")
        cls.listing = cls.run_tool("--list", "--json", "--wait", "3")
        cls.listing_text = cls.run_tool("--list", "--wait", "2")
        cls.states = cls.run_tool("auv/state", "--json", "--count", "8", "--timeout", "30")
        cls.rudder = cls.run_tool("auv/rudder", "--count", "2", "--timeout", "20")
        cls.other = cls.run_tool("auv/state", "--vehicle", "2", "--count", "1", "--timeout", "3")
        cls.launcher_rc = cls.launcher.wait(timeout=TICKS * 0.5 + 90)
        cls.launcher_stderr = cls.launcher.stderr.read()

    @classmethod
    def tearDownClass(cls):
        m.stop_processes(cls.procs)  # only what this test started, by PID
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_tools_do_not_count_as_serving_a_vehicle(self):
        self.assertEqual(self.preflight.returncode, 0, self.preflight.stderr)
        self.assertEqual(self.launcher_rc, m.EXIT_TICK_LIMIT, self.launcher_stderr)

    def test_list_shows_endpoints_qos_and_matches(self):
        self.assertEqual(self.listing.returncode, 0, self.listing.stderr)
        data = json.loads(self.listing.stdout)
        topics = {t["topic"]: t["endpoints"] for t in data["topics"]}
        for topic in ("auv/state", "auv/target", "auv/heading_ref", "auv/rudder", "auv/event", "auv/counters"):
            self.assertIn(topic, topics, sorted(topics))
        state = topics["auv/state"]
        writers = [e for e in state if e["kind"] == "writer"]
        self.assertEqual([w["participant"] for w in writers], ["auv_plant"])
        w = writers[0]
        self.assertEqual(w["type"], "auv::msg::VehicleState")
        self.assertEqual((w["reliable"], w["durability"], w["deadline_s"], w["partitions"]),
                         (True, "transient_local", 0.75, ["vehicle_1"]))
        self.assertEqual(w["liveliness_lease_s"], 1)
        # The plant's state reaches guidance, the MPC, the recorder and the monitor (vehicle_*).
        self.assertEqual(sorted(w["matches"]), ["auv_guidance", "auv_monitor", "auv_mpc", "auv_recorder"], w)
        monitor_readers = [e for e in state if e["participant"] == "auv_monitor"]
        self.assertEqual([(e["kind"], e["partitions"]) for e in monitor_readers], [("reader", ["vehicle_*"])])
        self.assertEqual(monitor_readers[0]["matches"], ["auv_plant"])
        # The tools write on no topic; auv_echo lists none of its own endpoints.
        for topic, endpoints in topics.items():
            for e in endpoints:
                self.assertNotEqual(e["participant"], "auv_echo", topic)
                if e["participant"] == "auv_monitor":
                    self.assertEqual(e["kind"], "reader", topic)
        names = sorted(p["name"] for p in data["participants"])
        for program in ("auv_guidance", "auv_monitor", "auv_mpc", "auv_plant", "auv_recorder"):
            self.assertIn(program, names)
        monitor = next(p for p in data["participants"] if p["name"] == "auv_monitor")
        self.assertIn("program=auv_monitor", monitor["user_data"])
        self.assertIn("side=control", monitor["user_data"])
        # The text form says the same for a person.
        self.assertEqual(self.listing_text.returncode, 0, self.listing_text.stderr)
        self.assertIn("auv/state  [auv::msg::VehicleState]", self.listing_text.stdout)
        self.assertRegex(self.listing_text.stdout, r"writer auv_plant  reliable transient_local deadline 0\.75 s "
                                                   r"liveliness manual_by_topic 1 s partitions vehicle_1\n      matches: ")

    def test_states_are_the_logged_rows(self):
        self.assertEqual(self.states.returncode, 0, self.states.stderr)
        samples = [json.loads(line) for line in self.states.stdout.splitlines()]
        self.assertEqual(len(samples), 8)
        rows = {int(r["seq"]): r for r in m.read_log(self.out)}
        self.assertEqual(len(rows), TICKS)
        seqs = [s["seq"] for s in samples]
        self.assertEqual(seqs, sorted(seqs), seqs)
        # The plant writes tick 0 twice (once before the mission clock starts, so that every path
        # is open) and lockstep re-sends a waiting tick: a repeated seq is the same sample again.
        for a, b in zip(samples, samples[1:]):
            if a["seq"] == b["seq"]:
                self.assertEqual(a, b, f"tick {a['seq']} written twice with different content")
        self.assertGreaterEqual(len(set(seqs)), len(seqs) - 1, seqs)
        columns = {"stamp": "stamp_s", "x": "x_m", "y": "y_m", "psi": "psi_rad", "u": "u_mps", "v": "v_mps",
                   "r": "r_radps", "p": "p_radps", "phi": "phi_rad", "rudder": "rudder_rad"}
        for s in samples:
            self.assertEqual((s["topic"], s["type"], s["vehicle_id"]), ("auv/state", "auv::msg::VehicleState", 1))
            row = rows[s["seq"]]
            for field, column in columns.items():
                self.assertEqual(s[field], float(row[column]), f"tick {s['seq']} {field}")
            self.assertEqual(s["status"], int(row["status"]))
            self.assertEqual(-1 if s["applied_seq"] == 2**64 - 1 else s["applied_seq"], int(row["applied_seq"]))

    def test_commands_as_text(self):
        self.assertEqual(self.rudder.returncode, 0, self.rudder.stderr)
        lines = self.rudder.stdout.splitlines()
        self.assertEqual(len(lines), 2)
        for line in lines:
            self.assertRegex(line, r"^auv/rudder vehicle_id=1 seq=\d+ stamp=[0-9.]+ delta=\S+ solver=0 cost=\S+ "
                                   r"optimal_cost=\S+ solve_time_us=\S+ failsafe=false$")

    def test_another_vehicle_is_not_heard(self):
        self.assertEqual(self.other.returncode, 1)
        self.assertEqual(self.other.stdout, "")
        self.assertIn("0 of 1 samples of auv/state in 3 s", self.other.stderr)


class EveryToolAnswers(unittest.TestCase):
    def test_help_example_interface(self):
        for name in ("auv_echo", "auv_monitor"):
            for flag in ("--help", "--example", "--interface"):
                r = subprocess.run([tool(name), flag], capture_output=True, text=True, timeout=30)
                self.assertEqual(r.returncode, 0, f"{name} {flag}: {r.stderr}")
                self.assertTrue(r.stdout.strip(), f"{name} {flag} printed nothing")
        r = subprocess.run([tool("auv_echo"), "auv/nothing"], capture_output=True, text=True, timeout=30)
        self.assertEqual(r.returncode, 2)
        self.assertIn("unknown topic 'auv/nothing'", r.stderr)
        r = subprocess.run([tool("auv_echo")], capture_output=True, text=True, timeout=30)
        self.assertEqual(r.returncode, 2)


if __name__ == "__main__":
    m.main(sys.argv)
