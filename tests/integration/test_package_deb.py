#!/usr/bin/python3
"""The Debian package: cpack -G DEB builds it; its Depends names the runtime packages (Fast DDS,
Fast CDR, yaml-cpp, OpenSSL, cpp-httplib, Python with matplotlib); none of its files names this
machine's source or build tree; and in a fresh debian:12 container (a Docker engine of our own,
started with ../shared/tools/docker-engine beside the repository, reaching only the apt mirror
through its proxy) apt-get installs it, and from / the installed auv_sim and the installed launcher
(auv_run_mission: recorder, guidance, MPC and plant over DDS) fly cable_tracking to goal_reached,
with the build tree's auv_sim log byte for byte. Skipped, saying why, where the engine cannot start
(not root, the tool or its packages missing). The engine is stopped at the end if this test started
it (images kept in the state folder: BUILD/docker-engine, or $AUV_DOCKER_ENGINE_STATE).
About 5 minutes the first time on 2 cores (base image, apt), the times of each step are printed."""
import json
import os
import re
import shutil
import subprocess
import sys
import time
import unittest

import install_tree
import missions as m

RUNTIME_PACKAGES = ["libfastrtps2.9", "libfastcdr1", "libyaml-cpp0.7", "libssl3", "libcpp-httplib0.11", "python3",
                    "python3-matplotlib", "python3-yaml"]
IMAGE = "debian:12"


def engine_tool():
    tool = os.environ.get("AUV_DOCKER_ENGINE") or os.path.join(os.path.dirname(m.ROOT), "shared", "tools",
                                                               "docker-engine")
    return tool if os.access(tool, os.X_OK) else None


def step(name, args, timeout, **kw):
    """Runs one step, bounded; prints how long it took."""
    t0 = time.monotonic()
    r = subprocess.run(args, capture_output=True, text=True, timeout=timeout, **kw)
    print(f"package test: {name}: {time.monotonic() - t0:.0f} s (exit {r.returncode})", file=sys.stderr)
    return r


def same_bytes(a, b):
    with open(a, "rb") as fa, open(b, "rb") as fb:
        return fa.read() == fb.read()


