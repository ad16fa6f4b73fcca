#!/usr/bin/python3
"""auv_monitor in a real browser: a 40-tick realtime mission through the launcher with --monitor
(the URL printed, the JSON snapshot advancing), and headless Chromium, driven over the DevTools
protocol, on a second auv_monitor started by the test: from the rendered page (DOM), the vehicle's
tick and position advance, the page loaded nothing but its own server's files, and once the mission
is over the vehicle is shown silent. A screenshot is written to the build tree (its path printed).
Skipped, saying why, where Chromium is not installed."""
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import time
import unittest
import urllib.request

import cdp
import missions as m

UNAVAILABLE = cdp.unavailable()
TICKS = 40


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def fetch_json(url):
    with urllib.request.urlopen(url, timeout=5) as r:
        return json.load(r)


def vehicle(snapshot, vid):
    return next((v for v in snapshot["vehicles"] if v["id"] == vid), None)


@unittest.skipIf(UNAVAILABLE, UNAVAILABLE)
class MonitorInABrowser(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = m.temp_dir("auv_monitor_")
        cls.procs = []
        cls.browser = None
        try:
            cls.fly()
        except Exception:
            cls.tearDownClass()
            raise

    @classmethod
    def fly(cls):
        env = dict(os.environ, AUV_DOMAIN_ID=str(m.Context.domain), AUV_PARENT_PID=str(os.getpid()))
        # The test's own monitor (any free port), for the browser.
        cls.monitor_log = os.path.join(cls.dir, "monitor.log")
        with open(cls.monitor_log, "w") as f:
            cls.monitor = subprocess.Popen([os.path.join(m.Context.build_dir, "services", "monitor", "auv_monitor"),
                                            "--port", "0", "--silence", "2", "--mission", "cable_tracking_paper"],
                                           env=env, stdout=f, stderr=subprocess.STDOUT)
        cls.procs.append(cls.monitor)
        cls.url = m.wait_for(lambda: cls.url_in(cls.monitor_log), 15)
        if not cls.url:
            raise AssertionError("auv_monitor printed no URL: " + open(cls.monitor_log).read())
        # The mission, through the launcher, with its own monitor.
        mission = m.mission_variant(cls.dir, "cable_tracking_paper", [], "short", ticks=TICKS)
        cls.launcher_port = free_port()
        cls.launcher_err = os.path.join(cls.dir, "launcher.err")
        with open(cls.launcher_err, "w") as f:
            cls.launcher = subprocess.Popen(m.launcher_command(mission, os.path.join(cls.dir, "out"), "--clock", "realtime",
                                                               "--monitor", "--monitor-port", str(cls.launcher_port)),
                                            stdout=subprocess.DEVNULL, stderr=f, env=env)
        cls.procs.append(cls.launcher)

    @staticmethod
    def url_in(path):
        with open(path) as f:
            found = re.search(r"^auv_monitor: (http://127\.0\.0\.1:\d+/)", f.read(), re.M)
        return found.group(1) if found else None

    @classmethod
    def tearDownClass(cls):
        if cls.browser:
            cls.browser.close()
        m.stop_processes(cls.procs)  # only what this test started, by PID
        shutil.rmtree(cls.dir, ignore_errors=True)

    def read_page(self):
        return self.browser.evaluate("""(() => {
            const v = document.querySelector('#vehicle-1');
            if (!v || v.dataset.tick === '') return null;
            const text = (c) => v.querySelector('.' + c).textContent;
            return {tick: Number(v.dataset.tick), x: Number(v.dataset.x), y: Number(v.dataset.y),
                    silent: v.dataset.silent, position: text('position'), rudder: text('rudder'),
                    liveness: text('liveness'), flags: text('flags'), ratio: text('ratio'),
                    connection: document.getElementById('connection').dataset.state,
                    resources: performance.getEntriesByType('resource').map((r) => r.name),
                    origin: location.origin};
        })()""")

    def test_1_launcher_prints_the_url_and_its_monitor_advances(self):
        line = m.wait_for(lambda: re.search(r"live view at (http://127\.0\.0\.1:%d/)" % self.launcher_port,
                                            open(self.launcher_err).read()), 60)
        self.assertTrue(line, open(self.launcher_err).read())
        api = line.group(1) + "api/state"
        first = m.wait_for(lambda: (vehicle(fetch_json(api), 1) or {}).get("seq") is not None, 30)
        self.assertTrue(first, "the launcher's monitor never heard vehicle 1")
        a = vehicle(fetch_json(api), 1)["seq"]
        later = m.wait_for(lambda: vehicle(fetch_json(api), 1)["seq"] >= a + 2, 10)
        self.assertTrue(later, f"the launcher's monitor stayed at tick {a}")

    def test_2_page_shows_the_vehicle_advancing_then_silent(self):
        self.browser = type(self).browser = cdp.Browser(self.url, self.dir, height=1150)
        first = m.wait_for(self.read_page, 60, interval=0.25)
        self.assertTrue(first, "the page never showed vehicle 1: " + str(self.browser.evaluate("document.body.innerText")))
        later = m.wait_for(lambda: (lambda p: p if p and p["tick"] >= first["tick"] + 4 else None)(self.read_page()), 20,
                           interval=0.25)
        self.assertTrue(later, f"the page stayed at tick {first['tick']}: {self.read_page()}")
        print(f"page: tick {first['tick']} at {first['position']} -> tick {later['tick']} at {later['position']}")
        self.assertGreater(later["tick"], first["tick"])
        self.assertNotEqual((first["x"], first["y"]), (later["x"], later["y"]))
        self.assertNotEqual(first["position"], later["position"])
        self.assertEqual(later["connection"], "live")
        self.assertEqual(later["silent"], "false")
        self.assertIn("limit ±25°", later["rudder"])
        self.assertRegex(later["ratio"], r"^\d+\.\d{3} ")  # the GA over the exact optimum, a number
        # Nothing but the monitor's own files and streams: the page works without the internet.
        self.assertTrue(later["resources"])
        for r in later["resources"]:
            self.assertTrue(r.startswith(later["origin"] + "/"), r)
        # The map is drawn: the canvas holds vehicle 1's colour (its track and its marker).
        drawn = self.browser.evaluate("""(() => { const c = document.getElementById('map');
            const h = colour(1), r = parseInt(h.slice(1, 3), 16), g = parseInt(h.slice(3, 5), 16),
                  b = parseInt(h.slice(5, 7), 16);
            const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data; let n = 0;
            for (let i = 0; i < d.length; i += 4) if (d[i] === r && d[i + 1] === g && d[i + 2] === b) ++n;
            return n; })()""")
        self.assertGreater(drawn, 20, "no track pixels on the map")
        out_dir = os.path.join(m.Context.build_dir, "test-output")
        os.makedirs(out_dir, exist_ok=True)
        shot = os.path.join(out_dir, "monitor_page.png")
        self.browser.screenshot(shot)
        self.assertGreater(os.path.getsize(shot), 10000)
        print(f"screenshot of the page during the flight: {shot}")
        # The mission ends (its tick limit), the vehicle goes quiet: the page says so.
        self.assertEqual(self.launcher.wait(timeout=TICKS * 0.5 + 90), m.EXIT_TICK_LIMIT, open(self.launcher_err).read())
        silent = m.wait_for(lambda: (lambda p: p if p and p["silent"] == "true" else None)(self.read_page()), 15,
                            interval=0.25)
        self.assertTrue(silent, f"the vehicle is not shown silent after the mission: {self.read_page()}")
        self.assertIn("silent for", silent["liveness"])
        self.assertIn("silent", silent["flags"])
        self.assertEqual(silent["tick"], TICKS - 1)
        shot2 = os.path.join(out_dir, "monitor_page_silent.png")
        self.browser.screenshot(shot2)
        print(f"screenshot after the mission (vehicle silent): {shot2}")


if __name__ == "__main__":
    m.main(sys.argv)
