#!/usr/bin/python3
"""Prints a mission's summary (stderr) and its outcome line (stdout) from metrics.json; when the
launcher knows a cause the recorder could not (a process failed, the launcher's timeout expired),
amends metrics.json, atomically, to outcome aborted with that cause.

Usage: mission_outcome.py METRICS_JSON [CAUSE [FALLBACK]]
FALLBACK: why the recorder ended the mission early, from its last line, for when metrics.json could
not say it (a full disk keeps its last complete version, still in_progress)."""
import json, os, sys
path = sys.argv[1]
cause = sys.argv[2] if len(sys.argv) > 2 else ""
fallback = sys.argv[3] if len(sys.argv) > 3 else ""
try:
    m = json.load(open(path))
except (OSError, ValueError) as e:
    print(f"outcome aborted: {cause or fallback or 'no metrics.json (' + str(e) + ')'}")
    sys.exit(0)
if m.get("outcome") == "in_progress" and fallback and not cause:
    m["outcome"], m["reason"] = "aborted", fallback  # only in the line: metrics.json stays as it is
def f(v, unit):
    return "n/a" if v is None else f"{v:.2f}{unit}"
r = m["rudder_deg"]
line = (f"run_mission: {m['mission']}: {m['ticks']} ticks, rudder std {f(r['std'], ' deg')}, "
        f"max |rudder| {f(r['max_abs'], ' deg')}")
if "offset_error_m" in m:
    o = m["offset_error_m"]
    line += f", offset error final {f(o['final'], ' m')} (rms last 100: {f(o['rms_last_100'], ' m')})"
if m.get("waypoints_total"):
    line += (f", cross-track MSE {f(m['cross_track_mse_m2'], ' m^2')}, "
             f"waypoints {m['waypoints_reached']}/{m['waypoints_total']}")
if m.get("failsafe_ticks"):
    line += f", {m['failsafe_ticks']} failsafe ticks"
print(line, file=sys.stderr)
if cause:
    m["outcome"], m["completed"] = "aborted", False
    m["reason"] = f"run_mission: {cause} at tick {m['ticks']}" + (f" (the recorder said: {m['reason']})" if m.get("reason") else "")
    try:
        with open(path + ".tmp", "w") as out:
            json.dump(m, out, indent=2)
        os.replace(path + ".tmp", path)
    except OSError as e:
        print(f"run_mission: cannot amend {path}: {e.strerror}", file=sys.stderr)
        try:
            os.unlink(path + ".tmp")
        except OSError:
            pass
print(f"outcome {m['outcome']}: {m['reason']}")
