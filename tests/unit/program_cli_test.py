#!/usr/bin/env python3
"""Every program answers --help, --interface, --example and --version (exit 0), in at most 100
columns; --help ends with an "Exit codes:" block (at least 0 and 1, each code one of
common/include/auv/common/exit_codes.hpp); --version is "<program> X.Y.Z (git HASH[-dirty])" or
"(git unknown)"; --example parses as YAML.

Usage: program_cli_test.py --source-dir DIR [--build-dir DIR] [PROGRAM...]
The programs are those given and every executable build/services/*/auv_* of --build-dir."""
import argparse
import glob
import os
import re
import subprocess
import sys
import unittest

import yaml

COLUMNS = 100
ARGS = None


def header_codes(source_dir):
    """The codes of exit_codes.hpp's table kExitCodes."""
    path = os.path.join(source_dir, "common/include/auv/common/exit_codes.hpp")
    with open(path, encoding="utf-8") as f:
        text = f.read()
    values = dict(re.findall(r"constexpr int (kExit\w+) = (\d+);", text))
    table = text[text.index("kExitCodes{{"):]
    table = table[:table.index("}};")]
    return {int(values[name]) for name in re.findall(r"\{(kExit\w+),", table)}


def config_lines(source_dir):
    """Every line of the YAML files under config/: embedded in some --example texts, as they are or
    commented out. Their width is the config file's business (this test does not hold them to 100)."""
    lines = set()
    for path in glob.glob(os.path.join(source_dir, "config", "**", "*.yaml"), recursive=True):
        with open(path, encoding="utf-8") as f:
            lines.update(line.rstrip("\n") for line in f)
    return lines


def programs():
    found = set(os.path.abspath(p) for p in ARGS.programs)
    if ARGS.build_dir:
        for p in glob.glob(os.path.join(ARGS.build_dir, "services", "*", "auv_*")):
            if os.path.isfile(p) and os.access(p, os.X_OK):
                found.add(os.path.abspath(p))
    return sorted(found)


def run(program, flag):
    r = subprocess.run([program, flag], capture_output=True, text=True, timeout=60)
    return r.returncode, r.stdout, r.stderr


class ProgramCli(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.programs = programs()
        cls.codes = header_codes(ARGS.source_dir)
        cls.config_lines = config_lines(ARGS.source_dir)

    def test_there_are_programs(self):
        self.assertGreaterEqual(len(self.programs), 1, "no program found")

    def check_width(self, name, flag, text, allowed=frozenset()):
        for n, line in enumerate(text.split("\n"), 1):
            if line in allowed or (line.startswith("# ") and line[2:] in allowed):
                continue  # a line of a config file, embedded as it is or commented out
            self.assertLessEqual(len(line), COLUMNS, f"{name} {flag} line {n} is {len(line)} columns:\n{line}")

    def test_help(self):
        for program in self.programs:
            name = os.path.basename(program)
            with self.subTest(program=name):
                rc, out, err = run(program, "--help")
                self.assertEqual(rc, 0, err)
                self.check_width(name, "--help", out)
                self.assertIn("--version", out)
                self.assertIn("\nExit codes:\n", out)
                block = out[out.index("\nExit codes:\n") + len("\nExit codes:\n"):]
                listed = [int(m) for m in re.findall(r"^  (\d+) +\S", block, re.M)]
                self.assertIn(0, listed, block)
                self.assertIn(1, listed, block)
                self.assertEqual(listed, sorted(set(listed)), f"{name}: codes repeated or out of order")
                for code in listed:
                    self.assertIn(code, self.codes, f"{name} --help lists exit code {code}, not in exit_codes.hpp")

    def test_interface(self):
        for program in self.programs:
            name = os.path.basename(program)
            with self.subTest(program=name):
                rc, out, err = run(program, "--interface")
                self.assertEqual(rc, 0, err)
                self.assertTrue(out.strip(), f"{name} --interface printed nothing")
                self.check_width(name, "--interface", out)

    def test_example(self):
        for program in self.programs:
            name = os.path.basename(program)
            with self.subTest(program=name):
                rc, out, err = run(program, "--example")
                self.assertEqual(rc, 0, err)
                self.check_width(name, "--example", out, self.config_lines)
                yaml.safe_load(out)  # raises on invalid YAML

    def test_version(self):
        for program in self.programs:
            name = os.path.basename(program)
            with self.subTest(program=name):
                rc, out, err = run(program, "--version")
                self.assertEqual(rc, 0, err)
                self.assertRegex(out, r"^" + re.escape(name) +
                                 r" \d+\.\d+\.\d+ \(git ([0-9a-f]+(-dirty)?|unknown)\)\n$")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--source-dir", required=True)
    parser.add_argument("--build-dir")
    parser.add_argument("programs", nargs="*")
    ARGS, rest = parser.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
