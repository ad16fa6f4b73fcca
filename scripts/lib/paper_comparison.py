"""The calibrated comparison with the paper (issue 17): the zigzag waypoints of
config/missions/waypoints_zigzag_paper.yaml, sized so that Table 1's calm cross-track MSE (distance
to the ideal polyline) is the paper's 45 m^2, flown in calm water, with 1 m/s across the legs'
mean direction (towards 90 deg, as the paper's current "knocks the vehicle off the track") and
along it (towards 0 deg); by the paper's controller (Table 1, the paper's world: linear plant, no
noise, pursuit of the waypoint) and by the shipped default (its guidance and MPC, its world:
nonlinear plant, navigation noise), each with the GA over seeds 1..N and the exact QP.

Rudder effort in forms that do not depend on the mission's length: sum |delta u| per km flown,
rudder std on the straight parts (farther than 3 acceptance radii from every waypoint), and
sum |delta u| per turn (within 3 acceptance radii of an inner waypoint, over the turns)."""
import csv
import math
import os
import statistics

import variants
import yaml

MISSION = "waypoints_zigzag_paper"
WORLDS = [("calm", None), ("1 m/s across (to 90)", (1.0, 90.0)), ("1 m/s along (to 0)", (1.0, 0.0))]


def _seg_dist(px, py, ax, ay, bx, by):
    dx, dy = bx - ax, by - ay
    t = max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)))
    return math.hypot(px - ax - t * dx, py - ay - t * dy)


def measures(log_csv, waypoints, radius_m):
    """Polyline MSE and the three effort measures of one flight's log.csv."""
    with open(log_csv, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["missing"] in ("", "0")]
    d2, straight, per_turn, dist, du_total = [], [], 0.0, 0.0, 0.0
    near = 3.0 * radius_m
    prev = None
    for r in rows:
        x, y, u = float(r["x_m"]), float(r["y_m"]), math.degrees(float(r["rudder_rad"]))
        d2.append(min(_seg_dist(x, y, *waypoints[i], *waypoints[i + 1]) ** 2 for i in range(len(waypoints) - 1)))
        to_wp = [math.hypot(x - wx, y - wy) for wx, wy in waypoints]
        if prev is not None:
            du = abs(u - prev[2])
            du_total += du
            dist += math.hypot(x - prev[0], y - prev[1])
            if min(to_wp[1:-1]) < near:
                per_turn += du
        if min(to_wp) > near:
            straight.append(u)
        prev = (x, y, u)
    turns = len(waypoints) - 2
    return {"mse_polyline_m2": sum(d2) / len(d2),
            "rudder_std_straight_deg": statistics.pstdev(straight) if len(straight) > 1 else None,
            "effort_per_km_deg": du_total / (dist / 1000.0) if dist > 0 else None,
            "effort_per_turn_deg": per_turn / turns if turns > 0 else None}


def flights(root, work, seeds):
    """(label, mission path, results dir) of every flight: controller x solver x world x seed."""
    here = os.path.join(root, "config", "missions")
    base = os.path.join(here, MISSION + ".yaml")
    with open(base) as f:
        zig = yaml.safe_load(f)
    with open(os.path.join(here, "waypoints.yaml")) as f:
        default = yaml.safe_load(f)
    default_changes = {"plant.model": default["plant"]["model"], "plant.noise": default["plant"]["noise"],
                       "guidance": {**default["guidance"], "waypoints": zig["guidance"]["waypoints"]},
                       "mpc": variants.absolute_models(default["mpc"], here),
                       "mission.ticks": default["mission"]["ticks"]}
    out = []
    for controller in ("paper", "default"):
        for world, current in WORLDS:
            for solver, seed in [("ga", s) for s in range(1, seeds + 1)] + [("qp", 1)]:
                name = f"zigzag-{controller}-{solver}{seed if solver == 'ga' else ''}-{world.split(' (')[0]}".replace(" ", "_").replace("/", "_")
                d = os.path.join(work, "comparison", name)
                changes = dict(default_changes) if controller == "default" else {}
                changes["mission.name"] = name
                mpc = variants.absolute_models(changes.get("mpc", zig["mpc"]), here)
                mpc["solver"] = solver
                mpc["ga"] = {**mpc["ga"], "seed": seed}
                changes["mpc"] = mpc
                if current:
                    changes["plant.current"] = {"speed_mps": current[0], "direction_deg": current[1]}
                path = variants.write_mission(base, os.path.join(d, "mission.yaml"), changes)
                out.append(((controller, world, solver, seed), path, os.path.join(d, "results")))
    return out, [tuple(w.values()) for w in zig["guidance"]["waypoints"]]


def markdown(rows, seeds, command):
    """rows: {(controller, world, solver, seed): dict of measures + outcome}."""
    lines = ["## The calibrated comparison with the paper", "",
             f"`{command}`; waypoints `{MISSION}` (calm MSE of Table 1 calibrated to the paper's 45 m^2). GA: median over "
             f"seeds 1..{seeds} (goal reached in k of them); QP: the exact optimum. Paper: Table 1 in the paper's world "
             "(linear plant, no noise, pursuit); default: the shipped guidance and MPC in its world (nonlinear plant, "
             "navigation noise). MSE: distance to the ideal polyline. Effort: sum |du| of the rudder.", "",
             "| controller | solver | world | goal reached | MSE [m^2] | rudder std, straights [deg] | effort per km [deg] | "
             "effort per turn [deg] | paper |", "|---|---|---|---|---|---|---|---|---|"]
    paper_says = {"calm": "MSE ~45 m^2, rudder std ~5 deg", "1 m/s across (to 90)": "MSE ~800 m^2, rudder std ~10 deg"}

    def med(vals):
        vals = [v for v in vals if v is not None]
        return statistics.median(vals) if vals else None

    def f(v, d=1):
        return "n/a" if v is None else f"{v:.{d}f}"

    for controller in ("paper", "default"):
        for world, _ in WORLDS:
            for solver in ("ga", "qp"):
                group = [v for k, v in rows.items() if k[0] == controller and k[1] == world and k[2] == solver]
                if not group:
                    continue
                ok = sum(1 for g in group if g["outcome"] == "goal_reached")
                lines.append(f"| {controller} | {solver} | {world} | {ok}/{len(group)} | "
                             f"{f(med([g['mse_polyline_m2'] for g in group]))} | "
                             f"{f(med([g['rudder_std_straight_deg'] for g in group]), 2)} | "
                             f"{f(med([g['effort_per_km_deg'] for g in group]), 0)} | "
                             f"{f(med([g['effort_per_turn_deg'] for g in group]), 0)} | "
                             f"{paper_says.get(world, '') if controller == 'paper' and solver == 'ga' else ''} |")
    return lines
