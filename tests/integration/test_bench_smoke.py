#!/usr/bin/python3
"""Smoke test of the benchmark suite: `scripts/bench.sh --quick` runs to the end and produces every
figure it promises, as numbers, each with its baseline and ratio. Speeds are never asserted here:
a benchmark is not a timed test (targets are judged from a full run, see docs/benchmarks.md).

    /usr/bin/python3 tests/integration/test_bench_smoke.py --build-dir DIR [--domain N] [unittest args]

The bench uses nine DDS domains from N on (N..N+8)."""
import glob
import json
import math
import os
import re
import shutil
import subprocess
import sys
import unittest
import xml.etree.ElementTree as ET

import missions as m

BENCH = os.path.join(m.ROOT, "scripts", "bench.sh")
KEYS = ["ga_step_us_p50", "ga_warm_step_us_p50", "qp_step_us_p50", "floor_shm_us_p99",
        "floor_udp_us_p99", "loop_us_p50", "loop_us_p99", "lockstep_ticks_per_s", "sim_ticks_per_s",
        "realtime_jitter_us_p99", "deadline_misses", "startup_s", "rss_mb_max"]


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


class BenchSmoke(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_bench_")
        cls.out = os.path.join(cls.dir, "bench")
        cls.bench = subprocess.run([BENCH, "--quick", "--no-build", "--build-dir", m.Context.build_dir,
                                  "--out", cls.out, "--domain", str(m.Context.domain)],
                                 capture_output=True, text=True, timeout=500)
        cls.result = None
        latest = os.path.join(cls.out, "latest.json")
        if os.path.exists(latest):
            with open(latest) as f:
                cls.result = json.load(f)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_runs_to_the_end(self):
        self.assertEqual(self.bench.returncode, 0, self.bench.stderr[-3000:])

    def test_every_key_is_a_number(self):
        self.assertIsNotNone(self.result, "no latest.json: " + self.bench.stderr[-3000:])
        for k in KEYS:
            self.assertIn(k, self.result)
            self.assertTrue(is_number(self.result[k]), f"{k} = {self.result[k]!r}")

    def test_every_figure_has_a_baseline_and_a_ratio(self):
        self.assertIsNotNone(self.result, "no latest.json")
        figures = {f["key"]: f for f in self.result["figures"]}
        for k in KEYS:
            self.assertIn(k, figures)
        for key, f in figures.items():
            self.assertTrue(is_number(f["value"]), key)
            self.assertTrue(is_number(f["baseline"]), key)
            self.assertIn("ratio", f, key)
            if f["baseline"]:
                self.assertTrue(is_number(f["ratio"]), key)
                self.assertAlmostEqual(f["ratio"], f["value"] / f["baseline"], delta=1e-9 * abs(f["ratio"]) + 1e-12)

    def test_the_table_is_printed_and_written(self):
        header = re.compile(r"^\| figure \| value \| baseline[^|]*\| ratio \|", re.M)
        self.assertRegex(self.bench.stdout, header)
        reports = glob.glob(os.path.join(self.out, "*.md"))
        self.assertEqual(len(reports), 1, reports)
        with open(reports[0]) as f:
            text = f.read()
        self.assertRegex(text, header)
        for k in KEYS:
            self.assertIn(f"(`{k}`)", text)


class ShmProfile(unittest.TestCase):
    """The shared-memory floor is measured with the opt-in participant profile auv_participant_shm
    of config/qos/auv_qos.xml: the default participant (UDP on 127.0.0.1) with the shared-memory
    transport added, and the same endpoint profiles (one file: nothing to drift apart)."""

    NS = "{http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles}"

    def participant(self, root, name):
        found = [p for p in root.iter(self.NS + "participant") if p.get("profile_name") == name]
        self.assertEqual(len(found), 1, name)
        return found[0]

    def shape(self, e):
        return (e.tag, sorted(e.attrib.items()), (e.text or "").strip(), [self.shape(c) for c in e])

    def test_is_the_default_participant_with_shared_memory(self):
        root = ET.parse(os.path.join(m.ROOT, "config", "qos", "auv_qos.xml")).getroot()
        default = self.participant(root, "auv_participant")
        shm = self.participant(root, "auv_participant_shm")
        ids = lambda p: [t.text for t in p.iter(self.NS + "transport_id")]
        self.assertEqual(ids(default), ["auv_udp_loopback"])
        self.assertEqual(ids(shm), ["auv_shm", "auv_udp_loopback"])
        # everything else (discovery, locators) the same
        for p in (default, shm):
            for transports in p.iter(self.NS + "userTransports"):
                for t in list(transports):
                    transports.remove(t)
            p.attrib.pop("profile_name")
        self.assertEqual(self.shape(default), self.shape(shm))


if __name__ == "__main__":
    unittest.main(argv=m.parse_args(sys.argv))
