#!/usr/bin/python3
"""Fault 7 of issue 8: a results folder on a full disk used to leave log.csv ending in a torn
line, metrics.json stale with a .tmp beside it, and the recorder's error lost with its log (on the
same disk), so the launcher's "its log ends with:" showed nothing. Now the mission is flown into a
256 KiB tmpfs (in a mount namespace of this test's own, gone when it ends), which fills up long
before the 3000 ticks: log.csv ends with its last whole row, metrics.json is whole with no .tmp
left, the launcher exits 4 and says why, naming the file and the error, from the recorder's own
words kept off the full disk."""
import csv
import io
import json
import os
import shutil
import subprocess
import sys
import unittest

import missions as m

SIZE = "256k"


def can_mount_tmpfs(where):
    probe = subprocess.run(["unshare", "--mount", "--propagation", "private", "sh", "-c",
                            f"mount -t tmpfs -o size=16k tmpfs '{where}' && umount '{where}'"],
                           capture_output=True, text=True, timeout=30)
    return probe.returncode == 0, probe.stderr.strip()


class FullDisk(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_fault_disk_")
        cls.disk = os.path.join(cls.dir, "disk")
        os.makedirs(cls.disk)
        ok, why = can_mount_tmpfs(cls.disk)
        if not ok:
            shutil.rmtree(cls.dir, ignore_errors=True)
            raise unittest.SkipTest(f"cannot mount a tmpfs in a mount namespace here ({why or 'unshare failed'})")
        cls.mission = m.mission_variant(cls.dir, "cable_tracking", [("  ticks: 1000 ", "  ticks: 3000 ")], name="full_disk")
        out = os.path.join(cls.disk, "out")
        # The launcher runs inside the namespace; the copy of log.csv and metrics.json to look at is
        # taken there too, before the namespace (and its tmpfs) goes away.
        keep = os.path.join(cls.dir, "kept")
        script = (f"mount -t tmpfs -o size={SIZE} tmpfs '{cls.disk}' || exit 90; "
                  f"{' '.join(m.launcher_command(cls.mission, out))}; rc=$?; "
                  f"mkdir -p '{keep}'; cp -a '{out}/.' '{keep}/' 2>/dev/null; df -k '{cls.disk}' | tail -1 > '{keep}/df.txt'; exit $rc")
        cls.flown = subprocess.run(["unshare", "--mount", "--propagation", "private", "sh", "-c", script],
                                   capture_output=True, text=True, timeout=300)
        cls.kept = keep

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_the_launcher_says_why_naming_the_file_and_the_error(self):
        self.assertEqual(self.flown.returncode, m.EXIT_ABORTED, self.flown.stderr[-3000:])
        last = self.flown.stderr.strip().splitlines()[-1]
        self.assertIn("outcome aborted", last)
        self.assertIn("No space left on device", last)
        self.assertRegex(last, r"/(log|timing|events)\.csv|metrics\.json|mission\.mcap")

    def test_log_csv_ends_with_its_last_whole_row(self):
        with open(os.path.join(self.kept, "log.csv"), newline="") as f:
            text = f.read()
        self.assertTrue(text.endswith("\n"), repr(text[-80:]))
        rows = list(csv.reader(io.StringIO(text)))
        self.assertGreater(len(rows), 10)
        self.assertTrue(all(len(r) == len(rows[0]) for r in rows), "a torn row")
        self.assertEqual([int(r[0]) for r in rows[1:]], list(range(len(rows) - 1)))

    def test_metrics_json_is_whole_and_no_tmp_is_left(self):
        with open(os.path.join(self.kept, "metrics.json")) as f:
            json.load(f)
        self.assertFalse(os.path.exists(os.path.join(self.kept, "metrics.json.tmp")))

    def test_metrics_json_is_final_not_in_progress(self):
        # It used to keep its last periodic version: in_progress, the ticks of a second before. The
        # recorder keeps a reserve of space from the start and gives it back for the last one.
        with open(os.path.join(self.kept, "metrics.json")) as f:
            metrics = json.load(f)
        with open(os.path.join(self.kept, "log.csv"), newline="") as f:
            rows = len(f.read().splitlines()) - 1
        self.assertEqual(metrics["outcome"], "aborted")
        self.assertIn("No space left on device", metrics["reason"])
        self.assertEqual(metrics["ticks"], rows)
        self.assertFalse(os.path.exists(os.path.join(self.kept, ".metrics.reserve")))


if __name__ == "__main__":
    m.main(sys.argv)
