#!/usr/bin/python3
"""Plot one or more AUV mission results folders as PNG figures.

A mission run (auv_sim or auv_recorder) writes a results folder holding log.csv (one row per
tick) and metrics.json (the run summary). This script turns such a folder into the figures of
the paper "Pure Pursuit Guidance and Model Predictive Control of an AUV for Cable/Pipeline
Tracking":

  trajectory.png   map view, East horizontal and North vertical (paper Figs 8, 11, 13)
  heading.png      heading and its guidance reference, and the heading error (Fig 9)
  rudder.png       commanded and actual rudder against the limits (Figs 10, 12, 14)
  offset.png       cable missions: the offset error once the bias is on
  cross_track.png  waypoint missions: the cross-track error, waypoint acceptances marked
  compare.png      with --compare OTHER: the heading reference and the rudder command of DIR and
                   of OTHER on one time axis, and their differences (an auv_replay against the
                   flight it replayed: scripts/plot_mission.py DIR/replay --compare DIR)

It must work on what a killed run leaves behind, so a malformed last row is skipped with a
warning and a missing metrics.json only costs the annotations that need it.

A seabed cable (plant.target.kind: cable) is drawn as its polyline, with the offset line bias_m to
its starboard, from the mission file: DIR/mission.yaml (written by auv_recorder and auv_sim), or
the file given with --mission. Without one only the echoes are drawn, as for the fleeing point.

Runs with Debian's /usr/bin/python3 (python3-matplotlib); needs only matplotlib and the stdlib,
and python3-yaml for a cable's polyline (without it the echoes are drawn instead).
"""

import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only: no display on build machines and in ctest
import matplotlib.pyplot as plt  # noqa: E402  (must follow the backend choice)
from matplotlib.patches import Circle  # noqa: E402

PROG = "plot_mission"
DEFAULT_RUDDER_LIMIT_DEG = 25.0  # the paper's actuator constraint, used when metrics.json is absent
STATUS_FAILSAFE_RUDDER = 1  # bit of the status column
MODE_PURSUIT, MODE_PURSUIT_BIASED, MODE_WAYPOINT, MODE_HOLD = 0, 1, 2, 3
OFFSET_RMS_WINDOW = 100  # ticks; the recorder's offset_error_m.rms_last_100 uses the same window
DPI = 120

# The log columns this script reads; every one must be present in the header.
COLUMNS = (
    "stamp_s", "x_m", "y_m", "psi_rad", "rudder_rad", "status", "target_x_m", "target_y_m",
    "target_valid", "psi_ref_rad", "mode", "waypoints_reached", "cross_track_error_m",
    "mission_complete", "delta_cmd_rad", "failsafe",
)

# Colours kept the same across figures so a reader can match series between them.
C_VEHICLE, C_TARGET, C_OFFSET, C_WAYPOINT = "tab:blue", "tab:gray", "tab:orange", "tab:purple"
C_CMD, C_ACTUAL, C_LIMIT, C_FAILSAFE = "tab:orange", "tab:blue", "tab:red", "tab:red"


class InputError(Exception):
    """A results folder that cannot be plotted at all (the script exits with code 2)."""


def warn(message):
    print(f"{PROG}: warning: {message}", file=sys.stderr)


# ----------------------------------------------------------------------------------------------
# Reading


def parse_row(row, n_fields, index):
    """One log row as {column: float}, or None when it is malformed (e.g. cut off by a kill)."""
    if len(row) != n_fields:
        return None
    try:
        return {c: float(row[i]) for c, i in index.items()}  # float() also accepts "nan"
    except ValueError:
        return None


