#!/usr/bin/python3
"""Flies every mission with every guidance / MPC variant in auv_sim and prints one markdown table
beside the paper's figures (the variant table of docs/paper-and-variants.md), then the
current-direction sweep of the current mission for every variant. Each variant is the shipped
mission file with a few keys changed; the changed copies and the results go to results/compare/.

    scripts/compare_variants.py [--build-dir DIR] [--out DIR] [--seeds N] [--jobs J] [--no-directions]

With --seeds N every cell is the median over GA seeds 1..N (default 1: the shipped seed). The
direction sweep flies waypoints_current with its 1 m/s current towards 0, 45, ..., 315 deg
(clockwise from north, +x; the legs run east, +y, so 90 is along the track) and reports, per
variant, the mean over the eight directions and the worst one (each a median over the seeds)."""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import re
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# What the paper printed (section 4), and what it can be compared with: see docs/paper-and-variants.md.
PAPER = {
    "cable_tracking": "Figs 8–10: no figure printed",
    "waypoints": "MSE ≈ 45 m², rudder std ≈ 5° (other waypoints)",
    "waypoints_current": "MSE ≈ 800 m², rudder std ≈ 10° (other waypoints, +y current)",
}
DIRECTIONS = list(range(0, 360, 45))
# The variants are measured in the paper's world (linear plant, no noise, the fleeing point, pursuit,
# Table 1): each row's mission is flown from its *_paper file; the cable over 1000 ticks, not the
# paper's 300, to see its steady state. (The shipped missions of the same names fly the default's
# world: scripts/robustness.sh measures that.)
FILES = {"cable_tracking": ("cable_tracking_paper", [("  ticks: 300 ", "  ticks: 1000 ")]),
         "waypoints": ("waypoints_paper", []),
         "waypoints_current": ("waypoints_current_paper", [])}
STEADY_FROM_TICK = 500  # the cable's steady state: the rudder std over ticks 500..999


def ga_block(encoding="binary", bits=12, gray=True, selection="sus", fitness="inverse", first=("hold", "zero")):
    """The mpc.ga section of a variant: Table 1's numbers, then the variant's GA."""
    lines = ["    population: 100", "    generations: 10", "    mutation_probability: 0.05",
             "    crossover_probability: 0.1", "    elites: 1", "    seed: 1", f"    encoding: {encoding}"]
    if encoding == "binary":
        lines += [f"    bits_per_gene: {bits}", f"    gray_code: {'true' if gray else 'false'}"]
    lines.append(f"    selection: {selection}")
    if selection != "tournament":
        lines.append(f"    fitness: {fitness}")
    if first:
        keys = {"hold": "hold", "zero": "zero", "previous": "previous_plan"}
        lines.append("    first_generation: {" + ", ".join(f"{keys[k]}: true" for k in first) + "}")
    return ("GA", "\n".join(lines) + "\n")


# The GA rows: the shipped default first, then the paper's GA read other ways, then a real-coded GA.
GA_ROWS = [
    ("GA (shipped): binary 12 bits, Gray, SUS on 1/J, seeds hold + zero", []),
    ("GA: binary 12 bits, roulette on 1/J, random start (the paper, no a-priori knowledge)",
     [ga_block(gray=False, selection="roulette", first=())]),
    ("GA: binary 12 bits, Gray, SUS on 1/J, random start", [ga_block(first=())]),
    ("GA: binary 12 bits, roulette on worst J − J, random start", [ga_block(gray=False, selection="roulette",
                                                                            fitness="window", first=())]),
    ("GA: binary 12 bits, Gray, roulette on 1/J, seeds hold + zero", [ga_block(selection="roulette")]),
    ("GA: binary 12 bits, no Gray code, SUS on 1/J, seeds hold + zero", [ga_block(gray=False)]),
    ("GA: binary 12 bits, Gray, SUS on 1/J, seed hold only", [ga_block(first=("hold",))]),
    ("GA: shipped + previous plan shifted (warm start)", [ga_block(first=("hold", "zero", "previous"))]),
    ("GA: real-coded, tournament, random start", [ga_block(encoding="real", selection="tournament", first=())]),
    ("GA: real-coded, tournament, warm start (previous plan)", [ga_block(encoding="real", selection="tournament",
                                                                         first=("previous",))]),
]

ILOS = [("  steering: pursuit ", "  steering: ilos "), ("  # lookahead_m: 20.0 ", "  lookahead_m: 20.0 "),
        ("  # ilos_kappa: 1.0 ", "  ilos_kappa: 1.0 ")]
