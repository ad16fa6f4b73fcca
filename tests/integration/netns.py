"""Several "hosts" on one machine for the integration tests: one network namespace per process, on
a bridge inside a hub namespace, all made by the test and all removed whatever happens. Nothing
touches the host's own interfaces. Needs root (and nftables for packet loss)."""
import os
import shutil
import subprocess

import missions as m


def ip(*args):
    subprocess.run(["ip", *args], check=True, capture_output=True, text=True, timeout=30)


def unavailable():
    """Why network namespaces cannot be made here (None when they can): root is not enough inside an
    unprivileged container."""
    if os.geteuid() != 0:
        return "needs root to create network namespaces (ip netns)"
    if not shutil.which("ip"):
        return "needs iproute2 (ip)"
    probe = f"auvprobe{os.getpid()}"
    made = subprocess.run(["ip", "netns", "add", probe], capture_output=True, text=True, timeout=30)
    if made.returncode != 0:
        return "cannot create a network namespace here: " + made.stderr.strip()
    subprocess.run(["ip", "netns", "del", probe], capture_output=True, timeout=30)
    return None


def discovery_server_unavailable():
    """Why a Fast DDS Discovery Server cannot run in namespaces here (None when it can)."""
    return unavailable() or (None if shutil.which("fast-discovery-server") else
                             "fast-discovery-server is not installed (apt-get install fastdds-tools)")


class Hosts:
    """Namespaces <prefix><short> for each short name, on 10.77.0.<i>/24 through a bridge."""

    def __init__(self, prefix, shorts, multicast=True):
        self.prefix = prefix
        self.shorts = list(shorts)
        self.multicast = multicast  # False: no multicast route in any namespace (discovery server test)
        self.namespaces = []
        self.procs = []

    def build(self):
        hub = self.prefix + "hub"
        ip("netns", "add", hub)
        self.namespaces.append(hub)
        ip("-n", hub, "link", "add", "br0", "type", "bridge")
        ip("-n", hub, "link", "set", "br0", "up")
        for i, short in enumerate(self.shorts, start=1):
            ns, inner, outer = self.prefix + short, f"v{self.prefix}{short}", f"h{self.prefix}{short}"
            ip("netns", "add", ns)
            self.namespaces.append(ns)
            ip("link", "add", inner, "type", "veth", "peer", "name", outer)
            ip("link", "set", inner, "netns", ns)
            ip("link", "set", outer, "netns", hub)
            ip("-n", hub, "link", "set", outer, "master", "br0", "up")
            ip("-n", ns, "addr", "add", f"10.77.0.{i}/24", "dev", inner)
            ip("-n", ns, "link", "set", inner, "up")
            ip("-n", ns, "link", "set", "lo", "up")
            if self.multicast:
                ip("-n", ns, "route", "add", "224.0.0.0/4", "dev", inner)  # DDS discovery multicast

    def drop_percent(self, short, percent):
        """nftables in that namespace drops this share of every UDP packet it sends (each link's
        traffic leaves one of them)."""
        rules = ("table inet auvloss {\n"
                 "  chain out { type filter hook output priority 0; policy accept;\n"
                 f"    meta l4proto udp numgen random mod 100 < {int(percent)} counter drop\n"
                 "  }\n}\n")
        subprocess.run(["ip", "netns", "exec", self.prefix + short, "nft", "-f", "-"], input=rules, check=True,
                       capture_output=True, text=True, timeout=30)

    def dropped_packets(self, short):
        out = subprocess.run(["ip", "netns", "exec", self.prefix + short, "nft", "list", "table", "inet", "auvloss"],
                             capture_output=True, text=True, timeout=30).stdout
        for line in out.splitlines():
            if "counter packets" in line:
                return int(line.split("counter packets")[1].split()[0])
        return 0

    def address(self, short):
        return f"10.77.0.{self.shorts.index(short) + 1}"

    def routes(self, short):
        return subprocess.run(["ip", "-n", self.prefix + short, "route", "show", "table", "all"],
                              capture_output=True, text=True, check=True, timeout=30).stdout

    def start(self, short, name, *args, env=None, log=None):
        return self.start_command(short, name, [m.binary(name), *args], env=env, log=log)

    def start_command(self, short, name, command, env=None, log=None):
        cmd = ["ip", "netns", "exec", self.prefix + short, *command]
        with open(log, "w") as f:
            p = subprocess.Popen(cmd, env=env, stdout=f, stderr=subprocess.STDOUT)
        self.procs.append((name, p))
        return p

    def start_discovery_server(self, short, port, log):
        """fast-discovery-server (server id 0, the prefix the profiles expect) on host short's address,
        once it says it runs; its process."""
        server = self.start_command(short, "fast-discovery-server",
                                    ["fast-discovery-server", "-i", "0", "-l", self.address(short), "-p", str(port)],
                                    log=log)
        if not m.wait_for(lambda: "Server is running" in open(log).read(), 10):
            raise AssertionError("the discovery server did not start: " + open(log).read())
        return server

    def rx_packets(self, short):
        out = subprocess.run(["ip", "-n", self.prefix + "hub", "-s", "link", "show", f"h{self.prefix}{short}"],
                             capture_output=True, text=True, check=True).stdout.splitlines()
        rx = next(i for i, line in enumerate(out) if line.strip().startswith("RX:"))
        return int(out[rx + 1].split()[1])

    def remove(self):
        for _, p in self.procs:  # only the processes this test started, by PID
            if p.poll() is None:
                p.terminate()
        for _, p in self.procs:
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(timeout=10)
        for ns in reversed(self.namespaces):
            subprocess.run(["ip", "netns", "del", ns], capture_output=True, timeout=30)
        self.namespaces = []