def read_log(path):
    """The log as {column: [values]} with one entry per well-formed row."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file (not a results folder, or the run never started)")
    # errors="replace": garbage bytes left by a crash become an unparsable row, not a crash here.
    with open(path, newline="", encoding="utf-8", errors="replace") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if not header:
            raise InputError(f"{path}: empty file, not even a header")
        missing = [c for c in COLUMNS if c not in header]
        if missing:
            raise InputError(f"{path}: header lacks column(s) {', '.join(missing)}")
        index = {c: header.index(c) for c in COLUMNS}
        log = {c: [] for c in COLUMNS}
        bad_lines = []
        try:
            for row in reader:
                if not row:
                    continue  # a blank line carries nothing
                values = parse_row(row, len(header), index)
                if values is None:
                    bad_lines.append(reader.line_num)
                    continue
                for c, v in values.items():
                    log[c].append(v)
        except csv.Error as e:  # e.g. a NUL byte: stop at the damage, keep what came before
            bad_lines.append(reader.line_num)
            warn(f"{path}: unreadable from line {reader.line_num} on ({e}); plotting the rows before")
    if bad_lines:
        where = ", ".join(str(n) for n in bad_lines[:5]) + (" ..." if len(bad_lines) > 5 else "")
        warn(f"{path}: skipped {len(bad_lines)} malformed row(s) at line(s) {where} "
             "(a run killed mid-write leaves a truncated last line)")
    if not log["stamp_s"]:
        raise InputError(f"{path}: no data rows (header only), nothing to plot")
    return log


def read_metrics(path):
    """metrics.json as a dict; {} (with a warning) when it is missing or unreadable."""
    if not os.path.isfile(path):
        warn(f"{path}: not found; plotting with defaults "
             f"(rudder limit {DEFAULT_RUDDER_LIMIT_DEG:g} deg, no waypoints drawn)")
        return {}
    try:
        with open(path, encoding="utf-8") as f:
            metrics = json.load(f)
    except (OSError, ValueError) as e:
        warn(f"{path}: unreadable ({e}); plotting with defaults")
        return {}
    if not isinstance(metrics, dict):
        warn(f"{path}: not a JSON object; plotting with defaults")
        return {}
    return metrics


def number(metrics, *keys):
    """The finite number at metrics[k1][k2]..., or None (the recorder writes NaN as null)."""
    v = metrics
    for k in keys:
        if not isinstance(v, dict) or k not in v:
            return None
        v = v[k]
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        return None
    return float(v)


def read_cable(path):
    """The seabed cable's polyline [(x, y)] of a mission file, or [] when the mission has none (a
    fleeing point, waypoints) or the file cannot be read (with a warning)."""
    if not path or not os.path.isfile(path):
        return []
    try:
        import yaml  # python3-yaml; only a cable's polyline needs it
    except ImportError:
        warn(f"{path}: python3-yaml is not installed; drawing the sonar echoes instead of the cable")
        return []
    try:
        with open(path, encoding="utf-8") as f:
            mission = yaml.safe_load(f)
        target = mission["plant"]["target"]
        if not target.get("enabled") or target.get("kind") != "cable":
            return []
        return [(float(p["x_m"]), float(p["y_m"])) for p in target["cable"]]
    except (OSError, yaml.YAMLError, KeyError, TypeError, ValueError) as e:
        warn(f"{path}: no cable polyline read ({e!r}); drawing the sonar echoes instead")
        return []


def offset_polyline(points, offset):
    """The polyline `offset` metres to starboard (right of the direction of travel, x north, y
    east), mitred at the bends so that it stays `offset` from both legs."""
    normals = []
    for (x0, y0), (x1, y1) in zip(points, points[1:]):
        a = math.atan2(y1 - y0, x1 - x0)
        normals.append((-math.sin(a), math.cos(a)))
    out = [(points[0][0] + offset * normals[0][0], points[0][1] + offset * normals[0][1])]
    for (x, y), n0, n1 in zip(points[1:-1], normals, normals[1:]):
        k = offset / max(1.0 + n0[0] * n1[0] + n0[1] * n1[1], 1e-6)
        out.append((x + k * (n0[0] + n1[0]), y + k * (n0[1] + n1[1])))
    out.append((points[-1][0] + offset * normals[-1][0], points[-1][1] + offset * normals[-1][1]))
    return out


def waypoints_from(metrics):
    """The mission's waypoints as [(x, y)], skipping entries that are not two numbers."""
    out = []
    for w in metrics.get("waypoints") or []:
        if (isinstance(w, (list, tuple)) and len(w) == 2
                and all(isinstance(c, (int, float)) and not isinstance(c, bool) for c in w)):
            out.append((float(w[0]), float(w[1])))
        else:
            warn(f"metrics.json: ignoring malformed waypoint {w!r}")
    return out


# ----------------------------------------------------------------------------------------------
# Derived quantities


def wrap_pi(a):
    """An angle in [-pi, pi]."""
    return math.atan2(math.sin(a), math.cos(a))


def unwrap(angles):
    """A continuous copy of angles (rad): each step is taken the short way round; NaN stays NaN."""
    out, last_raw, last_out = [], None, None
    for a in angles:
        if not math.isfinite(a):
            out.append(math.nan)
            continue
        last_out = a if last_raw is None else last_out + wrap_pi(a - last_raw)
        last_raw = a
        out.append(last_out)
    return out


