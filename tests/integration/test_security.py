#!/usr/bin/python3
"""DDS-Security (config/security, scripts/make_security.sh): a mission flown with credentials
completes, while on the same domain a recorder without credentials, and one whose certificate comes
from another CA, receive nothing; a valid identity without permission for a topic cannot even create
its reader; and a participant with the recorder's valid certificate that calls itself the plant (its
participant name, its discovery USER_DATA, the source of its abort events: tests/integration/helpers/
secure_impostor.cpp) is not believed: it blocks no launch, its aborts end no mission, and it is
said. Skipped, saying why, without openssl."""
import os
import re
import shutil
import signal
import subprocess
import sys
import unittest

import missions as m

MAKE = os.path.join(m.ROOT, "scripts", "make_security.sh")


def impostor():
    return os.path.join(m.Context.build_dir, "tests", "integration", "auv_test_impostor")


@unittest.skipUnless(shutil.which("openssl"), "needs openssl to make the credentials")
class SecuredMission(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.spies = {}
        try:
            cls.fly_with_spies()
        except Exception:
            cls.tearDownClass()  # unittest does not call it when setUpClass fails
            raise

    @classmethod
    def fly_with_spies(cls):
        cls.dir = m.temp_dir("auv_security_")
        cls.trusted, cls.other_ca = os.path.join(cls.dir, "trusted"), os.path.join(cls.dir, "other_ca")
        subprocess.run([MAKE, cls.trusted], check=True, capture_output=True, timeout=60)
        subprocess.run([MAKE, cls.other_ca, "--ca-name", "some other CA"], check=True, capture_output=True, timeout=60)
        env = dict(os.environ, AUV_DOMAIN_ID=str(m.Context.domain), AUV_PARENT_PID=str(os.getpid()))
        env.pop("AUV_SECURITY_DIR", None)
        for name, creds in (("no_credentials", None), ("other_ca", cls.other_ca)):
            out = os.path.join(cls.dir, "spy_" + name)
            cmd = [m.binary("auv_recorder"), "cable_tracking_paper", "--out", out]
            if creds:
                cmd += ["--security-dir", creds]
            # To a file, not a pipe: Fast DDS logs every refused handshake, and a full pipe would block it.
            log = open(os.path.join(cls.dir, f"spy_{name}.log"), "w")
            cls.spies[name] = (out, subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT))
        # The recorder's identity filed as the plant's: the impostor's participant is "auv_plant" and
        # announces program=auv_plant, vehicle 1; only its certificate says CN=auv_recorder.
        cls.posing_plant = os.path.join(cls.dir, "posing_plant")
        shutil.copytree(cls.trusted, cls.posing_plant)
        for ext in ("_cert.pem", "_key.pem"):
            shutil.copy(os.path.join(cls.trusted, "auv_recorder" + ext), os.path.join(cls.posing_plant, "auv_plant" + ext))
        log = open(os.path.join(cls.dir, "spy_impostor.log"), "w")
        cls.spies["impostor"] = (None, subprocess.Popen(
            [impostor(), str(m.Context.domain), cls.posing_plant, "auv_plant", "1", "120"], env=env, stdout=log,
            stderr=subprocess.STDOUT))
        cls.out = os.path.join(cls.dir, "secured")
        secured_env = dict(env, AUV_SECURITY_DIR=cls.trusted)
        cls.flown = subprocess.run(m.launcher_command("cable_tracking_paper", cls.out), env=secured_env,
                                   capture_output=True, text=True, timeout=120)
        cls.fly_against_the_impostor(secured_env)
        for _, (_, p) in cls.spies.items():  # only the processes this test started, by PID
            p.send_signal(signal.SIGTERM)
        for _, (_, p) in cls.spies.items():
            p.wait(timeout=20)
        cls.spy_output = {}
        for n in cls.spies:
            with open(os.path.join(cls.dir, f"spy_{n}.log")) as f:
                cls.spy_output[n] = f.read()[-2000:]

    @classmethod
    def fly_against_the_impostor(cls, env):
        # A lockstep flight takes about a second, so its processes are started in turn: the
        # recorder, guidance and the plant, then (once the recorder's reader of auv/event has
        # matched the impostor's writer, so its aborts reach the recorder during the flight) the
        # MPC, which opens the plant's start gate.
        cls.impostor_out = os.path.join(cls.dir, "against_impostor")
        procs = []

        def start(name, *extra):
            with open(os.path.join(cls.dir, f"against_{name}.log"), "w") as log:
                procs.append(subprocess.Popen([m.binary(name), "cable_tracking_paper", *extra], env=env, stdout=log,
                                              stderr=subprocess.STDOUT))
            return procs[-1]

        try:
            impostor_log = os.path.join(cls.dir, "spy_impostor.log")

            def counts():
                with open(impostor_log) as f:
                    return [int(n) for n in re.findall(r"auv/event matched by (\d+) readers", f.read())]
            before = len(counts())  # the launcher's recorder matched it too
            recorder = start("auv_recorder", "--out", cls.impostor_out)
            start("auv_guidance")
            start("auv_plant")
            # a match more (this recorder's reader) after the start
            cls.impostor_matched = m.wait_for(
                lambda: any(b > a for a, b in zip(([0] + counts())[before:], counts()[before:])), timeout=60)
            start("auv_mpc")
            cls.against_rc = recorder.wait(timeout=120)
        finally:
            m.stop_processes(procs)
        with open(os.path.join(cls.dir, "against_auv_recorder.log"), errors="replace") as f:
            cls.against_recorder = f.read()

    @classmethod
    def tearDownClass(cls):
        for _, (_, p) in cls.spies.items():
            if p.poll() is None:
                p.kill()
                p.wait(timeout=10)
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_the_credentialed_mission_completes(self):
        # the paper's 300 ticks end short of the offset: exit 3, every tick flown
        self.assertEqual(self.flown.returncode, m.EXIT_TICK_LIMIT, self.flown.stderr[-3000:])
        m.assert_flown_to_its_tick_limit(self, m.read_metrics(self.out), 300)

    def test_a_participant_without_credentials_receives_nothing(self):
        out, _ = self.spies["no_credentials"]
        self.assertEqual(m.rows_in(os.path.join(out, "log.csv")), 0, self.spy_output["no_credentials"])

    def test_a_certificate_of_another_ca_receives_nothing(self):
        out, _ = self.spies["other_ca"]
        self.assertEqual(m.rows_in(os.path.join(out, "log.csv")), 0, self.spy_output["other_ca"])

    def test_another_programs_certificate_announcing_the_plant_blocks_no_launch(self):
        # Its USER_DATA claims this vehicle's plant; its certificate is the recorder's. Before, the
        # launch's preflight believed the claim and refused to start (exit 5, nothing flown).
        self.assertEqual(self.flown.returncode, m.EXIT_TICK_LIMIT, self.flown.stderr[-3000:])
        self.assertNotIn("impostor", m.read_metrics(self.out).get("reason", ""))

    def test_another_programs_certificate_announcing_the_plant_ends_no_mission(self):
        # Its aborts name auv_plant. Before, the recorder took them for the plant's: the mission
        # ended "aborted: auv_plant: an impostor's abort" (exit 4).
        self.assertTrue(self.impostor_matched, "the recorder's reader never matched the impostor's writer")
        said = self.against_recorder
        self.assertEqual(self.against_rc, m.EXIT_TICK_LIMIT, said[-3000:])
        metrics = m.read_metrics(self.impostor_out)
        m.assert_flown_to_its_tick_limit(self, metrics, 300)
        self.assertNotIn("impostor", metrics.get("reason", ""))
        self.assertRegex(said, r"auv_recorder: warning: participant \"auv_plant\" \([0-9a-f]{24}\) is not taken for "
                               r"what it announces: it announces program=auv_plant, but its certificate is "
                               r"CN=auv_recorder", said[-3000:])
        self.assertIn("dropped an event (impostor)", said)

    def test_an_identity_without_permission_cannot_read(self):
        # Guidance's valid identity posing as the recorder: it may read state and target, not the
        # heading reference or the rudder, so the recorder cannot create its readers.
        posing = os.path.join(self.dir, "posing")
        shutil.copytree(self.trusted, posing)
        for ext in ("_cert.pem", "_key.pem"):
            shutil.copy(os.path.join(posing, "auv_guidance" + ext), os.path.join(posing, "auv_recorder" + ext))
        env = dict(os.environ, AUV_DOMAIN_ID=str(m.Context.domain))
        run = subprocess.run([m.binary("auv_recorder"), "cable_tracking_paper", "--out", os.path.join(self.dir, "posing_out"),
                              "--security-dir", posing], env=env, capture_output=True, text=True, timeout=60)
        self.assertEqual(run.returncode, 1, run.stdout + run.stderr)
        self.assertIn("cannot create the reader of auv/heading_ref", run.stderr)


