#!/usr/bin/env python3
"""Every shipped mission is valid against config/mission.schema.json (Debian's python3-jsonschema,
draft-07), and so is the generated example; an unknown key (mpc: {horizonn: 10}) added to a copy of a
mission is rejected by the schema and by the loader (auv_params --check), both naming the key."""
import argparse
import json
import pathlib
import subprocess
import sys
import tempfile

import jsonschema
import yaml


def schema_errors(validator, document):
    return sorted(validator.iter_errors(document), key=lambda e: list(e.path))


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--build-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    args = parser.parse_args()
    source = pathlib.Path(args.source_dir).resolve()
    program = pathlib.Path(args.build_dir) / "services" / "params" / "auv_params"
    schema = json.loads((source / "config" / "mission.schema.json").read_text())
    jsonschema.Draft7Validator.check_schema(schema)
    validator = jsonschema.Draft7Validator(schema)
    failures = []

    missions = sorted((source / "config" / "missions").glob("*.yaml"))
    if not missions:
        failures.append("no missions in config/missions/")
    for path in missions:
        for error in schema_errors(validator, yaml.safe_load(path.read_text())):
            failures.append(f"{path.name}: {'.'.join(map(str, error.path)) or '(top level)'}: {error.message}")
    example = subprocess.run([str(program), "--example"], check=True, capture_output=True, text=True).stdout
    for error in schema_errors(validator, yaml.safe_load(example)):
        failures.append(f"auv_params --example: {'.'.join(map(str, error.path))}: {error.message}")

    # An unknown key in a copy of a shipped mission, in the same directory so its relative paths hold.
    mission_dir = source / "config" / "missions"
    text = (mission_dir / "waypoints.yaml").read_text()
    assert "\nmpc:\n" in text
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", dir=tempfile.gettempdir(), delete=False) as copy:
        copy.write(text.replace("\nmpc:\n", "\nmpc:\n  horizonn: 10\n", 1)
                   .replace("../vehicles/", f"{mission_dir.parent}/vehicles/")
                   .replace("../models/", f"{mission_dir.parent}/models/"))
    try:
        errors = schema_errors(validator, yaml.safe_load(pathlib.Path(copy.name).read_text()))
        if not any("horizonn" in e.message and list(e.path) == ["mpc"] for e in errors):
            failures.append(f"the schema accepted mpc.horizonn: {[e.message for e in errors]}")
        check = subprocess.run([str(program), "--check", copy.name], capture_output=True, text=True)
        if check.returncode != 2 or "mpc.horizonn: unknown key" not in check.stderr:
            failures.append(f"the loader accepted mpc.horizonn (exit {check.returncode}): {check.stderr.strip()}")
        original = subprocess.run([str(program), "--check", str(mission_dir / "waypoints.yaml")],
                                  capture_output=True, text=True)
        if original.returncode != 0:
            failures.append(f"the loader rejected waypoints.yaml: {original.stderr.strip()}")
    finally:
        pathlib.Path(copy.name).unlink()

    for f in failures:
        print("FAIL", f, file=sys.stderr)
    print(f"{len(missions)} missions and the example valid against the schema; unknown key rejected by both"
          if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