def masked(values, keep):
    """values with NaN where keep is false, so matplotlib breaks the line there instead of
    drawing a straight segment across the gap."""
    return [v if k else math.nan for v, k in zip(values, keep)]


def flag(v):
    """A 0/1 log column as a bool; NaN counts as false."""
    return math.isfinite(v) and v != 0


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else math.nan


def std(values):
    """Sample standard deviation, as the recorder computes it."""
    if len(values) < 2:
        return math.nan
    m = sum(values) / len(values)
    return math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1))


def fmt(v, unit="", digits=2):
    return "n/a" if v is None or not math.isfinite(v) else f"{v:.{digits}f}{unit}"


class Mission:
    """What the figures need from one results folder: the log plus the metrics, with fallbacks
    computed from the log where metrics.json is missing."""

    def __init__(self, folder, log, metrics, title, mission_file=None):
        self.log = log
        self.metrics = metrics
        self.cable = read_cable(mission_file or os.path.join(folder, "mission.yaml"))
        self.name = title or metrics.get("mission") or os.path.basename(os.path.normpath(folder))
        self.t = log["stamp_s"]
        self.rudder_limit_deg = number(metrics, "rudder_limit_deg") or DEFAULT_RUDDER_LIMIT_DEG
        self.waypoints = waypoints_from(metrics)
        self.acceptance_radius_m = number(metrics, "acceptance_radius_m")
        mode = log["mode"]
        self.biased = [m == MODE_PURSUIT_BIASED for m in mode]
        self.waypoint_rows = [m == MODE_WAYPOINT for m in mode]
        self.target_valid = [flag(v) for v in log["target_valid"]]
        self.failsafe = [(math.isfinite(s) and (int(s) & STATUS_FAILSAFE_RUDDER) != 0) or flag(f)
                         for s, f in zip(log["status"], log["failsafe"])]
        self.completed = any(flag(v) for v in log["mission_complete"])
        self.offset_errors = [e for e, b in zip(log["cross_track_error_m"], self.biased) if b]
        self.bias_m = number(metrics, "offset_error_m", "bias_m")
        if self.bias_m is None and self.offset_errors:
            self.bias_m = self._bias_from_log()

    @property
    def is_cable(self):
        return any(self.target_valid) or any(self.biased)

    @property
    def is_waypoint(self):
        return any(self.waypoint_rows) or bool(self.waypoints)

    def _bias_from_log(self):
        # In mode 1 cross_track_error = y - (y_target + bias), so the bias is recoverable (for a
        # fleeing point, or a cable along x).
        log = self.log
        cands = sorted(y - ty - e for y, ty, e, b in zip(log["y_m"], log["target_y_m"],
                                                           log["cross_track_error_m"], self.biased) if b)
        return cands[len(cands) // 2]

    def final_offset(self):
        v = number(self.metrics, "offset_error_m", "final")
        return v if v is not None else (self.offset_errors[-1] if self.offset_errors else None)

    def offset_rms(self):
        v = number(self.metrics, "offset_error_m", "rms_last_100")
        return v if v is not None else rms(self.offset_errors[-OFFSET_RMS_WINDOW:])

    def cross_track_mse(self):
        v = number(self.metrics, "cross_track_mse_m2")
        if v is not None:
            return v
        # The recorder averages over waypoint and biased-pursuit ticks; do the same.
        errs = [e for e, m in zip(self.log["cross_track_error_m"], self.log["mode"])
                if m in (MODE_WAYPOINT, MODE_PURSUIT_BIASED)]
        return sum(e * e for e in errs) / len(errs) if errs else None

    def waypoints_reached(self):
        v = number(self.metrics, "waypoints_reached")
        return int(v) if v is not None else int(max(self.log["waypoints_reached"]))

    def waypoints_total(self):
        v = number(self.metrics, "waypoints_total")
        return int(v) if v is not None else (len(self.waypoints) or None)

    def acceptance_instants(self):
        """[(time, waypoint number)] for each tick where the reached count goes up."""
        out, prev = [], 0
        for t, n in zip(self.t, self.log["waypoints_reached"]):
            while n > prev:
                prev += 1
                out.append((t, prev))
        return out


# ----------------------------------------------------------------------------------------------
# Figures


def save(fig, path):
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    print(f"wrote {path}")


def map_figsize(east, north):
    """A figure shape close to the data's, so an equal-aspect map does not end up as a sliver."""
    fe = [v for v in east if math.isfinite(v)]
    fn = [v for v in north if math.isfinite(v)]
    span_e = max(max(fe) - min(fe), 1.0)
    span_n = max(max(fn) - min(fn), 1.0)
    ratio = min(max(span_n / span_e, 0.6), 1.4)  # height / width, clamped for legend and title
    return (8.0, 8.0 * ratio) if ratio <= 1.0 else (8.0 / ratio + 1.0, 8.0)


def draw_cable(ax, m):
    log = m.log
    if m.cable:
        # The cable lies still: its polyline, the echoes along it, the offset line beside it.
        ax.plot([y for _, y in m.cable], [x for x, _ in m.cable], color=C_TARGET, lw=2.5, alpha=0.6,
                label="cable (seabed)")
        ax.plot(masked(log["target_y_m"], m.target_valid), masked(log["target_x_m"], m.target_valid), ".",
                color="black", ms=1.5, alpha=0.5, label="sonar echoes")
        if m.bias_m is not None and any(m.biased):
            line = offset_polyline(m.cable, m.bias_m)
            ax.plot([y for _, y in line], [x for x, _ in line], color=C_OFFSET, ls="--", lw=1.2,
                    label=f"offset line ({m.bias_m:g} m to starboard of the cable)")
        return
    ax.plot(masked(log["target_y_m"], m.target_valid), masked(log["target_x_m"], m.target_valid),
            color=C_TARGET, lw=2.5, alpha=0.6, label="cable (sonar target)")
    if m.bias_m is not None and any(m.biased):
        keep = [b and v for b, v in zip(m.biased, m.target_valid)]
        offset_e = [ty + m.bias_m for ty in log["target_y_m"]]
        ax.plot(masked(offset_e, keep), masked(log["target_x_m"], keep), color=C_OFFSET, ls="--",
                lw=1.2, label=f"offset line (cable + {m.bias_m:g} m bias)")


def draw_waypoints(ax, m):
    if not m.waypoints:
        return
    # The guidance flies the first leg from the start position, so draw that leg too.
    legs = [(m.log["x_m"][0], m.log["y_m"][0])] + m.waypoints
    ax.plot([y for _, y in legs], [x for x, _ in legs], color=C_WAYPOINT, ls="--", lw=1.0,
            label="legs")
    ax.plot([y for _, y in m.waypoints], [x for x, _ in m.waypoints], "D", color=C_WAYPOINT,
            ms=5, label="waypoints")
    for i, (x, y) in enumerate(m.waypoints, start=1):
        ax.annotate(str(i), (y, x), xytext=(7, 5), textcoords="offset points", color=C_WAYPOINT,
                    fontweight="bold")
        if m.acceptance_radius_m:
            ax.add_patch(Circle((y, x), m.acceptance_radius_m, fill=False, color=C_WAYPOINT,
                                ls=":", lw=1.0,
                                label=(f"acceptance circle ({m.acceptance_radius_m:g} m)"
                                       if i == 1 else None)))


def trajectory_title(m):
    if m.is_cable and any(m.biased):
        return (f"{m.name}: final offset error {fmt(m.final_offset(), ' m')}, "
                f"rms last {OFFSET_RMS_WINDOW} ticks {fmt(m.offset_rms(), ' m')}")
    if m.is_waypoint:
        total = m.waypoints_total()
        return (f"{m.name}: cross-track MSE {fmt(m.cross_track_mse(), ' m²', 1)}, "
                f"waypoints reached {m.waypoints_reached()}/{total if total is not None else '?'}")
    return m.name


def plot_trajectory(m, path):
    log = m.log
    east, north = list(log["y_m"]), list(log["x_m"])
    extent_e, extent_n = list(east), list(north)
    if m.is_cable:
        extent_e += masked(log["target_y_m"], m.target_valid)
        extent_n += masked(log["target_x_m"], m.target_valid)
        # The cable as far as the vehicle flew along it, not to its far end (20 km on the default).
        fn = [v for v in north if math.isfinite(v)] or [0.0]
        fe = [v for v in east if math.isfinite(v)] or [0.0]
        near = [(x, y) for x, y in m.cable
                if min(fn) - 200 <= x <= max(fn) + 200 and min(fe) - 200 <= y <= max(fe) + 200]
        extent_e += [y for _, y in near]
        extent_n += [x for x, _ in near]
    extent_e += [y for _, y in m.waypoints]
    extent_n += [x for x, _ in m.waypoints]
    fig, ax = plt.subplots(figsize=map_figsize(extent_e, extent_n))
    if m.is_cable:
        draw_cable(ax, m)
    draw_waypoints(ax, m)
    ax.plot(east, north, color=C_VEHICLE, lw=1.5, label="AUV track")
    ax.plot(east[0], north[0], "o", color="tab:green", ms=8, label="start")
    end_label = "end" if m.completed else "last logged position (run incomplete)"
    ax.plot(east[-1], north[-1], "s", color="black", ms=7, label=end_label)
    if m.cable:
        # A cable may run on for kilometres past the flight: frame the flight, not the whole cable.
        fe = [v for v in extent_e if math.isfinite(v)]
        fn = [v for v in extent_n if math.isfinite(v)]
        pad_e, pad_n = 0.05 * max(max(fe) - min(fe), 20.0), 0.05 * max(max(fn) - min(fn), 20.0)
        ax.set_xlim(min(fe) - pad_e, max(fe) + pad_e)
        ax.set_ylim(min(fn) - pad_n, max(fn) + pad_n)
    # datalim keeps the axes box filling the figure and widens the limits to make 1 m = 1 m.
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("East y [m]")
    ax.set_ylabel("North x [m]")
    ax.set_title(trajectory_title(m), fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8, framealpha=0.85)
    fig.tight_layout()
    save(fig, path)


def plot_heading(m, path):
    log = m.log
    psi = unwrap(log["psi_rad"])
    err = [wrap_pi(p - r) for p, r in zip(log["psi_rad"], log["psi_ref_rad"])]
    # The reference is drawn at heading minus heading error: it then follows the same turns as the
    # heading and the gap between the two curves is exactly the error plotted below.
    ref = [p - e for p, e in zip(psi, err)]
    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(9, 6),
                                   gridspec_kw={"height_ratios": [2, 1]})
    ax1.plot(m.t, [math.degrees(r) for r in ref], color=C_CMD, ls="--", lw=1.2,
             label="reference ψ_ref (guidance)")
    ax1.plot(m.t, [math.degrees(p) for p in psi], color=C_VEHICLE, lw=1.2, label="heading ψ")
    ax1.set_ylabel("heading [deg]\n(unwrapped, clockwise from North)")
    ax1.set_title(f"{m.name}: heading and guidance reference", fontsize=10)
    ax1.legend(loc="best", fontsize=8)
    ax1.grid(True, alpha=0.3)
    ax2.plot(m.t, [math.degrees(e) for e in err], color=C_VEHICLE, lw=1.0)
    ax2.axhline(0.0, color="black", lw=0.6)
    ax2.set_ylabel("heading error\nψ − ψ_ref [deg]")
    ax2.set_xlabel("time [s]")
    ax2.grid(True, alpha=0.3)
    fig.tight_layout()
    save(fig, path)