class PackageDeb(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = m.temp_dir("auv_deb_")
        cls.started_engine = False
        cls.tool = engine_tool()
        cls.state = os.environ.get("AUV_DOCKER_ENGINE_STATE") or os.path.join(m.Context.build_dir, "docker-engine")
        cls.engine_env = dict(os.environ, DOCKER_ENGINE_STATE=cls.state)
        pkg_dir = os.path.join(cls.tmp, "pkg")
        cls.cpack = step("cpack -G DEB", ["cpack", "-G", "DEB", "--config",
                                          os.path.join(m.Context.build_dir, "CPackConfig.cmake"), "-B", pkg_dir],
                         600)
        debs = [f for f in os.listdir(pkg_dir) if f.endswith(".deb")] if os.path.isdir(pkg_dir) else []
        cls.deb = os.path.join(pkg_dir, debs[0]) if len(debs) == 1 else None
        cls.pkg_dir = pkg_dir

    @classmethod
    def tearDownClass(cls):
        if cls.started_engine:
            step("docker-engine down", [cls.tool, "down"], 120, env=cls.engine_env)
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_1_package_is_built_with_its_runtime_dependencies(self):
        self.assertEqual(self.cpack.returncode, 0, self.cpack.stdout[-2000:] + self.cpack.stderr[-2000:])
        self.assertIsNotNone(self.deb, "cpack made not exactly one .deb")
        depends = subprocess.run(["dpkg-deb", "-f", self.deb, "Depends"], capture_output=True, text=True,
                                 check=True).stdout
        names = {re.split(r"[ (]", d.strip())[0] for d in depends.split(",")}
        for p in RUNTIME_PACKAGES:
            self.assertIn(p, names, depends)
        listing = subprocess.run(["dpkg-deb", "-c", self.deb], capture_output=True, text=True, check=True).stdout
        for f in ["./usr/bin/auv_sim", "./usr/bin/auv_run_mission", "./usr/share/auv/config/missions/cable_tracking.yaml",
                  "./usr/share/auv/config/qos/auv_qos.xml", "./usr/lib/systemd/system/auv-vehicle@.target"]:
            self.assertIn(f, listing)

    def test_2_no_packaged_file_names_the_source_or_build_tree(self):
        self.assertIsNotNone(self.deb)
        unpacked = os.path.join(self.tmp, "unpacked")
        subprocess.run(["dpkg-deb", "-x", self.deb, unpacked], check=True, timeout=120)
        self.assertEqual(install_tree.files_naming(unpacked, install_tree.machine_paths()), [])
        # The units name the package's prefix, not a staging folder.
        with open(os.path.join(unpacked, "usr", "lib", "systemd", "system", "auv-plant@.service")) as f:
            self.assertRegex(f.read(), r"(?m)^ExecStart=/usr/bin/auv_plant ")

    def test_3_installs_and_flies_in_a_fresh_container(self):
        if self.tool is None:
            self.skipTest("docker-engine not found (../shared/tools/docker-engine beside the repository, or "
                          "$AUV_DOCKER_ENGINE)")
        if os.geteuid() != 0:
            self.skipTest("docker-engine must run as root")
        self.assertIsNotNone(self.deb)
        status = subprocess.run([self.tool, "status"], capture_output=True, text=True, timeout=60, env=self.engine_env)
        up = step("docker-engine up", [self.tool, "up"], 600, env=self.engine_env)
        if up.returncode != 0:
            self.skipTest("the Docker engine cannot start: " + (up.stderr.strip().splitlines() or ["?"])[-1])
        type(self).started_engine = status.returncode != 0
        env = dict(os.environ)
        for k, v in re.findall(r"^export (DOCKER_HOST|DOCKER_CONFIG)=(\S+)$", up.stdout, re.M):
            env[k] = v.strip("'\"")
        self.assertIn("DOCKER_HOST", env, up.stdout)
        docker = "/usr/bin/docker" if os.access("/usr/bin/docker", os.X_OK) else "docker"

        reference = os.path.join(self.tmp, "reference")
        ref = subprocess.run([m.binary("auv_sim"), "cable_tracking", "--out", reference, "--quiet"],
                             capture_output=True, text=True, timeout=300, env=install_tree.env_without_site_config())
        self.assertEqual(ref.returncode, 0, ref.stderr[-2000:])

        out = os.path.join(self.tmp, "out")
        os.makedirs(out)
        script = f"""set -u
t0=$(date +%s)
apt-get update -q >/out/apt.log 2>&1 && apt-get install -y -q --no-install-recommends /pkg/{os.path.basename(self.deb)} >>/out/apt.log 2>&1
echo $? >/out/install.rc
echo "installed in $(( $(date +%s) - t0 )) s" >/out/times.txt
cd /
t0=$(date +%s); auv_sim cable_tracking --out /out/sim --quiet >/out/sim.log 2>&1; echo $? >/out/sim.rc
echo "auv_sim in $(( $(date +%s) - t0 )) s" >>/out/times.txt
t0=$(date +%s); auv_run_mission cable_tracking --out /out/run >/out/run.log 2>&1; echo $? >/out/run.rc
echo "auv_run_mission in $(( $(date +%s) - t0 )) s" >>/out/times.txt
"""
        r = step("debian:12: apt-get install ./deb, fly", [docker, "run", "--rm", "-v", f"{self.pkg_dir}:/pkg:ro",
                                                           "-v", f"{out}:/out", IMAGE, "sh", "-c", script],
                 1200, env=env)
        self.assertEqual(r.returncode, 0, r.stdout[-2000:] + r.stderr[-2000:])

        def read(name):
            with open(os.path.join(out, name)) as f:
                return f.read().strip()

        if os.path.exists(os.path.join(out, "times.txt")):
            print("package test: in the container: " + read("times.txt").replace("\n", ", "), file=sys.stderr)
        self.assertEqual(read("install.rc"), "0", read("apt.log")[-3000:])
        self.assertEqual(read("sim.rc"), "0", read("sim.log")[-2000:])
        with open(os.path.join(out, "sim", "metrics.json")) as f:
            self.assertEqual(json.load(f)["outcome"], "goal_reached")
        for f in ["log.csv", "events.csv"]:
            self.assertTrue(same_bytes(os.path.join(out, "sim", f), os.path.join(reference, f)), f)
        self.assertEqual(read("run.rc"), "0", read("run.log")[-3000:])
        self.assertIn("cable_tracking: outcome goal_reached", read("run.log").splitlines()[-1])
        with open(os.path.join(out, "run", "metrics.json")) as f:
            self.assertEqual(json.load(f)["outcome"], "goal_reached")
        self.assertTrue(same_bytes(os.path.join(out, "run", "log.csv"), os.path.join(reference, "log.csv")))
        self.assertTrue(os.path.getsize(os.path.join(out, "run", "trajectory.png")) > 0)


if __name__ == "__main__":
    m.main(sys.argv)
