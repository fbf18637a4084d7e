"""What the hostile-input suite shares: the system harness, a recorder of the figures each test
reports (inputs tried per interface, crashes, ticks delayed against a quiet baseline measured in
the same run, data lost), and a minimal WebSocket client for the console."""
import base64
import json
import os
import re
import socket
import struct
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "system"))
from artss_harness import (ARTSS, CLI, DATA, Artss, Client, control_socket, late_ticks,  # noqa
                           read_key, status)

BUILD = os.environ.get("ARTSS_BUILD", os.path.join(os.path.dirname(__file__), "../../build"))
FIGURES = os.environ.get("ARTSS_HOSTILE_FIGURES", os.path.join(BUILD, "hostile-figures"))
SANITIZED = os.environ.get("ARTSS_SANITIZED") == "1"


def record(interface, test, inputs=0, crashes=0, quiet_late=None, hostile_late=None, lost=0,
           note=""):
    """Appends one figure line for the report (tests/hostile/report.py)."""
    os.makedirs(FIGURES, exist_ok=True)
    with open(os.path.join(FIGURES, "%s.jsonl" % interface), "a") as f:
        f.write(json.dumps({"interface": interface, "test": test, "inputs": inputs,
                            "crashes": crashes, "quiet_late": quiet_late,
                            "hostile_late": hostile_late, "lost": lost, "note": note}) + "\n")


def elapsed(client):
    return float(client.ok("status").field("elapsed_s"))


class Window:
    """Late ticks, slips and simulation time over a stretch of wall time, read from `status`
    by a client of its own (the hostile traffic does not go through it)."""

    def __init__(self, client):
        self.c = client
        self.late0, self.paced0, self.slips0 = late_ticks(client)
        self.w0 = time.monotonic()
        self.t0 = elapsed(client)

    def close(self):
        late, paced, slips = late_ticks(self.c)
        t = elapsed(self.c)
        w = time.monotonic()
        return {"late": late - self.late0, "paced": paced - self.paced0,
                "slips": slips - self.slips0, "sim_s": t - self.t0, "wall_s": w - self.w0}


def quiet_baseline(client, seconds):
    """The same instance left alone for SECONDS: what the machine itself costs in late ticks."""
    w = Window(client)
    time.sleep(seconds)
    return w.close()


def crashed(sim):
    """1 when the simulator died (a crash), else 0."""
    return 0 if sim.alive() else 1


class WebSocket:
    """Just enough of RFC 6455 for the tests: the handshake, masked text frames out, text and
    close frames in."""

    def __init__(self, port, cookie=None, origin=None, timeout=10):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=timeout)
        key = base64.b64encode(os.urandom(16)).decode()
        hdr = ["GET / HTTP/1.1", "Host: 127.0.0.1:%d" % port, "Upgrade: websocket",
               "Connection: Upgrade", "Sec-WebSocket-Key: " + key, "Sec-WebSocket-Version: 13",
               "Sec-WebSocket-Protocol: artss"]
        if cookie:
            hdr.append("Cookie: artss_session=" + cookie)
        if origin:
            hdr.append("Origin: " + origin)
        self.sock.sendall(("\r\n".join(hdr) + "\r\n\r\n").encode())
        resp = b""
        while b"\r\n\r\n" not in resp:
            chunk = self.sock.recv(4096)
            if not chunk:
                self.sock.close()
                raise ConnectionError("closed during the handshake: %r" % resp)
            resp += chunk
        head, self.buf = resp.split(b"\r\n\r\n", 1)
        self.status = int(head.split(b" ")[1])
        if self.status != 101:
            self.sock.close()
            raise ConnectionError("handshake refused: %r" % head[:80])

    def send(self, text):
        data = text.encode()
        mask = os.urandom(4)
        n = len(data)
        if n < 126:
            h = struct.pack("!BB", 0x81, 0x80 | n)
        elif n < 65536:
            h = struct.pack("!BBH", 0x81, 0x80 | 126, n)
        else:
            h = struct.pack("!BBQ", 0x81, 0x80 | 127, n)
        self.sock.sendall(h + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data)))

    def _need(self, n):
        while len(self.buf) < n:
            chunk = self.sock.recv(65536)
            if not chunk:
                raise ConnectionError("WebSocket closed")
            self.buf += chunk

    def recv(self):
        """The next message as a dict; ConnectionError on a close frame."""
        while True:
            self._need(2)
            b0, b1 = self.buf[0], self.buf[1]
            n, off = b1 & 0x7F, 2
            if n == 126:
                self._need(4)
                n, off = struct.unpack("!H", self.buf[2:4])[0], 4
            elif n == 127:
                self._need(10)
                n, off = struct.unpack("!Q", self.buf[2:10])[0], 10
            self._need(off + n)
            payload, self.buf = self.buf[off:off + n], self.buf[off + n:]
            op = b0 & 0x0F
            if op == 8:
                raise ConnectionError("WebSocket closed by the server: %r" % payload[2:])
            if op == 1:
                return json.loads(payload.decode())

    def wait_for(self, kind, timeout=20, pred=lambda m: True):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            m = self.recv()
            if m.get("t") == kind and pred(m):
                return m
        raise TimeoutError("no %s message" % kind)

    def close(self):
        self.sock.close()


def http(port, method, path, body=None, headers=None, timeout=10):
    """One HTTP/1.1 request; returns (status, headers text, body bytes)."""
    s = socket.create_connection(("127.0.0.1", port), timeout=timeout)
    lines = ["%s %s HTTP/1.1" % (method, path), "Host: 127.0.0.1:%d" % port, "Connection: close"]
    lines += headers or []
    data = body.encode() if isinstance(body, str) else (body or b"")
    if body is not None:
        lines += ["Content-Type: application/x-www-form-urlencoded",
                  "Content-Length: %d" % len(data)]
    s.sendall(("\r\n".join(lines) + "\r\n\r\n").encode() + data)
    resp = b""
    try:
        while True:
            chunk = s.recv(65536)
            if not chunk:
                break
            resp += chunk
            m = re.search(rb"content-length: (\d+)", resp, re.I)
            if b"\r\n\r\n" in resp and m and len(resp.split(b"\r\n\r\n", 1)[1]) >= int(m.group(1)):
                break
    except socket.timeout:
        pass
    s.close()
    if not resp:
        return None, "", b""
    head, _, rest = resp.partition(b"\r\n\r\n")
    return int(head.split(b" ")[1]), head.decode(errors="replace"), rest


def add_user(users, name, role, password):
    import subprocess
    subprocess.run([ARTSS, "user", "add", name, "--role", role, "--file", users,
                    "--password-stdin"], input=password + "\n", text=True, check=True,
                   capture_output=True)


def login(port, user, password):
    """Logs in; returns (status, session id or None)."""
    code, head, body = http(port, "POST", "/api/login", "user=%s&password=%s" % (user, password))
    m = re.search(r"artss_session=([0-9a-f]{64})", head)
    return code, (m.group(1) if m else None), body
