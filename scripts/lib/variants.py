"""Copies of a mission and of its vehicle with some values changed: how the robustness map and the
tests fly a world that disagrees with the controller (yaw damping scaled, another speed, a current
from another direction) without touching the shipped files.

    vehicle = write_vehicle("config/vehicles/nps_auv.yaml", "out/v.yaml", {"nr": 0.8})
    write_mission("config/missions/cable_tracking.yaml", "out/m.yaml",
                  {"mission.ticks": 1000, "vehicle": vehicle})

Keys are dotted paths into the YAML. The copies name their vehicle and yaw-model files by absolute
path, so they can be written anywhere."""
import os
import re

import yaml

# The coefficient groups of the robustness map: scale factors apply to every name of a group.
GROUPS = {
    "nr": ["nr"],                    # yaw damping
    "ndr": ["ndr"],                  # rudder authority in yaw
    "yaw": ["nr", "nv", "np", "ndr", "nrdot", "nvdot", "npdot"],  # every yaw term
}


def _load(path):
    with open(path) as f:
        return yaml.safe_load(f)


def _dump(doc, path, note):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        f.write(f"# {note}\n")
        yaml.safe_dump(doc, f, sort_keys=False)
    return os.path.abspath(path)


def write_vehicle(base, out, scales):
    """A copy of the vehicle file base with prime coefficients scaled: {"nr": 0.8} or a group name
    of GROUPS ({"yaw": 0.8}); other keys (speed_mps...) are set as given when not a coefficient."""
    doc = _load(base)
    for key, value in scales.items():
        names = GROUPS.get(key)
        if names is None and key in doc.get("prime", {}):
            names = [key]
        if names is not None:
            for n in names:
                doc["prime"][n] = float(doc["prime"][n]) * float(value)
        elif key in doc:
            doc[key] = value
        else:
            raise KeyError(f"{base}: no coefficient or key {key!r}")
    return _dump(doc, out, f"copy of {os.path.basename(base)} with {scales}")


def _set(doc, dotted, value):
    parts = dotted.split(".")
    node = doc
    for p in parts[:-1]:
        if p not in node or not isinstance(node[p], dict):
            raise KeyError(f"no section {p!r} on the way to {dotted!r}")
        node = node[p]
    node[parts[-1]] = value


def absolute_models(mpc, here):
    """An mpc section with its yaw-model files (model, model_schedule) named by absolute path, from
    paths relative to the folder here."""
    mpc = dict(mpc)
    mpc["model"] = os.path.normpath(os.path.join(here, mpc["model"]))
    if "model_schedule" in mpc:
        mpc["model_schedule"] = [{**e, "model": os.path.normpath(os.path.join(here, e["model"]))}
                                 for e in mpc["model_schedule"]]
    return mpc


def write_mission(base, out, changes):
    """A copy of the mission file base with dotted keys set (a value None removes the key), its
    vehicle and yaw-model files named by absolute path."""
    doc = _load(base)
    here = os.path.dirname(os.path.abspath(base))
    doc["vehicle"] = os.path.normpath(os.path.join(here, doc["vehicle"]))
    doc["mpc"] = absolute_models(doc["mpc"], here)
    for key, value in changes.items():
        if value is None:
            parts = key.split(".")
            node = doc
            for p in parts[:-1]:
                node = node[p]
            node.pop(parts[-1], None)
        else:
            _set(doc, key, value)
    return _dump(doc, out, f"copy of {os.path.basename(base)} with {sorted(changes)}")


def cut_short(text, ticks):
    """A mission's YAML text flown for `ticks` samples instead (comments kept). The loader refuses a
    goal window longer than the mission and a bias that starts after its last tick, so where the
    cut makes them so, the window becomes the whole flight and the bias is not flown (bias_m 0: as
    the longer mission would have flown those first ticks, bit for bit)."""
    text, n = re.subn(r"(?m)^(  ticks:\s*)\d+", lambda m: m.group(1) + str(ticks), text, count=1)
    if n != 1:
        raise ValueError("the mission text has no '  ticks:' line")
    period = re.search(r"(?m)^  sample_period_s:\s*([0-9.eE+-]+)", text)
    flight_s = ticks * (float(period.group(1)) if period else 0.5)
    hold = re.search(r"(?m)^(  hold_s:\s*)([0-9.eE+-]+)", text)
    if hold and float(hold.group(2)) > flight_s:
        text = text[:hold.start(2)] + repr(float(flight_s)) + text[hold.end(2):]
    bias_after = re.search(r"(?m)^  bias_after_samples:\s*(\d+)", text)
    if bias_after and int(bias_after.group(1)) >= ticks:
        text = re.sub(r"(?m)^(  bias_m:\s*)[0-9.eE+-]+", lambda m: m.group(1) + "0.0", text, count=1)
    return text
