#!/usr/bin/python3
"""Integration test of scripts/plot_mission.py on synthetic results folders.

Builds, in a temporary directory, folders shaped like what a mission run writes (log.csv with
the recorder's header, metrics.json): a cable-tracking run, a waypoint run whose heading
crosses +-180 deg, and a killed run (truncated last line, no metrics.json). It runs the script
as a user would, in a subprocess, and checks the PNGs it writes and its exit codes.

Run: /usr/bin/python3 tests/integration/test_plot_mission.py
"""

import importlib.util
import json
import math
import os
import struct
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.normpath(os.path.join(HERE, "..", "..", "scripts", "plot_mission.py"))

HEADER = ("seq,stamp_s,x_m,y_m,psi_rad,u_mps,v_mps,r_radps,p_radps,phi_rad,rudder_rad,status,"
          "target_x_m,target_y_m,target_valid,target_range_m,target_bearing_rad,psi_ref_rad,mode,"
          "los_angle_rad,waypoint_index,waypoints_reached,cross_track_error_m,mission_complete,"
          "delta_cmd_rad,solver,cost,optimal_cost,failsafe")
COLUMNS = HEADER.split(",")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
MIN_PNG_BYTES = 8000  # a figure with axes, text and a curve; an empty canvas is far smaller
T = 0.5  # sample period [s]
SPEED = 1.5  # [m/s]


def row(seq, **values):
    """One log row: every column present, unspecified ones zero, as the recorder writes them."""
    fields = {c: 0 for c in COLUMNS}
    fields.update(seq=seq, stamp_s=seq * T, u_mps=SPEED, optimal_cost="nan")
    fields.update(values)
    return ",".join(str(fields[c]) for c in COLUMNS)


def cable_rows(n, bias=10.0, bias_after=40, failsafe_at=()):
    """A vehicle closing from 190 m to the side onto a line `bias` metres off a cable that runs
    North at y = 10 m, biased pursuit (mode 1) after `bias_after` ticks."""
    rows = []
    for k in range(n):
        tx, ty = SPEED * k * T, 10.0
        x = tx - 60.0 * (1 - math.exp(-k / 80.0))
        y = ty + bias + 190.0 * math.exp(-k / 60.0)
        psi = -0.9 * math.exp(-k / 60.0) + 0.05 * math.sin(k / 7.0)
        mode = 1 if k >= bias_after else 0
        xte = y - (ty + bias) if mode == 1 else math.hypot(tx - x, ty - y)
        cmd = 0.4 * math.sin(k / 9.0) * math.exp(-k / 300.0)
        fs = 1 if k in failsafe_at else 0
        rows.append(row(k, x_m=x, y_m=y, psi_rad=psi, rudder_rad=0.9 * cmd, delta_cmd_rad=cmd,
                        status=fs, failsafe=fs, target_x_m=tx, target_y_m=ty, target_valid=1,
                        psi_ref_rad=-0.9 * math.exp(-k / 60.0), mode=mode,
                        cross_track_error_m=xte, waypoint_index=-1,
                        mission_complete=1 if k == n - 1 else 0))
    return rows


WAYPOINTS = [[100.0, 0.0], [100.0, -100.0], [0.0, -100.0]]


def waypoint_rows():
    """A vehicle flying North, West, then South along the waypoint legs. Flying South its heading
    sits on the +-180 deg seam and wanders across it, the case a naive plot draws as vertical
    lines."""
    rows, k = [], 0
    legs = [((0.0, 0.0), WAYPOINTS[0]), (WAYPOINTS[0], WAYPOINTS[1]), (WAYPOINTS[1], WAYPOINTS[2])]
    for i, ((x0, y0), (x1, y1)) in enumerate(legs):
        length = math.hypot(x1 - x0, y1 - y0)
        steps = int(length / (SPEED * T))
        heading = math.atan2(y1 - y0, x1 - x0)
        for j in range(steps + 1):
            s = j / steps
            wobble = 0.08 * math.sin(j / 5.0)
            xte = 2.0 * math.sin(math.pi * s)
            # Offset sideways by the cross-track error (right of track is positive).
            x = x0 + s * (x1 - x0) - xte * math.sin(heading)
            y = y0 + s * (y1 - y0) + xte * math.cos(heading)
            psi = math.atan2(math.sin(heading + wobble), math.cos(heading + wobble))
            last = i == len(legs) - 1 and j == steps
            reached = i + (1 if j == steps else 0)
            rows.append(row(k, x_m=x, y_m=y, psi_rad=psi, psi_ref_rad=heading, mode=2,
                            rudder_rad=wobble, delta_cmd_rad=wobble * 1.1, waypoint_index=i,
                            waypoints_reached=reached, cross_track_error_m=xte,
                            mission_complete=1 if last else 0))
            k += 1
    return rows


