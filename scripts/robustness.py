#!/usr/bin/python3
"""The robustness map: flies, with auv_sim, a grid of worlds that disagree with the controller and
says where each controller holds. See scripts/robustness.sh --help for the command line.

Axes, one at a time from the nominal world (the shipped mission as it is):
  coefficients  nr (yaw damping), ndr (rudder authority in yaw) and all yaw terms, x 0.7 .. 1.3
                (the vehicle copy differs, the MPC's yaw model stays: the mismatch is the point)
  speed         1.0 .. 2.0 m/s, the MPC's Nomoto model matched to the speed (d ~ U, f ~ U^2)
  current       0.5 and 1.0 m/s towards 0, 45, ..., 315 deg (clockwise from north, +x); the cable
                mission then flies 2000 ticks (its approach is slower against a current)
crossed with the plant (linear, nonlinear), the controller (paper: Table 1, the mpc section of
cable_tracking_paper.yaml; default: the shipped missions' own mpc section) and the mission
(cable: cable_tracking, waypoints: waypoints).

Per cell: outcome, the limit cycle (amplitude when one was sustained in the goal's window), rudder std over
the last 100 ticks, rudder effort (sum |delta u| per km), cross-track RMS. Beside it, the linear
analysis of the loop (auv_loop_analysis: dominant pole and damping of the unconstrained MPC on the
vehicle's linearisation) at every coefficient and speed point."""
import argparse
import concurrent.futures
import json
import math
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts", "lib"))
import paper_comparison  # noqa: E402
import variants  # noqa: E402
import yaml  # noqa: E402

MISSIONS = {"cable": "cable_tracking", "waypoints": "waypoints"}
CONTROLLERS = {"paper": "cable_tracking_paper", "default": None}  # None: the mission's own mpc
PLANTS = ["linear", "nonlinear"]
DIRECTIONS = list(range(0, 360, 45))
CABLE_TICKS_IN_CURRENT = 2000


def scenarios(quick):
    """(axis, label, vehicle scales, speed, current) of the grid; the nominal world first."""
    out = [("nominal", "nominal", {}, None, None)]
    scales = [0.8, 1.2] if quick else [0.7, 0.8, 0.9, 1.1, 1.2, 1.3]
    groups = ["nr", "ndr"] if quick else ["nr", "ndr", "yaw"]
    for g in groups:
        for s in scales:
            out.append(("coefficients", f"{g} x{s:g}", {g: s}, None, None))
    for u in ([1.0] if quick else [1.0, 1.25, 1.75, 2.0]):
        out.append(("speed", f"{u:g} m/s", {}, u, None))
    for v in ([1.0] if quick else [0.5, 1.0]):
        for d in ([0, 90] if quick else DIRECTIONS):
            out.append(("current", f"{v:g} m/s to {d}", {}, None, (v, d)))
    return out


def model_for_speed(base_model, speed, out):
    """The Nomoto yaw model scaled to another speed: d with U, f with U^2 (vehicle-models.md 2b)."""
    with open(base_model) as f:
        m = yaml.safe_load(f)
    k = speed / float(m["speed_mps"])
    m["d"] = float(m["d"]) * k
    m["f"] = float(m["f"]) * k * k
    m["e"] = float(m["e"]) * k * k
    m["speed_mps"] = speed
    m["produced_by"] = f"{m['produced_by']} scaled to {speed} m/s by scripts/robustness.py"
    with open(out, "w") as f:
        yaml.safe_dump(m, f, sort_keys=False)
    return out


def schedule_at(mpc, speed):
    """An mpc section with a speed schedule, its mpc.model swapped for the schedule's entry at speed."""
    entries = [mpc["model"]] + [e["model"] for e in mpc["model_schedule"]]
    speeds = []
    for path in entries:
        with open(path) as f:
            speeds.append(float(yaml.safe_load(f)["speed_mps"]))
    match = [p for p, s in zip(entries, speeds) if abs(s - speed) < 1e-6]
    if not match:
        raise SystemExit(f"robustness: the speed schedule has no model at {speed} m/s")
    return {**mpc, "model": match[0], "model_schedule": [{"model": p} for p in entries if p != match[0]]}