def plot_rudder(m, path):
    log = m.log
    cmd = [math.degrees(d) for d in log["delta_cmd_rad"]]
    act = [math.degrees(d) for d in log["rudder_rad"]]
    lim = m.rudder_limit_deg
    fig, ax = plt.subplots(figsize=(9, 4.5))
    ax.plot(m.t, cmd, color=C_CMD, lw=1.0, label=f"commanded (MPC), std {fmt(std(cmd), '°', 1)}")
    ax.plot(m.t, act, color=C_ACTUAL, lw=1.0, label=f"actual, std {fmt(std(act), '°', 1)}")
    ax.axhline(lim, color=C_LIMIT, ls="--", lw=1.0, label=f"±{lim:g}° limit")
    ax.axhline(-lim, color=C_LIMIT, ls="--", lw=1.0)
    n_failsafe = sum(m.failsafe)
    if n_failsafe:
        ax.plot([t for t, f in zip(m.t, m.failsafe) if f], [a for a, f in zip(act, m.failsafe) if f],
                "x", color=C_FAILSAFE, ms=6, label=f"rudder failsafe ({n_failsafe} ticks)")
    # Head room above the limit line keeps the legend off the traces.
    ax.set_ylim(-1.3 * lim, 1.55 * lim)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("rudder δ [deg]")
    ax.set_title(f"{m.name}: rudder deflection (commanded std {fmt(std(cmd), '°', 1)})", fontsize=10)
    ax.legend(loc="upper center", ncol=4 if n_failsafe else 3, fontsize=8)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    save(fig, path)


