"""Helpers of the tests of auv_bridge's link: a UDP link file on free loopback ports, a link key,
a mission flown through the launcher with --plant bridge, and the counters of the bridge's exit
summary (its log), read by class name."""
import os
import re
import socket
import subprocess

import missions as m

STATUS_FAILSAFE_RUDDER, STATUS_HARDWARE, STATUS_LINK_LOST, STATUS_IMPLAUSIBLE = 1, 8, 16, 32  # idl/auv_msgs.idl


def free_udp_port():
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def write_udp_link(directory):
    """config/bridge/udp.yaml on two free ports of 127.0.0.1 (nothing leaves the machine)."""
    with open(os.path.join(m.ROOT, "config", "bridge", "udp.yaml")) as f:
        text = f.read()
    for port in ("10110", "10111"):
        text = text.replace("port: " + port, "port: %d" % free_udp_port(), 1)
    path = os.path.join(directory, "udp.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def make_key(directory, name="link.key"):
    path = os.path.join(directory, name)
    subprocess.run([os.path.join(m.ROOT, "scripts", "make_link_key.sh"), path], check=True, capture_output=True)
    return path


def bridge_options(link, key=None, vehicle_args=()):
    """The launcher's options for auv_bridge + auv_vehicle_emulator over this link file."""
    extra = ["--plant", "bridge", "--link", link]
    if key:
        extra += ["--link-key", key]
    for a in vehicle_args:
        extra += ["--vehicle-arg", a]
    return extra


def log_of(out, process):
    try:
        with open(os.path.join(out, "logs", process + ".log")) as f:
            return f.read()
    except OSError:
        return ""


def summary(text):
    """The bridge's exit summary as {class: count}: dropped-line classes, sequence classes,
    implausible, link lost, ticks answered and the link input counters."""
    counts = {}
    dropped = re.search(r"dropped lines: (\d+) \((.*?)\), (\d+) unexpected sentences", text)
    if not dropped:
        raise AssertionError("no exit summary in the bridge's log:\n" + text[-3000:])
    counts["dropped_total"] = int(dropped.group(1))
    counts.update((k, int(v)) for k, v in re.findall(r"(\w+) (\d+)", dropped.group(2)))
    counts["unexpected"] = int(dropped.group(3))
    seq = re.search(r"sequence: past_seq (\d+), future_seq (\d+), repeated_seq (\d+) \(dropped\); implausible (\d+)", text)
    counts.update(past_seq=int(seq.group(1)), future_seq=int(seq.group(2)), repeated_seq=int(seq.group(3)),
                  implausible=int(seq.group(4)))
    counts["repeated_nav"] = int(re.search(r"(\d+) repeated navigation sentences", text).group(1))
    counts["link_lost"] = int(re.search(r"link lost (\d+) times", text).group(1))
    counts["ticks_answered"] = int(re.search(r"auv_bridge: (\d+) ticks answered,", text).group(1))
    link = re.search(r"link input: (\d+) datagrams, (\d+) bytes, (\d+) sentences, (\d+) duplicates, (\d+) overflowed", text)
    counts.update(datagrams=int(link.group(1)), sentences=int(link.group(3)), duplicates=int(link.group(4)),
                  overflowed=int(link.group(5)))
    counts["kernel_dropped"] = int(re.search(r"(\d+) dropped by the kernel", text).group(1))
    counts["rudder_mismatch"] = int(re.search(r"rudder_mismatch (\d+)", text).group(1))
    handshake = re.search(r"handshake: .*; (\d+) hellos, (\d+) answered, foreign_hello (\d+)", text)  # with a key
    if handshake:
        counts.update(hellos=int(handshake.group(1)), hello_answers=int(handshake.group(2)),
                      foreign_hello=int(handshake.group(3)))
    return counts


# Summary classes and their names in metrics.json processes.auv_bridge (auv/counters).
METRICS_NAMES = {"future_seq": "future_seq", "past_seq": "past_seq", "repeated_seq": "repeated_seq",
                 "implausible": "implausible", "link_lost": "link_lost", "ticks_answered": "ticks_answered",
                 "unauthenticated": "dropped_unauthenticated", "bad_tag": "dropped_bad_tag",
                 "dropped_total": "dropped_lines", "overflowed": "link_overflowed",
                 "kernel_dropped": "link_kernel_dropped", "rudder_mismatch": "rudder_mismatch",
                 "hellos": "hellos", "hello_answers": "hello_answers", "foreign_hello": "foreign_hellos"}


def assert_metrics_show(test, out, counts):
    """metrics.json says what the bridge's exit summary says: every attack class as what it was."""
    bridge = m.read_metrics(out)["processes"].get("auv_bridge")
    test.assertIsNotNone(bridge, "no auv_bridge counters in metrics.json")
    for summary_name, metrics_name in METRICS_NAMES.items():
        test.assertEqual(bridge.get(metrics_name, 0), counts.get(summary_name, 0),
                         "%s in metrics.json: %s" % (metrics_name, bridge))