def cell_files(work, mission, controller, plant, scenario):
    """Writes the vehicle and mission copies of one cell; returns the mission path."""
    axis, label, scales, speed, current = scenario
    name = f"{mission}-{controller}-{plant}-{label}".replace(" ", "_").replace("/", "_")
    d = os.path.join(work, "cells", name)
    os.makedirs(d, exist_ok=True)
    base = os.path.join(ROOT, "config", "missions", MISSIONS[mission] + ".yaml")
    with open(base) as f:
        doc = yaml.safe_load(f)
    here = os.path.dirname(base)
    vehicle = os.path.normpath(os.path.join(here, doc["vehicle"]))
    changes = {"plant.model": plant, "mission.name": name}
    if CONTROLLERS[controller]:
        with open(os.path.join(here, CONTROLLERS[controller] + ".yaml")) as f:
            paper = yaml.safe_load(f)
        changes["mpc"] = variants.absolute_models(paper["mpc"], here)
    vscales = dict(scales)
    if speed is not None:
        vscales["speed_mps"] = speed
    changes["vehicle"] = variants.write_vehicle(vehicle, os.path.join(d, "vehicle.yaml"), vscales)
    path = variants.write_mission(base, os.path.join(d, "mission.yaml"), changes)
    with open(path) as f:
        m = yaml.safe_load(f)
    if speed is not None and "model_schedule" in m["mpc"]:
        # The controller schedules its model by speed: the entry for this speed becomes mpc.model
        # (the one at the vehicle's speed), the old one an entry of the schedule.
        m["mpc"] = schedule_at(m["mpc"], speed)
    elif speed is not None:
        m["mpc"]["model"] = model_for_speed(m["mpc"]["model"], speed, os.path.join(d, "model.yaml"))
        # The paper's fleeing point, where it is one, flees at the vehicle's speed (Eq. 20).
        if m["plant"].get("target", {}).get("kind") == "fleeing_point":
            m["plant"]["target"]["speed_mps"] = speed
    if current is not None:
        m["plant"]["current"] = {"speed_mps": current[0], "direction_deg": float(current[1])}
        # The cable's approach from 190 m off closes at 1.5 m/s in calm water, at 0.5 m/s with
        # 1 m/s setting the vehicle away (about 450 s): the goal's window needs the time after it.
        if mission == "cable":
            m["mission"]["ticks"] = max(int(m["mission"]["ticks"]), CABLE_TICKS_IN_CURRENT)
    with open(path, "w") as f:
        yaml.safe_dump(m, f, sort_keys=False)
    return path, d


def fly(build, mission_path, out):
    p = subprocess.run([os.path.join(build, "services", "sim", "auv_sim"), mission_path, "--out", out, "--quiet"],
                       capture_output=True, text=True, timeout=600)
    try:
        with open(os.path.join(out, "metrics.json")) as f:
            metrics = json.load(f)
    except (OSError, ValueError):
        metrics = None
    return p.returncode, metrics, p.stderr.strip().splitlines()[-1:] or [""]


def analyse(build, mission_path):
    p = subprocess.run([os.path.join(build, "services", "loop_analysis", "auv_loop_analysis"), mission_path, "--json"],
                       capture_output=True, text=True, timeout=60)
    return json.loads(p.stdout) if p.returncode == 0 else None


def summarise(metrics):
    lc = metrics.get("limit_cycle", {})
    sustained_at_end = bool(lc.get("in_goal_window"))  # the recorder's own rule (metrics.json)
    mse = metrics.get("cross_track_mse_m2")
    return {
        "outcome": metrics["outcome"],
        "reason": metrics["reason"],
        "limit_cycle_deg": lc.get("amplitude_deg") if sustained_at_end else 0.0,
        "rudder_std_last_100_deg": metrics["rudder_deg"].get("std_last_100"),
        "effort_deg_per_km": metrics["rudder_deg"].get("effort_per_km"),
        "cross_track_rms_m": math.sqrt(mse) if mse is not None else None,
        # cable: the offset error over the last 100 ticks (the approach from 190 m off is not tracking)
        "offset_rms_last_100_m": metrics.get("offset_error_m", {}).get("rms_last_100"),
        "rudder_std_deg": metrics["rudder_deg"].get("std"),
        "ticks": metrics["ticks"],
    }


