"""Cyclone DDS programs of the interop and hostile-peer tests: whether they can be built here, how
(C types from the unmodified idl/auv_msgs.idl through Cyclone's idlc, in the test's own folder), and
the environment that puts them on this host's loopback beside the Fast DDS processes."""
import os
import shutil
import subprocess

import missions as m

HEADER = "/usr/include/dds/dds.h"


def unavailable():
    if not shutil.which("idlc"):
        return "Cyclone DDS's idlc is not installed (apt-get install cyclonedds-tools cyclonedds-dev)"
    if not os.path.exists(HEADER):
        return "Cyclone DDS's headers are not installed (apt-get install cyclonedds-dev)"
    if not shutil.which("cc"):
        return "no C compiler (cc)"
    return None


UNAVAILABLE = unavailable()


def build(directory, program):
    """Builds tests/integration/interop/<program>.c into directory; returns the executable's path."""
    gen = subprocess.run(["idlc", "-l", "c", os.path.join(m.ROOT, "idl", "auv_msgs.idl")], cwd=directory,
                         capture_output=True, text=True, timeout=60)
    if gen.returncode != 0:
        raise AssertionError("idlc failed: " + gen.stderr)
    exe = os.path.join(directory, program)
    cc = subprocess.run(["cc", "-O1", "-Wall", "-I", directory, "-o", exe,
                         os.path.join(m.ROOT, "tests", "integration", "interop", program + ".c"),
                         os.path.join(directory, "auv_msgs.c"), "-lddsc"],
                        capture_output=True, text=True, timeout=120)
    if cc.returncode != 0:
        raise AssertionError("cc failed: " + cc.stderr)
    return exe


def environment():
    """os.environ with config/interop/cyclonedds.xml as Cyclone's configuration."""
    return dict(os.environ, CYCLONEDDS_URI="file://" + os.path.join(m.ROOT, "config", "interop", "cyclonedds.xml"))