def write_folder(path, rows, metrics=None, tail=""):
    os.makedirs(path, exist_ok=True)
    with open(os.path.join(path, "log.csv"), "w", encoding="utf-8") as f:
        f.write(HEADER + "\n")
        for r in rows:
            f.write(r + "\n")
        f.write(tail)
    if metrics is not None:
        with open(os.path.join(path, "metrics.json"), "w", encoding="utf-8") as f:
            json.dump(metrics, f)


def cable_metrics(ticks):
    return {"mission": "synthetic_cable", "ticks": ticks, "completed": True,
            "rudder_deg": {"mean": 0.1, "std": 9.0, "max_abs": 23.0},
            "cross_track_mse_m2": 500.0, "waypoints_reached": 0, "waypoints_total": 0,
            "rudder_limit_deg": 25, "acceptance_radius_m": 0, "waypoints": [],
            "offset_error_m": {"final": 0.5, "rms_last_100": 0.4, "bias_m": 10},
            "mpc_solve_us": {"p50": 20.0, "p99": 40.0, "max": 100.0}, "failsafe_ticks": 2}


def waypoint_metrics():
    return {"mission": "synthetic_waypoints", "ticks": 400, "completed": True,
            "rudder_deg": {"mean": 0.0, "std": 4.0, "max_abs": 9.0},
            "cross_track_mse_m2": 2.0, "waypoints_reached": 3, "waypoints_total": 3,
            "rudder_limit_deg": 25, "acceptance_radius_m": 10.6, "waypoints": WAYPOINTS,
            "mpc_solve_us": {"p50": 20.0, "p99": 40.0, "max": 100.0}, "failsafe_ticks": 0}


def run_script(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True,
                          timeout=120)