def fmt(v, digits=1):
    return "n/a" if v is None else f"{v:.{digits}f}"


MARK = {"goal_reached": "ok", "tick_limit": "TICKS", "goal_missed": "UNCALM", "aborted": "ABORT"}


def write_markdown(path, cells, analysis, grid, command, seconds):
    lines = [f"# Robustness map", "", f"`{command}`: {len(cells)} flights in {seconds:.0f} s.", "",
             "Cell: outcome (ok = goal_reached; TICKS = tick limit; UNCALM = every waypoint but not calm; ABORT), "
             "then rudder std over the last 100 ticks [deg], limit cycle amplitude in the goal's window [deg], and "
             "the offset error RMS over the last 100 ticks (cable) or the cross-track RMS (waypoints) [m]. "
             "Rudder effort (sum |du| per km) and whole-run rudder std in robustness.json.", ""]
    for mission in MISSIONS:
        for controller in CONTROLLERS:
            lines += [f"## {mission}, controller {controller}", "",
                      "| world | " + " | ".join(f"{p} plant" for p in PLANTS) + " |",
                      "|---|" + "---|" * len(PLANTS)]
            for sc in grid:
                row = [sc[1]]
                for plant in PLANTS:
                    c = cells.get((mission, controller, plant, sc[1]))
                    if c is None:
                        row.append("failed to fly")
                        continue
                    track = (f"offset {fmt(c['offset_rms_last_100_m'], 2)} m" if mission == "cable"
                             else f"xte {fmt(c['cross_track_rms_m'])} m")
                    row.append(f"{MARK.get(c['outcome'], c['outcome'])} {fmt(c['rudder_std_last_100_deg'])}° "
                               f"lc {fmt(c['limit_cycle_deg'])}° {track}")
                lines.append("| " + " | ".join(row) + " |")
            failed = [k for k, c in cells.items() if k[0] == mission and k[1] == controller and c["outcome"] != "goal_reached"]
            lines += ["", f"Goal not reached in {len(failed)} of "
                      f"{sum(1 for k in cells if k[0] == mission and k[1] == controller)} cells.", ""]
    lines += ["## Linear analysis (auv_loop_analysis): the unconstrained MPC on the vehicle's linearisation", "",
              "| world | controller | k_psi | k_r | k_u | dominant abs(z) | its damping | least damping | "
              "on its own model abs(z) |", "|---|---|---|---|---|---|---|---|---|"]
    for (controller, label), a in analysis.items():
        if a is None:
            lines.append(f"| {label} | {controller} | analysis failed | | | | | | |")
            continue
        lines.append(f"| {label} | {controller} | {a['k_psi']:.3f} | {a['k_r']:.3f} | {a['k_u']:.3f} | "
                     f"{a['dominant']['magnitude']:.4f} | {a['dominant']['damping']:.3f} | "
                     f"{a['least_damped']['damping']:.3f} | {a['model_dominant']['magnitude']:.4f} |")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def condensed_tables(cells, analysis, grid):
    """The condensed map of docs/paper-and-variants.md, one table per controller: ok, LC +/-amplitude
    (a limit cycle in the goal's window), "m off" (cable goal missed: the offset RMS of the last 100
    ticks), or the outcome; and the linear analysis's least damping."""
    def word(c, mission):
        if c is None:
            return "failed to fly"
        if c["outcome"] == "goal_reached":
            return "ok"
        if c["limit_cycle_deg"]:
            return f"**LC ±{c['limit_cycle_deg']:.0f}°**"
        if mission == "cable" and (c.get("offset_rms_last_100_m") or 0) > 1.0:
            return f"{c['offset_rms_last_100_m']:.1f} m off"
        return {"tick_limit": "ticks ran out", "goal_missed": "not calm", "aborted": "aborted"}.get(c["outcome"], c["outcome"])
    lines = []
    for controller in CONTROLLERS:
        lines += ["", f"## Condensed table (docs/paper-and-variants.md), controller {controller}", "",
                  "| world | cable, linear | cable, nonlinear | waypoints, linear | waypoints, nonlinear | damping (linear analysis) |",
                  "|---|---|---|---|---|---|"]
        for sc in grid:
            row = [word(cells.get((mission, controller, plant, sc[1])), mission) for mission in MISSIONS for plant in PLANTS]
            a = analysis.get((controller, sc[1]))
            damping = "(as nominal)" if sc[0] == "current" else "n/a" if a is None else \
                f"{a['least_damped']['damping']:.3f}" + ("" if a["stable"] else " (unstable)")
            lines.append(f"| {sc[1]} | " + " | ".join(row) + f" | {damping} |")
        missed = sum(1 for k, c in cells.items() if k[1] == controller and c["outcome"] != "goal_reached")
        cycles = sum(1 for k, c in cells.items() if k[1] == controller and c["limit_cycle_deg"])
        lines += ["", f"{controller}: {cycles} of {sum(1 for k in cells if k[1] == controller)} cells end on a limit cycle, "
                  f"{missed} miss their goal."]
    return lines