def plot_offset(m, path):
    log = m.log
    err = masked(log["cross_track_error_m"], m.biased)
    biased_t = [t for t, b in zip(m.t, m.biased) if b]
    # The error starts at the full stand-off distance, so a second panel zooms on the window the
    # rms figure is taken over, where the settled error is visible at all.
    zoom = len(biased_t) > OFFSET_RMS_WINDOW
    fig, axes = plt.subplots(2 if zoom else 1, 1, figsize=(9, 6 if zoom else 4), squeeze=False)
    ax = axes[0][0]
    what = ("distance to starboard of the estimated cable line − bias" if m.cable
            else "y − (y_cable + bias)")
    ax.plot(m.t, err, color=C_VEHICLE, lw=1.2, label=f"offset error: {what}")
    ax.axhline(0.0, color="black", lw=0.6)
    ax.axvline(biased_t[0], color=C_OFFSET, ls=":", lw=1.0, label=f"bias on (t = {biased_t[0]:g} s)")
    ax.set_ylabel("offset error [m]")
    ax.set_title(f"{m.name}: offset error, final {fmt(m.final_offset(), ' m')}, "
                 f"rms last {OFFSET_RMS_WINDOW} ticks {fmt(m.offset_rms(), ' m')}", fontsize=10)
    ax.legend(loc="best", fontsize=8)
    ax.grid(True, alpha=0.3)
    if zoom:
        t_last = biased_t[-OFFSET_RMS_WINDOW:]
        e_last = m.offset_errors[-OFFSET_RMS_WINDOW:]
        ax2 = axes[1][0]
        ax2.plot(t_last, e_last, color=C_VEHICLE, lw=1.2)
        ax2.axhline(0.0, color="black", lw=0.6)
        ax2.set_ylabel("offset error [m]")
        ax2.set_title(f"last {OFFSET_RMS_WINDOW} ticks (rms {fmt(m.offset_rms(), ' m')})", fontsize=9)
        ax2.grid(True, alpha=0.3)
        ax2.set_xlabel("time [s]")
    else:
        ax.set_xlabel("time [s]")
    fig.tight_layout()
    save(fig, path)


