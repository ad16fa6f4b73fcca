"""Headless Chromium driven over the DevTools protocol, with the standard library only (a minimal
WebSocket client): load a page, evaluate JavaScript in it, take a screenshot. Every wait is bounded.
Used by test_monitor_page.py."""
import base64
import json
import os
import re
import shutil
import socket
import struct
import subprocess
import time
import urllib.request

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-default-apps", "--disable-extensions", "--mute-audio",
         # Nothing leaves the machine: no name resolves but the page's own 127.0.0.1.
         "--host-resolver-rules=MAP * ~NOTFOUND , EXCLUDE 127.0.0.1"]


def find_chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def unavailable():
    """Why headless Chromium cannot be used here (None when it can): not installed, or it does not
    start (it renders about:blank to a DOM dump, bounded)."""
    path = find_chromium()
    if path is None:
        return "chromium is not installed (apt-get install chromium): the page cannot be loaded in a browser here"
    try:
        r = subprocess.run([path, *FLAGS, "--dump-dom", "about:blank"], capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:
        return f"{path} --headless did not render about:blank within 60 s"
    if r.returncode != 0 or "<body>" not in r.stdout:
        return f"{path} --headless cannot run here (exit {r.returncode}): {r.stderr.strip()[-500:]}"
    return None


class WebSocket:
    """A text-frame WebSocket client (RFC 6455), enough for the DevTools protocol."""

    def __init__(self, url, timeout):
        m = re.match(r"ws://([^/:]+):(\d+)(/.*)", url)
        host, port, path = m.group(1), int(m.group(2)), m.group(3)
        self.sock = socket.create_connection((host, port), timeout=timeout)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall((f"GET {path} HTTP/1.1\r\nHost: {host}:{port}\r\nUpgrade: websocket\r\n"
                           f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n").encode())
        head = b""
        while b"\r\n\r\n" not in head:
            chunk = self.sock.recv(4096)
            if not chunk:
                raise ConnectionError("DevTools closed the WebSocket handshake")
            head += chunk
        if b" 101 " not in head.split(b"\r\n", 1)[0]:
            raise ConnectionError("DevTools refused the WebSocket: " + head.split(b"\r\n", 1)[0].decode())
        self.buffer = head.split(b"\r\n\r\n", 1)[1]

    def send(self, text):
        data = text.encode()
        header = bytes([0x81])
        n = len(data)
        if n < 126:
            header += bytes([0x80 | n])
        elif n < 65536:
            header += bytes([0x80 | 126]) + struct.pack(">H", n)
        else:
            header += bytes([0x80 | 127]) + struct.pack(">Q", n)
        mask = os.urandom(4)
        self.sock.sendall(header + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data)))

    def _read(self, n):
        while len(self.buffer) < n:
            chunk = self.sock.recv(1 << 16)
            if not chunk:
                raise ConnectionError("DevTools closed the WebSocket")
            self.buffer += chunk
        out, self.buffer = self.buffer[:n], self.buffer[n:]
        return out

    def receive(self):
        message = b""
        while True:
            b0, b1 = self._read(2)
            n = b1 & 0x7F
            if n == 126:
                n = struct.unpack(">H", self._read(2))[0]
            elif n == 127:
                n = struct.unpack(">Q", self._read(8))[0]
            payload = self._read(n)
            opcode = b0 & 0x0F
            if opcode == 0x8:
                raise ConnectionError("DevTools closed the WebSocket")
            if opcode in (0x9, 0xA):  # ping / pong: not expected from DevTools; skip
                continue
            message += payload
            if b0 & 0x80:
                return message.decode()

    def close(self):
        try:
            self.sock.close()
        except OSError:
            pass


class Browser:
    """chromium --headless --remote-debugging-port=0 on a fresh profile, showing one page."""

    def __init__(self, url, profile_dir, width=1400, height=900, timeout=30):
        self.log_path = os.path.join(profile_dir, "chromium.log")
        self.log = open(self.log_path, "w")
        self.proc = subprocess.Popen([find_chromium(), *FLAGS, f"--user-data-dir={profile_dir}/profile",
                                      f"--window-size={width},{height}", "--remote-debugging-address=127.0.0.1",
                                      "--remote-debugging-port=0", url],
                                     stdout=self.log, stderr=subprocess.STDOUT)
        self.next_id = 0
        self.ws = None
        deadline = time.monotonic() + timeout
        port = None
        while port is None and time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError("chromium exited with %d: %s" % (self.proc.returncode, self.output()[-2000:]))
            m = re.search(r"DevTools listening on ws://127\.0\.0\.1:(\d+)/", self.output())
            port = int(m.group(1)) if m else None
            time.sleep(0.1)
        if port is None:
            raise RuntimeError("chromium gave no DevTools port in %d s" % timeout)
        page = None
        while page is None and time.monotonic() < deadline:
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=5) as r:
                targets = json.load(r)
            page = next((t for t in targets if t.get("type") == "page" and "webSocketDebuggerUrl" in t), None)
            if page is None:
                time.sleep(0.1)
        if page is None:
            raise RuntimeError("chromium shows no page in %d s" % timeout)
        self.ws = WebSocket(page["webSocketDebuggerUrl"], timeout)

    def output(self):
        with open(self.log_path, errors="replace") as f:
            return f.read()

    def call(self, method, **params):
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            reply = json.loads(self.ws.receive())
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})

    def evaluate(self, expression):
        """The value of a JavaScript expression in the page (JSON-serialisable)."""
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        if "exceptionDetails" in result:
            raise RuntimeError("page script failed: %s" % result["exceptionDetails"])
        return result["result"].get("value")

    def screenshot(self, path):
        data = self.call("Page.captureScreenshot", format="png")["data"]
        with open(path, "wb") as f:
            f.write(base64.b64decode(data))

    def close(self):
        if self.ws:
            self.ws.close()
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(timeout=10)
        self.log.close()