def plot(out, cells, grid):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    paths = []
    labels = [sc[1] for sc in grid]
    columns = [(c, p) for c in CONTROLLERS for p in PLANTS]
    for mission in MISSIONS:
        track = ("offset_rms_last_100_m", "offset error RMS, last 100 ticks [m]", 5.0) if mission == "cable" else \
            ("cross_track_rms_m", "cross-track RMS [m]", 20.0)
        for key, title, vmax in (("rudder_std_last_100_deg", "rudder std, last 100 ticks [deg]", 20.0), track):
            data = np.full((len(labels), len(columns)), np.nan)
            bad = []
            for i, label in enumerate(labels):
                for j, (controller, plant) in enumerate(columns):
                    c = cells.get((mission, controller, plant, label))
                    if c is None:
                        bad.append((i, j, "?"))
                        continue
                    if c.get(key) is not None:
                        data[i, j] = c[key]
                    if c["outcome"] != "goal_reached":
                        bad.append((i, j, "x" if c["limit_cycle_deg"] == 0 else "LC"))
            fig, ax = plt.subplots(figsize=(6.5, 0.28 * len(labels) + 1.8))
            im = ax.imshow(data, aspect="auto", cmap="viridis", vmin=0, vmax=vmax)
            ax.set_xticks(range(len(columns)), [f"{c}\n{p}" for c, p in columns], fontsize=8)
            ax.set_yticks(range(len(labels)), labels, fontsize=7)
            for i, j, mark in bad:
                ax.text(j, i, mark, ha="center", va="center", color="red", fontsize=8, fontweight="bold")
            ax.set_title(f"{mission}: {title}\nred: goal not reached (LC: limit cycle in the goal's window)", fontsize=9)
            fig.colorbar(im, ax=ax, shrink=0.6)
            fig.tight_layout()
            path = os.path.join(out, f"map_{mission}_{'rudder' if key.startswith('rudder') else 'track'}.png")
            fig.savefig(path, dpi=110)
            plt.close(fig)
            paths.append(path)
    return paths


