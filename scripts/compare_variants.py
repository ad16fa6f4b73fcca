#!/usr/bin/python3
"""Flies every mission with every guidance / MPC variant in auv_sim and prints one markdown table
beside the paper's figures (the table of the README). Each variant is the shipped mission file with
a few keys changed; the changed copies and the results go to results/compare/.

    scripts/compare_variants.py [--build-dir DIR] [--out DIR] [--seeds N]

With --seeds N every cell is the median over GA seeds 1..N (default 1: the shipped seed)."""
import argparse
import concurrent.futures
import json
import os
import re
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# The paper's figures (section 4): waypoint MSE and rudder std; none are printed for the cable run.
PAPER = {
    "cable_tracking": "Figs 8-10 (no figures printed)",
    "waypoints": "MSE ~45 m², rudder std ~5°",
    "waypoints_current": "MSE ~800 m², rudder std ~10°",
}

ILOS = [("  steering: pursuit ", "  steering: ilos "), ("  # lookahead_m: 20.0 ", "  lookahead_m: 20.0 "),
        ("  # ilos_kappa: 1.0 ", "  ilos_kappa: 1.0 ")]
LOS = [("  steering: pursuit ", "  steering: los "), ("  # lookahead_m: 20.0 ", "  lookahead_m: 20.0 ")]
QP = [("  solver: ga ", "  solver: qp ")]
WARM = [("    seed: 1\n", "    seed: 1\n    warm_start: true\n")]
OFFSET_FREE = [("\n  ga:\n", "\n  offset_free: {enabled: true, filter_gain: 0.3}\n  ga:\n")]
IDENTIFIED = [("nps_auv_u1_5.yaml", "nps_auv_u1_5_identified.yaml")]

# (mission, variant name, text replacements in the mission file)
VARIANTS = [
    ("cable_tracking", "paper: pure pursuit k = 1, GA (Table 1)", []),
    ("cable_tracking", "exact QP instead of the GA", QP),
    ("cable_tracking", "GA, warm start", WARM),
    ("cable_tracking", "GA, identified yaw model (auv_identify)", IDENTIFIED),
    ("cable_tracking", "true PNG, N = 3, GA", [("  law: pure_pursuit ", "  law: png "),
                                               ("  navigation_constant: 1.0 ", "  navigation_constant: 3.0 ")]),
]
for mission in ("waypoints", "waypoints_current"):
    VARIANTS += [
        (mission, "paper: pursuit of the waypoint, GA (Table 1)", []),
        (mission, "pursuit, exact QP", QP),
        (mission, "pursuit, GA warm start", WARM),
        (mission, "LOS (Δ 20 m), GA", LOS),
        (mission, "integral LOS (Δ 20 m, κ 1), GA", ILOS),
        (mission, "pursuit, offset-free GA", OFFSET_FREE),
        (mission, "integral LOS, offset-free GA", ILOS + OFFSET_FREE),
        (mission, "integral LOS, offset-free QP", ILOS + OFFSET_FREE + QP),
    ]


def variant_file(folder, index, mission, replacements, seed):
    with open(os.path.join(ROOT, "config", "missions", mission + ".yaml")) as f:
        text = f.read()
    for old, new in replacements + [("    seed: 1\n", f"    seed: {seed}\n")]:
        if old not in text:
            sys.exit(f"compare_variants: {old.strip()!r} not in {mission}.yaml: update the variant table")
        text = text.replace(old, new, 1)
    text = re.sub(r"\.\./(vehicles|models)/", os.path.join(ROOT, "config", r"\1") + "/", text)
    path = os.path.join(folder, f"v{index:02d}-{mission}-seed{seed}.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def fly(sim, path, out):
    os.makedirs(out, exist_ok=True)
    run = subprocess.run([sim, path, "--out", out, "--quiet"], capture_output=True, text=True, timeout=600)
    if run.returncode != 0 and not os.path.exists(os.path.join(out, "metrics.json")):
        sys.exit(f"compare_variants: auv_sim failed on {path}:\n{run.stderr}")
    with open(os.path.join(out, "metrics.json")) as f:
        return json.load(f)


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
    args = parser.parse_args()
    sim = os.path.join(args.build_dir, "services", "sim", "auv_sim")
    if not os.access(sim, os.X_OK):
        sys.exit(f"compare_variants: {sim} not found: build first (scripts/build.sh)")
    os.makedirs(args.out, exist_ok=True)

    jobs = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        for i, (mission, name, repl) in enumerate(VARIANTS):
            for seed in range(1, args.seeds + 1):
                path = variant_file(args.out, i, mission, repl, seed)
                out = os.path.join(args.out, f"v{i:02d}-{mission}-seed{seed}")
                jobs[(i, seed)] = pool.submit(fly, sim, path, out)
        results = {k: f.result() for k, f in jobs.items()}

    seeds = "" if args.seeds == 1 else f" (medians over GA seeds 1..{args.seeds})"
    lines = [f"| mission | variant | cross-track MSE [m²] | rudder std [°] | waypoints | offset error, final [m] | GA/QP cost p50 | GA/QP cost p99 | paper |",
             "|---|---|---|---|---|---|---|---|---|"]
    for i, (mission, name, _) in enumerate(VARIANTS):
        runs = [results[(i, s)] for s in range(1, args.seeds + 1)]
        mse = median([r["cross_track_mse_m2"] for r in runs])
        std = median([r["rudder_deg"]["std"] for r in runs])
        wps = min(r["waypoints_reached"] for r in runs)
        total = runs[0]["waypoints_total"]
        done = all(r["completed"] for r in runs)
        offset = median([abs(r["offset_error_m"]["final"]) for r in runs if "offset_error_m" in r])
        solver_is_qp = runs[0]["solver"] == "qp"
        p50 = None if solver_is_qp else median([r.get("ga_qp_cost_ratio", {}).get("p50") for r in runs])
        p99 = None if solver_is_qp else median([r.get("ga_qp_cost_ratio", {}).get("p99") for r in runs])
        # The cable MSE is of the offset error while the bias is on; it includes the approach.
        lines.append(f"| {mission} | {name} | {fmt(mse, 1)} | {fmt(std, 2)} | "
                     f"{f'{wps}/{total}' if total else '–'}{'' if done else ' (not completed)'} | {fmt(offset, 2)} | "
                     f"{fmt(p50, 3)} | {fmt(p99, 2)} | {PAPER[mission] if name.startswith('paper') else ''} |")
    table = "\n".join(lines)
    command = "scripts/compare_variants.py" + ("" if args.seeds == 1 else f" --seeds {args.seeds}")
    with open(os.path.join(args.out, "table.md"), "w") as f:
        f.write(f"Produced by `{command}`{seeds}.\n\n{table}\n")
    print(table)
    print(f"\n(also in {os.path.relpath(os.path.join(args.out, 'table.md'), ROOT)})", file=sys.stderr)


if __name__ == "__main__":
    main()
