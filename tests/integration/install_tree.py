"""Helpers of the install tests: cmake --install of the build tree into a prefix, and the checks
that an installed tree (or an unpacked .deb) carries no path of the machine it was built on."""
import os
import subprocess

import missions as m


def install(prefix, timeout=300):
    """cmake --install BUILD --prefix PREFIX; returns the CompletedProcess."""
    return subprocess.run(["cmake", "--install", m.Context.build_dir, "--prefix", prefix],
                          capture_output=True, text=True, timeout=timeout)


def machine_paths():
    """The paths that must not appear in an installed file: the source tree and the build tree."""
    paths = {os.path.realpath(m.ROOT), os.path.realpath(m.Context.build_dir)}
    return sorted(p.encode() for p in paths)


def files_naming(tree, needles):
    """Every regular file under tree whose bytes contain one of needles (what strings | grep finds),
    as (relative path, needle)."""
    found = []
    for folder, _, names in os.walk(tree):
        for n in names:
            path = os.path.join(folder, n)
            if os.path.islink(path) or not os.path.isfile(path):
                continue
            with open(path, "rb") as f:
                data = f.read()
            for needle in needles:
                if needle in data:
                    found.append((os.path.relpath(path, tree), needle.decode()))
    return found


def sanitized_build():
    """True for a build tree of AUV_SANITIZE=ON (scripts/test.sh's second pass)."""
    try:
        with open(os.path.join(m.Context.build_dir, "CMakeCache.txt")) as f:
            return any(line.strip() == "AUV_SANITIZE:BOOL=ON" for line in f)
    except OSError:
        return False


def env_without_site_config():
    env = dict(os.environ)
    env.pop("AUV_CONFIG_DIR", None)
    env.pop("FASTRTPS_DEFAULT_PROFILES_FILE", None)
    return env