def plot_cross_track(m, path):
    fig, ax = plt.subplots(figsize=(9, 4.5))
    ax.plot(m.t, masked(m.log["cross_track_error_m"], m.waypoint_rows), color=C_VEHICLE, lw=1.2,
            label="cross-track error")
    ax.axhline(0.0, color="black", lw=0.6)
    instants = m.acceptance_instants()
    for i, (t, n) in enumerate(instants):
        ax.axvline(t, color=C_WAYPOINT, ls=":", lw=1.0, label="waypoint accepted" if i == 0 else None)
        # Number at the top edge, in axes coordinates so it stays put whatever the data range.
        ax.annotate(f"WP{n}", (t, 1.0), xycoords=("data", "axes fraction"), xytext=(2, -12),
                    textcoords="offset points", color=C_WAYPOINT, fontsize=8)
    total = m.waypoints_total()
    ax.set_title(f"{m.name}: cross-track error, MSE {fmt(m.cross_track_mse(), ' m²', 1)}, "
                 f"waypoints reached {m.waypoints_reached()}/{total if total is not None else '?'}",
                 fontsize=10)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("cross-track error [m]\n(signed distance to the active leg)")
    ax.legend(loc="lower right", fontsize=8)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    save(fig, path)


# ----------------------------------------------------------------------------------------------
# Driver