LOS = [("  steering: pursuit ", "  steering: los "), ("  # lookahead_m: 20.0 ", "  lookahead_m: 20.0 ")]
QP = [("  solver: ga ", "  solver: qp ")]
OFFSET_FREE = [("\n  ga:", "\n  offset_free: {enabled: true, filter_gain: 0.3}\n  ga:")]
IDENTIFIED = [("nps_auv_u1_5.yaml", "nps_auv_u1_5_identified.yaml")]

# (mission, variant name, replacements in the mission file)
VARIANTS = [("cable_tracking", name, repl) for name, repl in GA_ROWS] + [
    ("cable_tracking", "exact QP instead of the GA", QP),
    ("cable_tracking", "GA (shipped), identified yaw model (auv_identify)", IDENTIFIED),
    ("cable_tracking", "true PNG, N = 3, GA (shipped)", [("  law: pure_pursuit ", "  law: png "),
                                                        ("  navigation_constant: 1.0 ", "  navigation_constant: 3.0 ")]),
]
for mission in ("waypoints", "waypoints_current"):
    VARIANTS += [(mission, "pursuit of the waypoint, " + name, repl) for name, repl in GA_ROWS] + [
        (mission, "pursuit, exact QP", QP),
        (mission, "LOS (Δ 20 m), GA", LOS),
        (mission, "integral LOS (Δ 20 m, κ 1), GA", ILOS),
        (mission, "pursuit, offset-free GA", OFFSET_FREE),
        (mission, "integral LOS, offset-free GA", ILOS + OFFSET_FREE),
        (mission, "integral LOS, offset-free QP", ILOS + OFFSET_FREE + QP),
    ]


def replace_ga(text, block):
    """The mission's mpc.ga section (its line and every line indented below it) replaced by block."""
    at = text.find("\n  ga:")
    if at < 0:
        sys.exit("compare_variants: no mpc.ga section in the mission: update the script")
    end = text.index("\n", at + 1) + 1
    while text.startswith("    ", end):
        end = text.find("\n", end) + 1 if text.find("\n", end) >= 0 else len(text)
    return text[:at] + "\n  ga:\n" + block + text[end:]


def variant_file(folder, index, mission, replacements, seed, direction=None):
    file, own = FILES[mission]
    with open(os.path.join(ROOT, "config", "missions", file + ".yaml")) as f:
        text = f.read()
    for old, new in own + list(replacements):
        if old == "GA":
            text = replace_ga(text, new)
            continue
        if old not in text:
            sys.exit(f"compare_variants: {old.strip()!r} not in {mission}.yaml: update the variant table")
        text = text.replace(old, new, 1)
    seed_line = re.compile(r"^(    seed: )1\b", re.M)
    if not seed_line.search(text):
        sys.exit(f"compare_variants: no '    seed: 1' in the mpc.ga of {mission}.yaml: update the script")
    text = seed_line.sub(rf"\g<1>{seed}", text, count=1)
    if direction is not None:
        text, n = re.subn(r"(current: \{speed_mps: [0-9.]+, direction_deg: )[-0-9.]+", rf"\g<1>{direction}", text, count=1)
        if n != 1:
            sys.exit(f"compare_variants: no plant.current line in {mission}.yaml: update the script")
    text = re.sub(r"\.\./(vehicles|models)/", os.path.join(ROOT, "config", r"\1") + "/", text)
    tag = f"v{index:02d}-{mission}-seed{seed}" + ("" if direction is None else f"-dir{direction}")
    path = os.path.join(folder, tag + ".yaml")
    with open(path, "w") as f:
        f.write(text)
    return path, os.path.join(folder, tag)