def compare(args):
    """The calibrated comparison with the paper (scripts/lib/paper_comparison.py), appended to
    robustness.md and written to comparison.json."""
    todo, waypoints = paper_comparison.flights(ROOT, args.out, args.seeds)
    with open(todo[0][1]) as f:
        doc = yaml.safe_load(f)
    with open(os.path.join(ROOT, "config", "vehicles", "nps_auv.yaml")) as f:
        radius = float(doc["guidance"]["acceptance_radius_vehicle_lengths"]) * float(yaml.safe_load(f)["length_m"])
    rows = {}

    def run(job):
        key, path, out = job
        rc, metrics, last = fly(args.build_dir, path, out)
        if metrics is None:
            return key, None, last
        return key, {"outcome": metrics["outcome"], **paper_comparison.measures(os.path.join(out, "log.csv"), waypoints, radius)}, last

    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for i, (key, row, last) in enumerate(pool.map(run, todo), 1):
            if row is None:
                print(f"\nrobustness: comparison {key}: {last[0]}", file=sys.stderr)
            else:
                rows[key] = row
            print(f"\r[comparison {i}/{len(todo)}] {' '.join(map(str, key)):50s}", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    with open(os.path.join(args.out, "comparison.json"), "w") as f:
        json.dump([{"controller": k[0], "world": k[1], "solver": k[2], "seed": k[3], **v} for k, v in rows.items()], f, indent=1)
    with open(os.path.join(args.out, "robustness.md"), "a") as f:
        f.write("\n".join(paper_comparison.markdown(rows, args.seeds, args.command)) + "\n")
    return len(rows) == len(todo)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build-dir", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "robustness"))
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--command", default="scripts/robustness.sh")
    ap.add_argument("--seeds", type=int, default=None,
                    help="GA seeds of the calibrated comparison (default 5, --quick 1; 0: none)")
    args = ap.parse_args()
    if args.seeds is None:
        args.seeds = 1 if args.quick else 5
    os.makedirs(args.out, exist_ok=True)
    grid = scenarios(args.quick)
    jobs = []
    for mission in MISSIONS:
        for controller in CONTROLLERS:
            for plant in PLANTS:
                for sc in grid:
                    jobs.append((mission, controller, plant, sc))
    t0 = time.monotonic()
    cells, done = {}, 0
    print(f"robustness: {len(jobs)} flights ({len(grid)} worlds x {len(MISSIONS)} missions x "
          f"{len(CONTROLLERS)} controllers x {len(PLANTS)} plants), {args.jobs} at a time, into {args.out}",
          file=sys.stderr)

    def run(job):
        mission, controller, plant, sc = job
        path, d = cell_files(args.out, mission, controller, plant, sc)
        return job, fly(args.build_dir, path, os.path.join(d, "results"))

    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for job, (rc, metrics, last) in pool.map(run, jobs):
            done += 1
            mission, controller, plant, sc = job
            key = (mission, controller, plant, sc[1])
            if metrics is None or metrics.get("outcome") in (None, "in_progress"):
                print(f"\nrobustness: {key}: auv_sim exit {rc}: {last[0]}", file=sys.stderr)
            else:
                cells[key] = summarise(metrics)
            elapsed = time.monotonic() - t0
            print(f"\r[{done}/{len(jobs)}] {elapsed:5.0f} s, about {elapsed / done * (len(jobs) - done):4.0f} s left  "
                  f"{mission:9s} {controller:7s} {plant:9s} {sc[1]:18s}", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    # The linear analysis: per controller, at every coefficient and speed point (a current does not
    # change the loop's linearisation: the dynamics are in the water's frame). Plant-independent.
    analysis = {}
    for controller in CONTROLLERS:
        for sc in grid:
            if sc[0] in ("nominal", "coefficients", "speed"):
                path, _ = cell_files(args.out, "cable", controller, "linear", sc)
                analysis[(controller, sc[1])] = analyse(args.build_dir, path)
    seconds = time.monotonic() - t0
    with open(os.path.join(args.out, "robustness.json"), "w") as f:
        json.dump({"command": args.command, "seconds": seconds,
                   "cells": [{"mission": k[0], "controller": k[1], "plant": k[2], "world": k[3], **v}
                             for k, v in cells.items()],
                   "analysis": [{"controller": k[0], "world": k[1], **(v or {})} for k, v in analysis.items()]},
                  f, indent=1)
    write_markdown(os.path.join(args.out, "robustness.md"), cells, analysis, grid, args.command, seconds)
    with open(os.path.join(args.out, "robustness.md"), "a") as f:
        f.write("\n".join(condensed_tables(cells, analysis, grid)) + "\n")
    compared = compare(args) if args.seeds > 0 else True
    pngs = plot(args.out, cells, grid)
    print(f"robustness: {len(cells)}/{len(jobs)} flights in {seconds:.0f} s; "
          f"{sum(1 for c in cells.values() if c['outcome'] != 'goal_reached')} did not reach their goal; "
          f"the calibrated comparison in {time.monotonic() - t0 - seconds:.0f} s; "
          f"{os.path.join(args.out, 'robustness.md')}, {len(pngs)} PNGs", file=sys.stderr)
    return 0 if len(cells) == len(jobs) and compared else 1


if __name__ == "__main__":
    sys.exit(main())
