#!/usr/bin/python3
"""The map of a fleet run: every vehicle's track on one map (East right, North up), with its cable
or its waypoints, start and end marked, one colour per vehicle. Writes FLEET_DIR/fleet.png.

usage: plot_fleet.py FLEET_DIR [VEHICLE ...]    (default: every sub-folder holding a log.csv)"""
import os
import sys

import plot_mission as pm

COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown", "tab:pink",
           "tab:olive", "tab:cyan", "tab:gray")


def main(argv):
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if argv else 2
    folder = argv[0]
    names = argv[1:] or sorted(d for d in os.listdir(folder) if os.path.isfile(os.path.join(folder, d, "log.csv")))
    fig, ax = pm.plt.subplots(figsize=(9, 8))
    plotted = 0
    for i, name in enumerate(names):
        vdir = os.path.join(folder, name)
        try:
            log = pm.read_log(os.path.join(vdir, "log.csv"))
        except pm.InputError as e:
            pm.warn(f"{name}: {e}")
            continue
        metrics = pm.read_metrics(os.path.join(vdir, "metrics.json"))
        m = pm.Mission(vdir, log, metrics, name)
        c = COLOURS[i % len(COLOURS)]
        if m.is_cable:
            ax.plot(pm.masked(log["target_y_m"], m.target_valid), pm.masked(log["target_x_m"], m.target_valid),
                    color=c, lw=2.5, alpha=0.25)
        if m.waypoints:
            ax.plot([y for _, y in m.waypoints], [x for x, _ in m.waypoints], "D", color=c, ms=4, alpha=0.6)
        outcome = metrics.get("outcome", "?")
        ax.plot(log["y_m"], log["x_m"], color=c, lw=1.5, label=f"{name} ({metrics.get('mission', '?')}): {outcome}")
        ax.plot(log["y_m"][0], log["x_m"][0], "o", color=c, ms=7)
        ax.plot(log["y_m"][-1], log["x_m"][-1], "s", color=c, ms=6)
        plotted += 1
    if not plotted:
        print(f"plot_fleet: nothing to plot in {folder}", file=sys.stderr)
        return 2
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("East y [m]")
    ax.set_ylabel("North x [m]")
    ax.set_title(f"{os.path.basename(os.path.normpath(folder))}: {plotted} vehicles (o start, ■ end; "
                 "faint: cable or waypoints)", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8, framealpha=0.85)
    fig.tight_layout()
    pm.save(fig, os.path.join(folder, "fleet.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