def fly(sim, path, out):
    os.makedirs(out, exist_ok=True)
    run = subprocess.run([sim, path, "--out", out, "--quiet"], capture_output=True, text=True, timeout=600)
    if run.returncode != 0 and not os.path.exists(os.path.join(out, "metrics.json")):
        sys.exit(f"compare_variants: auv_sim failed on {path}:\n{run.stderr}")
    with open(os.path.join(out, "metrics.json")) as f:
        metrics = json.load(f)
    # The rudder std in the steady state (cable missions: after the approach), from the log.
    with open(os.path.join(out, "log.csv")) as f:
        late = [math.degrees(float(r["delta_cmd_rad"])) for r in csv.DictReader(f) if int(r["seq"]) >= STEADY_FROM_TICK]
    metrics["rudder_std_steady_deg"] = statistics.pstdev(late) if len(late) > 1 else None
    return metrics


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def fmt(v, digits):
    return "–" if v is None else f"{v:.{digits}f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build-dir", default=os.path.join(ROOT, "build"))
    parser.add_argument("--out", default=os.path.join(ROOT, "results", "compare"))
    parser.add_argument("--seeds", type=int, default=1, help="median over GA seeds 1..N (default 1)")
    parser.add_argument("--jobs", type=int, default=2, help="auv_sim runs at once (default 2)")
    parser.add_argument("--no-directions", action="store_true", help="skip the current-direction sweep")
    args = parser.parse_args()
    sim = os.path.join(args.build_dir, "services", "sim", "auv_sim")
    if not os.access(sim, os.X_OK):
        sys.exit(f"compare_variants: {sim} not found: build first (scripts/build.sh)")
    os.makedirs(args.out, exist_ok=True)
    seeds = range(1, args.seeds + 1)

    jobs = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        for i, (mission, name, repl) in enumerate(VARIANTS):
            for seed in seeds:
                jobs[(i, seed, None)] = pool.submit(fly, sim, *variant_file(args.out, i, mission, repl, seed))
                if mission == "waypoints_current" and not args.no_directions:
                    for d in DIRECTIONS:
                        jobs[(i, seed, d)] = pool.submit(fly, sim, *variant_file(args.out, i, mission, repl, seed, d))
        results = {k: f.result() for k, f in jobs.items()}

    over = "" if args.seeds == 1 else f" (medians over GA seeds 1..{args.seeds})"
    lines = ["| mission | variant | cross-track MSE [m²] | rudder std [°] | rudder std, ticks ≥ 500 [°] | waypoints | "
             "offset error, final [m] | GA/QP cost p50 | GA/QP cost p99 | paper |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for i, (mission, name, _) in enumerate(VARIANTS):
        runs = [results[(i, s, None)] for s in seeds]
        cable = mission.startswith("cable")
        mse = median([r["cross_track_mse_m2"] for r in runs])
        std = median([r["rudder_deg"]["std"] for r in runs])
        steady = median([r["rudder_std_steady_deg"] for r in runs]) if cable else None
        wps = min(r["waypoints_reached"] for r in runs)
        total = runs[0]["waypoints_total"]
        done = all(r["completed"] for r in runs)
        offset = median([abs(r["offset_error_m"]["final"]) for r in runs if "offset_error_m" in r])
        solver_is_qp = runs[0]["solver"] == "qp"
        p50 = None if solver_is_qp else median([r.get("ga_qp_cost_ratio", {}).get("p50") for r in runs])
        p99 = None if solver_is_qp else median([r.get("ga_qp_cost_ratio", {}).get("p99") for r in runs])
        # The cable MSE is of the offset error while the bias is on; it includes the approach.
        lines.append(f"| {mission} | {name} | {fmt(mse, 1)} | {fmt(std, 2)} | {fmt(steady, 2)} | "
                     f"{f'{wps}/{total}' if total else '–'}{'' if done else ' (not completed)'} | {fmt(offset, 2)} | "
                     f"{fmt(p50, 3)} | {fmt(p99, 2)} | {PAPER[mission] if i == 0 or VARIANTS[i - 1][0] != mission else ''} |")
    table = "\n".join(lines)

    sweep = ""
    if not args.no_directions:
        rows = ["| variant (waypoints_current, 1 m/s) | MSE, mean of 8 directions [m²] | MSE, worst direction [m²] | "
                "rudder std, mean [°] | rudder std, worst [°] | along track (90°): MSE, rudder std | "
                "directions with every waypoint reached |",
                "|---|---|---|---|---|---|---|"]
        for i, (mission, name, _) in enumerate(VARIANTS):
            if mission != "waypoints_current":
                continue
            mse = {d: median([results[(i, s, d)]["cross_track_mse_m2"] for s in seeds]) for d in DIRECTIONS}
            std = {d: median([results[(i, s, d)]["rudder_deg"]["std"] for s in seeds]) for d in DIRECTIONS}
            reached = sum(all(results[(i, s, d)]["completed"] for s in seeds) for d in DIRECTIONS)
            worst_mse = max(DIRECTIONS, key=lambda d: mse[d])
            worst_std = max(DIRECTIONS, key=lambda d: std[d])
            rows.append(f"| {name} | {statistics.mean(mse.values()):.1f} | {mse[worst_mse]:.1f} (towards {worst_mse}°) | "
                        f"{statistics.mean(std.values()):.2f} | {std[worst_std]:.2f} (towards {worst_std}°) | "
                        f"{mse[90]:.1f} m², {std[90]:.2f}° | {reached}/8 |")
        sweep = "\n".join(rows)

    command = "scripts/compare_variants.py" + ("" if args.seeds == 1 else f" --seeds {args.seeds}")
    with open(os.path.join(args.out, "table.md"), "w") as f:
        f.write(f"Produced by `{command}`{over}.\n\n{table}\n" + (f"\n{sweep}\n" if sweep else ""))
    print(table)
    if sweep:
        print("\n" + sweep)
    print(f"\n(also in {os.path.relpath(os.path.join(args.out, 'table.md'), ROOT)})", file=sys.stderr)


if __name__ == "__main__":
    main()