def plot_compare(m, other, other_name, path):
    """The heading reference and the rudder command of two flights of the same ticks (a replay and
    the flight it replayed), and this one minus the other."""
    n = min(len(m.t), len(other.t))
    t = m.t[:n]
    series = (("psi_ref_rad", "heading reference ψ_ref [deg]", True),
              ("delta_cmd_rad", "rudder command δ [deg]", False))
    fig, axes = plt.subplots(4, 1, sharex=True, figsize=(9, 9),
                             gridspec_kw={"height_ratios": [2, 1, 2, 1]})
    for k, (column, label, angle) in enumerate(series):
        a, b = m.log[column][:n], other.log[column][:n]
        ax, dax = axes[2 * k], axes[2 * k + 1]
        ax.plot(t, [math.degrees(v) for v in b], color=C_ACTUAL, lw=1.6, label=f"{other_name}")
        ax.plot(t, [math.degrees(v) for v in a], color=C_CMD, lw=1.0, ls="--", label=f"{m.name}")
        ax.set_ylabel(label)
        ax.legend(loc="best", fontsize=8)
        ax.grid(True, alpha=0.3)
        diff = [math.degrees(wrap_pi(x - y) if angle else x - y) for x, y in zip(a, b)]
        dax.plot(t, diff, color=C_VEHICLE, lw=1.0)
        dax.axhline(0.0, color="black", lw=0.6)
        dax.set_ylabel("difference [deg]")
        dax.grid(True, alpha=0.3)
    axes[0].set_title(f"{m.name} against {other_name}: heading reference and rudder command", fontsize=10)
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    save(fig, path)


def load_folder(folder, title=None, mission_file=None):
    if not os.path.isdir(folder):
        raise InputError(f"{folder}: no such results folder")
    log = read_log(os.path.join(folder, "log.csv"))
    return Mission(folder, log, read_metrics(os.path.join(folder, "metrics.json")), title, mission_file)


def plot_folder(folder, out_dir, title, mission_file=None, compare=None):
    """Write every figure the folder's data supports into out_dir (and compare.png against the
    results folder compare, when given)."""
    m = load_folder(folder, title, mission_file)
    os.makedirs(out_dir, exist_ok=True)
    plot_trajectory(m, os.path.join(out_dir, "trajectory.png"))
    plot_heading(m, os.path.join(out_dir, "heading.png"))
    plot_rudder(m, os.path.join(out_dir, "rudder.png"))
    if any(m.biased):
        plot_offset(m, os.path.join(out_dir, "offset.png"))
    if any(m.waypoint_rows):
        plot_cross_track(m, os.path.join(out_dir, "cross_track.png"))
    if compare:
        other = load_folder(compare)
        plot_compare(m, other, os.path.basename(os.path.normpath(compare)) or compare,
                     os.path.join(out_dir, "compare.png"))


def output_dirs(folders, out_dir):
    """Where each folder's figures go. Several folders sharing one --out-dir get a sub-folder each
    (named after the results folder) so their figures do not overwrite each other."""
    if out_dir is None:
        return list(folders)
    if len(folders) == 1:
        return [out_dir]
    dirs, used = [], set()
    for f in folders:
        base = os.path.basename(os.path.normpath(f)) or "results"
        name, k = base, 2
        while name in used:
            name, k = f"{base}-{k}", k + 1
        used.add(name)
        dirs.append(os.path.join(out_dir, name))
    return dirs


def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="plot_mission.py",
        description="Plot AUV mission results folders (log.csv + metrics.json) as PNG figures: "
                    "trajectory.png, heading.png, rudder.png, and offset.png (cable missions) or "
                    "cross_track.png (waypoint missions).",
        epilog="Exit codes: 0 all figures written; 1 a figure could not be written; "
               "2 bad command line, or a folder without a readable, non-empty log.csv.")
    p.add_argument("dirs", nargs="+", metavar="DIR", help="results folder written by a mission run")
    p.add_argument("--out-dir", metavar="D",
                   help="write the figures here instead of into each DIR "
                        "(with several DIRs: into D/<name of DIR>/)")
    p.add_argument("--title", metavar="T", help="name used in the figure titles instead of the "
                                                "mission name from metrics.json")
    p.add_argument("--mission", metavar="FILE",
                   help="the mission file flown, for a seabed cable's polyline (default: DIR/mission.yaml)")
    p.add_argument("--compare", metavar="OTHER",
                   help="also write compare.png: DIR's heading reference and rudder command against "
                        "those of the results folder OTHER (e.g. an auv_replay against its recording)")
    return p.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    rc = 0
    for folder, out in zip(args.dirs, output_dirs(args.dirs, args.out_dir)):
        try:
            plot_folder(folder, out, args.title, args.mission, args.compare)
        except InputError as e:
            print(f"{PROG}: error: {e}", file=sys.stderr)
            rc = max(rc, 2)
        except OSError as e:  # e.g. an output folder that cannot be written
            print(f"{PROG}: error: {folder}: {e}", file=sys.stderr)
            rc = max(rc, 1)
    return rc


if __name__ == "__main__":
    sys.exit(main())