@unittest.skipUnless(shutil.which("openssl"), "needs openssl to make the credentials")
class AnotherVehiclesCertificate(unittest.TestCase):
    """Credentials per vehicle (scripts/make_security.sh --vehicle N, one CA): vehicle 2's valid plant
    certificate announcing itself as vehicle 1's plant is not taken for it. Before, only the program
    was proven: vehicle 1's launch was refused (exit 5, "already served by auv_plant")."""

    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_security_vehicle_")
        cls.impostor = None
        try:
            cls.v1, cls.v2 = os.path.join(cls.dir, "vehicle_1"), os.path.join(cls.dir, "vehicle_2")
            subprocess.run([MAKE, cls.v1, "--vehicle", "1"], check=True, capture_output=True, timeout=60)
            subprocess.run([MAKE, cls.v2, "--vehicle", "2", "--ca", cls.v1], check=True, capture_output=True,
                           timeout=60)
            env = dict(os.environ, AUV_DOMAIN_ID=str(m.Context.domain), AUV_PARENT_PID=str(os.getpid()))
            env.pop("AUV_SECURITY_DIR", None)
            cls.impostor_log = os.path.join(cls.dir, "impostor.log")
            with open(cls.impostor_log, "w") as log:
                cls.impostor = subprocess.Popen([impostor(), str(m.Context.domain), cls.v2, "auv_plant", "1", "120"],
                                                env=env, stdout=log, stderr=subprocess.STDOUT)
            cls.out = os.path.join(cls.dir, "out")
            cls.flown = subprocess.run(m.launcher_command("cable_tracking_paper", cls.out),
                                       env=dict(env, AUV_SECURITY_DIR=cls.v1), capture_output=True, text=True,
                                       timeout=120)
        except Exception:
            cls.tearDownClass()
            raise

    @classmethod
    def tearDownClass(cls):
        if cls.impostor:
            m.stop_processes([cls.impostor])
        shutil.rmtree(cls.dir, ignore_errors=True)

    def said(self):
        text = self.flown.stdout + self.flown.stderr
        logs = os.path.join(self.out, "logs")
        for name in sorted(os.listdir(logs)) if os.path.isdir(logs) else []:
            with open(os.path.join(logs, name), errors="replace") as f:
                text += f.read()
        return text

    def test_the_certificate_names_the_vehicle_and_the_launch_flies(self):
        self.assertEqual(self.flown.returncode, m.EXIT_TICK_LIMIT, self.flown.stderr[-3000:])
        m.assert_flown_to_its_tick_limit(self, m.read_metrics(self.out), 300)
        self.assertIn("it announces vehicle=1, but its certificate is vehicle 2's (OU=vehicle_2)", self.said())


if __name__ == "__main__":
    unittest.main(argv=m.parse_args(sys.argv))
