#!/usr/bin/env python3
"""The committed outputs of the parameter declarations are current: docs/parameters.md and
config/mission.schema.json are written again by auv_params into the build tree and compared with the
committed files. A difference names the file and the command that regenerates it."""
import argparse
import difflib
import pathlib
import subprocess
import sys

OUTPUTS = [("--markdown", "docs/parameters.md"), ("--schema", "config/mission.schema.json")]


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--build-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    args = parser.parse_args()
    build, source = pathlib.Path(args.build_dir), pathlib.Path(args.source_dir)
    program = build / "services" / "params" / "auv_params"
    out_dir = build / "params_generated"
    out_dir.mkdir(exist_ok=True)
    stale = []
    for flag, committed_name in OUTPUTS:
        generated = subprocess.run([str(program), flag], check=True, capture_output=True, text=True).stdout
        (out_dir / pathlib.Path(committed_name).name).write_text(generated)
        committed_path = source / committed_name
        if not committed_path.parent.exists():
            # The tests' container has no docs/ (.dockerignore): nothing to compare there.
            print(f"{committed_name}: not checked, this tree has no {committed_path.parent.name}/")
            continue
        committed = committed_path.read_text() if committed_path.exists() else ""
        if committed != generated:
            diff = difflib.unified_diff(committed.splitlines(), generated.splitlines(), committed_name,
                                        "generated", lineterm="", n=1)
            print("\n".join(list(diff)[:40]))
            stale.append(f"{committed_name} differs from the declarations (common/src/params/); regenerate it:\n"
                         f"  build/services/params/auv_params {flag} > {committed_name}")
    for message in stale:
        print(message, file=sys.stderr)
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