def load_module():
    """The script as a module, to test its angle handling directly."""
    sys.dont_write_bytecode = True  # leave no __pycache__ next to the script
    spec = importlib.util.spec_from_file_location("plot_mission", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


class PlotMissionTest(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory(prefix="plot_mission_test_")
        self.tmp = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()

    def assert_png(self, path):
        self.assertTrue(os.path.isfile(path), f"{path} was not written")
        with open(path, "rb") as f:
            head = f.read(24)
        self.assertEqual(head[:8], PNG_SIGNATURE, f"{path} is not a PNG")
        width, height = struct.unpack(">II", head[16:24])  # IHDR follows the signature
        self.assertGreater(min(width, height), 300, f"{path} is only {width}x{height} px")
        self.assertGreater(os.path.getsize(path), MIN_PNG_BYTES, f"{path} is suspiciously small")

    def assert_wrote_exactly(self, result, folder, names):
        """Each expected figure is a valid PNG, none other is written, stdout names each once."""
        self.assertEqual(result.returncode, 0, result.stderr)
        for name in names:
            self.assert_png(os.path.join(folder, name))
        pngs = sorted(n for n in os.listdir(folder) if n.endswith(".png"))
        self.assertEqual(pngs, sorted(names))
        lines = result.stdout.strip().splitlines()
        self.assertEqual(len(lines), len(names), result.stdout)
        for name in names:
            self.assertEqual(sum(name in line for line in lines), 1, result.stdout)

    def test_cable_mission_writes_trajectory_heading_rudder_offset(self):
        d = os.path.join(self.tmp, "cable")
        write_folder(d, cable_rows(300, failsafe_at=(120, 121)), cable_metrics(300))
        result = run_script(d)
        self.assert_wrote_exactly(result, d, ["trajectory.png", "heading.png", "rudder.png",
                                              "offset.png"])
        self.assertEqual(result.stderr, "", "a complete folder should plot without warnings")

    def test_waypoint_mission_writes_cross_track_not_offset(self):
        d = os.path.join(self.tmp, "waypoints")
        write_folder(d, waypoint_rows(), waypoint_metrics())
        result = run_script(d, "--title", "square")
        self.assert_wrote_exactly(result, d, ["trajectory.png", "heading.png", "rudder.png",
                                              "cross_track.png"])

    def test_killed_run_plots_what_is_there_and_warns(self):
        d = os.path.join(self.tmp, "killed")
        rows = cable_rows(300)[:151]  # stopped long before mission completion
        # The process died mid-write: the last line stops half-way through a row, no newline.
        write_folder(d, rows[:150], metrics=None, tail=rows[150][: len(rows[150]) // 2])
        result = run_script(d)
        self.assert_wrote_exactly(result, d, ["trajectory.png", "heading.png", "rudder.png",
                                              "offset.png"])
        self.assertIn("malformed", result.stderr)
        self.assertIn("metrics.json", result.stderr)

    def test_out_dir_receives_the_figures_instead_of_the_results_folder(self):
        d = os.path.join(self.tmp, "cable")
        out = os.path.join(self.tmp, "figures")
        write_folder(d, cable_rows(120), cable_metrics(120))
        result = run_script(d, "--out-dir", out)
        self.assert_wrote_exactly(result, out, ["trajectory.png", "heading.png", "rudder.png",
                                                "offset.png"])
        self.assertFalse(any(n.endswith(".png") for n in os.listdir(d)))

    def test_several_folders_into_one_out_dir_do_not_overwrite_each_other(self):
        a, b = os.path.join(self.tmp, "run_a"), os.path.join(self.tmp, "run_b")
        write_folder(a, cable_rows(120), cable_metrics(120))
        write_folder(b, waypoint_rows(), waypoint_metrics())
        out = os.path.join(self.tmp, "figures")
        result = run_script(a, b, "--out-dir", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assert_png(os.path.join(out, "run_a", "offset.png"))
        self.assert_png(os.path.join(out, "run_b", "cross_track.png"))
        self.assertEqual(len(result.stdout.strip().splitlines()), 8, result.stdout)

    def test_compare_adds_a_figure_of_both_flights(self):
        # A replay against its recording (auv_replay): the same ticks, other commands.
        a, b = os.path.join(self.tmp, "replay"), os.path.join(self.tmp, "recorded")
        write_folder(a, cable_rows(120, failsafe_at=(60,)), cable_metrics(120))
        write_folder(b, cable_rows(120), cable_metrics(120))
        result = run_script(a, "--compare", b)
        self.assert_wrote_exactly(result, a, ["trajectory.png", "heading.png", "rudder.png",
                                              "offset.png", "compare.png"])
        self.assertFalse(any(n.endswith(".png") for n in os.listdir(b)))
        missing = run_script(a, "--compare", os.path.join(self.tmp, "nowhere"))
        self.assertEqual(missing.returncode, 2, missing.stderr)
        self.assertIn("nowhere: no such results folder", missing.stderr)

    def test_folder_without_log_exits_2_with_one_error_line(self):
        d = os.path.join(self.tmp, "no_log")
        os.makedirs(d)
        result = run_script(d)
        self.assertEqual(result.returncode, 2)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertIn("log.csv", result.stderr)
        self.assertEqual(os.listdir(d), [], "nothing should be written for an unplottable folder")

    def test_missing_folder_exits_2(self):
        result = run_script(os.path.join(self.tmp, "does_not_exist"))
        self.assertEqual(result.returncode, 2)
        self.assertIn("error", result.stderr)

    def test_header_only_log_exits_2_with_one_error_line(self):
        d = os.path.join(self.tmp, "empty")
        write_folder(d, [], cable_metrics(0))
        result = run_script(d)
        self.assertEqual(result.returncode, 2)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertFalse(any(n.endswith(".png") for n in os.listdir(d)))

    def test_zero_byte_log_exits_2(self):
        d = os.path.join(self.tmp, "zero")
        os.makedirs(d)
        open(os.path.join(d, "log.csv"), "w").close()
        result = run_script(d)
        self.assertEqual(result.returncode, 2)

    def test_one_bad_folder_still_plots_the_good_one_and_exits_2(self):
        good, bad = os.path.join(self.tmp, "good"), os.path.join(self.tmp, "bad")
        write_folder(good, cable_rows(120), cable_metrics(120))
        os.makedirs(bad)
        result = run_script(bad, good)
        self.assertEqual(result.returncode, 2)
        self.assert_png(os.path.join(good, "trajectory.png"))

    def test_help_describes_the_options(self):
        result = run_script("--help")
        self.assertEqual(result.returncode, 0)
        for option in ("--out-dir", "--title", "DIR"):
            self.assertIn(option, result.stdout)

    def test_shebang_is_debian_python_with_matplotlib(self):
        with open(SCRIPT, encoding="utf-8") as f:
            self.assertEqual(f.readline().strip(), "#!/usr/bin/python3")


class InternalsTest(unittest.TestCase):
    """The script's angle handling (no 360 deg jump where the heading crosses +-180 deg) and
    its fallbacks when metrics.json is missing."""

    @classmethod
    def setUpClass(cls):
        cls.pm = load_module()

    def test_unwrap_is_continuous_across_the_seam(self):
        psi = [math.pi - 0.05, -math.pi + 0.05, math.pi - 0.05, -math.pi + 0.02]
        out = self.pm.unwrap(psi)
        steps = [abs(b - a) for a, b in zip(out, out[1:])]
        self.assertLess(max(steps), 0.2, out)

    def test_unwrap_keeps_whole_turns(self):
        # Two full turns clockwise in 10 deg steps end 720 deg from the start.
        psi = [self.pm.wrap_pi(math.radians(10 * k)) for k in range(73)]
        out = self.pm.unwrap(psi)
        self.assertAlmostEqual(math.degrees(out[-1] - out[0]), 720.0, places=6)

    def test_unwrap_passes_nan_through_without_breaking_continuity(self):
        out = self.pm.unwrap([3.1, math.nan, -3.1])
        self.assertTrue(math.isnan(out[1]))
        self.assertAlmostEqual(out[2], 3.1 + (2 * math.pi - 6.2), places=9)

    def test_bias_is_recovered_from_the_log_when_metrics_are_missing(self):
        # Without metrics.json the offset line still needs the bias: mode-1 rows carry it as
        # y - y_target - cross_track_error.
        with tempfile.TemporaryDirectory(prefix="plot_mission_test_") as d:
            write_folder(d, cable_rows(120, bias=7.5))
            log = self.pm.read_log(os.path.join(d, "log.csv"))
        mission = self.pm.Mission(d, log, {}, None)
        self.assertAlmostEqual(mission.bias_m, 7.5, places=6)
        self.assertEqual(mission.rudder_limit_deg, 25.0)

    def test_heading_error_is_wrapped(self):
        self.assertAlmostEqual(math.degrees(self.pm.wrap_pi(math.radians(179 - (-179)))), -2.0,
                               places=9)

    def test_a_seabed_cable_is_read_from_the_mission_file_next_to_the_results(self):
        with tempfile.TemporaryDirectory(prefix="plot_mission_test_") as d:
            write_folder(d, cable_rows(120), cable_metrics(120))
            with open(os.path.join(d, "mission.yaml"), "w", encoding="utf-8") as f:
                f.write("plant:\n  target:\n    enabled: true\n    kind: cable\n    cable:\n"
                        "      - {x_m: 0.0, y_m: 10.0}\n      - {x_m: 300.0, y_m: 10.0}\n"
                        "      - {x_m: 500.0, y_m: 210.0}\n")
            log = self.pm.read_log(os.path.join(d, "log.csv"))
            mission = self.pm.Mission(d, log, cable_metrics(120), None)
            self.assertEqual(mission.cable, [(0.0, 10.0), (300.0, 10.0), (500.0, 210.0)])
            result = run_script(d)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertEqual(result.stderr, "")
            # A fleeing point (the paper's missions) has no polyline: the echoes are drawn as before.
            with open(os.path.join(d, "mission.yaml"), "w", encoding="utf-8") as f:
                f.write("plant:\n  target: {enabled: true, kind: fleeing_point, x0_m: 0.0}\n")
            self.assertEqual(self.pm.Mission(d, log, {}, None).cable, [])

    def test_the_offset_line_stays_bias_metres_from_both_legs_of_a_bend(self):
        # A cable north then east (a 90 deg bend to starboard): 10 m to starboard is the inside
        # of the bend, where the mitred corner lies 10 m from each leg.
        line = self.pm.offset_polyline([(0.0, 0.0), (100.0, 0.0), (100.0, 100.0)], 10.0)
        self.assertEqual(len(line), 3)
        for (x, y), (ex, ey) in zip(line, [(0.0, 10.0), (90.0, 10.0), (90.0, 100.0)]):
            self.assertAlmostEqual(x, ex, places=9)
            self.assertAlmostEqual(y, ey, places=9)


if __name__ == "__main__":
    unittest.main()
