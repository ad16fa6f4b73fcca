#!/usr/bin/python3
"""A fuzz corpus of mutated missions: every shipped mission file, mutated by a fixed list of seeds
(a line deleted, a key line repeated, an unknown key inserted, a value replaced by a hostile token,
the file cut short, a byte flipped, an alias bomb appended), each loaded by `auv_mpc --check` (the
mission loader every program uses, then the GA budget check; no DDS). Every load must end, within
its time limit, in exit 0 (accepted) or 2 (refused, naming the file): never a crash, a hang, a
sanitizer report or an unhandled error. A repeated key and an unknown key must be refused: an
acceptance there is silent. The same seeds give the same corpus on every run; a failure prints the
mutation and the file so it can be run again by hand. In the sanitizer pass it runs under
AddressSanitizer and UndefinedBehaviorSanitizer."""
import glob
import os
import random
import re
import shutil
import subprocess
import sys
import unittest

import missions as m

SEEDS_PER_MISSION = 24
TIME_LIMIT_S = 20  # one load takes about 50 ms; a sanitizer build on a busy machine, far less than this
KEY_LINE = re.compile(r"^(\s*)([a-z_][a-z0-9_]*):(\s|$)")
HOSTILE = ["-1", "0", "1e400", "-1e400", "nan", ".nan", ".inf", "-.inf", "0x10", "''", "[]", "{}", "~",
           "*no_such_alias", "&a [*a, *a]", '"\\0"', '"\\x01"', "999999999999999999999999", "true",
           "\u00e9\u202e", "x" * 5000, "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]",
           "!!binary AAAA", "? [a]", "- 1", "'unterminated", "{a: 1, a: 2}", "1.5.5", "+.5e-3"]
ALIAS_BOMB = "\nbomb0: &b0 [x, x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"bomb{i}: &b{i} [*b{i - 1}, *b{i - 1}, *b{i - 1}, *b{i - 1}, *b{i - 1}, *b{i - 1}, *b{i - 1}, *b{i - 1}]\n"
    for i in range(1, 9))


def key_lines(lines):
    """Indices of the lines that are `key: ...` entries of a mapping (not list items, not comments)."""
    return [i for i, line in enumerate(lines) if KEY_LINE.match(line)]


def mutate(text, rng):
    """(kind, mutated text, must_refuse): one mutation of a mission file's text."""
    lines = text.split("\n")
    keys = key_lines(lines)
    kind = rng.choice(["delete", "repeat_key", "unknown_key", "value", "value", "truncate", "flip", "alias_bomb"])
    if kind == "delete":
        del lines[rng.randrange(len(lines))]
        return kind, "\n".join(lines), False
    if kind == "repeat_key":
        # A scalar entry repeated right after itself: the same key twice in one mapping.
        scalars = [i for i in keys if lines[i].split(":", 1)[1].split("#")[0].strip()]
        i = rng.choice(scalars)
        lines.insert(i + 1, lines[i])
        return kind, "\n".join(lines), True
    if kind == "unknown_key":
        i = rng.choice(keys)
        indent = KEY_LINE.match(lines[i]).group(1)
        lines.insert(i, f"{indent}zz_not_a_key_{rng.randrange(1000)}: 1")
        return kind, "\n".join(lines), True
    if kind == "value":
        i = rng.choice(keys)
        indent, key = KEY_LINE.match(lines[i]).group(1, 2)
        lines[i] = f"{indent}{key}: {rng.choice(HOSTILE)}"
        return kind, "\n".join(lines), False
    if kind == "truncate":
        return kind, text[:rng.randrange(len(text))], False
    if kind == "flip":
        data = bytearray(text.encode())
        data[rng.randrange(len(data))] = rng.randrange(256)
        return kind, data.decode("latin-1"), False
    return kind, text + ALIAS_BOMB, False


class FuzzedMissions(unittest.TestCase):
    def setUp(self):
        self.dir = m.temp_dir("auv_fuzz_")
        # A config/ of its own: missions/ for the mutated files, the rest linked to the shipped one,
        # so the files a mission names (../vehicles, ../models) resolve as they do for the original.
        self.missions_dir = os.path.join(self.dir, "config", "missions")
        os.makedirs(self.missions_dir)
        for entry in os.listdir(os.path.join(m.ROOT, "config")):
            if entry != "missions":
                os.symlink(os.path.join(m.ROOT, "config", entry), os.path.join(self.dir, "config", entry))
        self.kept = os.path.join(self.dir, "corpus")
        os.makedirs(self.kept)

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def test_no_mutation_crashes_hangs_or_is_silently_accepted(self):
        missions = sorted(glob.glob(os.path.join(m.ROOT, "config", "missions", "*.yaml")))
        self.assertGreaterEqual(len(missions), 8)
        failures, outcomes = [], {}
        for path in missions:
            with open(path, encoding="utf-8") as f:
                text = f.read()
            name = os.path.basename(path)
            for seed in range(SEEDS_PER_MISSION):
                kind, mutated, must_refuse = mutate(text, random.Random(f"{name}/{seed}"))
                fuzzed = os.path.join(self.missions_dir, name)
                with open(fuzzed, "w", encoding="latin-1", errors="replace") as f:
                    f.write(mutated)
                try:
                    run = subprocess.run([m.binary("auv_mpc"), fuzzed, "--check"], capture_output=True,
                                         text=True, errors="replace", timeout=TIME_LIMIT_S)
                    rc, err = run.returncode, run.stderr
                except subprocess.TimeoutExpired:
                    rc, err = "hang", f"no answer within {TIME_LIMIT_S} s"
                finally:
                    shutil.move(fuzzed, os.path.join(self.kept, f"{name}.{seed}.{kind}.yaml"))
                outcomes[(kind, rc)] = outcomes.get((kind, rc), 0) + 1
                what = f"{name} seed {seed} ({kind}): exit {rc}"
                if rc not in (0, 2) or "Sanitizer" in err or "runtime error" in err:
                    failures.append(f"{what}\n{err[-600:]}")
                elif rc == 2 and fuzzed not in err:
                    failures.append(f"{what}, and the refusal does not name the file:\n{err[-600:]}")
                elif rc == 0 and must_refuse:
                    failures.append(f"{what}: accepted, silently")
        print("mutations by (kind, exit code): " + ", ".join(f"{k}: {v}" for k, v in sorted(outcomes.items(),
                                                                                            key=str)))
        if failures:
            kept = os.path.join(os.environ.get("TMPDIR", "/tmp"), f"auv_fuzz_failures_{os.getpid()}")
            shutil.copytree(self.kept, kept)
            self.fail(f"{len(failures)} of {len(missions) * SEEDS_PER_MISSION} mutated missions "
                      f"(kept in {kept}):\n\n" + "\n\n".join(failures[:12]))


if __name__ == "__main__":
    unittest.main(argv=m.parse_args(sys.argv))
