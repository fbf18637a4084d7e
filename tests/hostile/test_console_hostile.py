"""The web console's server side under hostile clients (defects 2 and 8 of issue 18): where it
listens, WebSockets from foreign origins, a logged-out session's open WebSockets, 300 commands
back to back, a login flood against one user name, oversized headers, malformed HTTP."""
import os
import random
import re
import socket
import time
import unittest

from hostile import (Artss, Client, WebSocket, Window, add_user, crashed, http, login,
                     quiet_baseline, record)


def listening(port):
    """Local addresses of the sockets listening on PORT (from /proc/net/tcp and tcp6)."""
    found = []
    for name in ("/proc/net/tcp", "/proc/net/tcp6"):
        with open(name) as f:
            for line in f.readlines()[1:]:
                local, state = line.split()[1], line.split()[3]
                addr, p = local.split(":")
                if state == "0A" and int(p, 16) == port:
                    found.append(addr)
    return found


class ConsoleHostile(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.sim = Artss()
        cls.c = cls.sim.client()
        cls.port = cls.sim.console_port
        users = os.path.join(cls.sim.dir, "users")
        add_user(users, "boss", "instructor", "right-horse-battery")
        add_user(users, "ops", "operator", "ops-password-1")
        add_user(users, "victim", "instructor", "victim-password-1")

    @classmethod
    def tearDownClass(cls):
        cls.c.close()
        cls.sim.stop()

    def test_listens_on_loopback_only(self):
        """Defect 2: --console 127.0.0.1:PORT listens there, not on every interface."""
        addrs = listening(self.port)
        self.assertEqual(addrs, ["0100007F"], addrs)  # 127.0.0.1, and nothing else
        record("console", "listening address", inputs=1, crashes=crashed(self.sim))

    def test_foreign_origin_refused(self):
        """Defect 8: a page of another origin cannot open the WebSocket; this server's can."""
        code, sid, _ = login(self.port, "boss", "right-horse-battery")
        self.assertEqual(code, 200)
        for origin in ("http://evil.example", "http://127.0.0.1:1", "null",
                       "http://127.0.0.1:%d.evil" % self.port):
            with self.assertRaises(ConnectionError):
                WebSocket(self.port, sid, origin=origin)
        ws = WebSocket(self.port, sid, origin="http://127.0.0.1:%d" % self.port)
        self.assertEqual(ws.wait_for("hello")["user"], "boss")
        ws.close()
        log = " ".join(self.c.ok("log --last 50 --severity warning").lines)
        self.assertIn("is not this server's", log)
        record("console", "foreign origins", inputs=4, crashes=crashed(self.sim))

    def test_logout_closes_websockets(self):
        """Defect 8: after logout the session's open WebSocket is closed and cannot command."""
        code, sid, _ = login(self.port, "boss", "right-horse-battery")
        ws = WebSocket(self.port, sid)
        ws.wait_for("hello")
        acc0 = float(self.c.ok("get TC.ACC_COUNT").lines[0].split()[1])
        code, _, _ = http(self.port, "POST", "/api/logout", "",
                          headers=["Cookie: artss_session=" + sid])
        self.assertEqual(code, 200)
        with self.assertRaises((ConnectionError, OSError)):
            for _ in range(50):  # the close frame arrives; sending after it fails
                ws.send("cmd 1 tc TC_NOOP")
                ws.recv()
        ws.close()
        time.sleep(0.6)  # a command would have run at the next 250 ms subsystem tick
        acc1 = float(self.c.ok("get TC.ACC_COUNT").lines[0].split()[1])
        self.assertEqual(acc0, acc1)
        record("console", "logged-out WebSocket", inputs=50, crashes=crashed(self.sim))

    def test_empty_bodies_and_messages(self):
        """An empty POST body (Content-Length: 0) and an empty WebSocket message: answered, and
        the server lives (in the sanitizer build an empty logout body aborted artss: a memcpy
        from the NULL libwebsockets passes for no data)."""
        code, _, _ = http(self.port, "POST", "/api/login", "")
        self.assertEqual(code, 400)
        code, _, _ = http(self.port, "POST", "/api/logout", "")
        self.assertEqual(code, 200)
        code, sid, _ = login(self.port, "ops", "ops-password-1")
        ws = WebSocket(self.port, sid)
        ws.wait_for("hello")
        ws.send("")
        ws.send("cmd 7 get TC.ACC_COUNT")
        while True:
            m = ws.recv()
            if m["t"] == "reply" and m["id"] == 7:
                break
        ws.close()
        self.assertTrue(self.sim.alive())
        record("console", "empty bodies and messages", inputs=3, crashes=crashed(self.sim))

    def test_300_commands_300_replies(self):
        """Defect 8: 300 commands back to back: every one gets its reply, in order."""
        code, sid, _ = login(self.port, "ops", "ops-password-1")
        ws = WebSocket(self.port, sid)
        ws.wait_for("hello")
        n = 300
        for i in range(n):
            ws.send("cmd %d get TC.ACC_COUNT" % (i + 1))
        ids = []
        while len(ids) < n:
            m = ws.recv()
            if m["t"] == "reply":
                ids.append(m["id"])
        self.assertEqual(ids, list(range(1, n + 1)))
        ws.close()
        record("console", "commands back to back", inputs=n, crashes=crashed(self.sim), lost=0)

    def test_login_flood_cannot_lock_out(self):
        """Defect 8: a local process failing logins for 'victim' as fast as it can delays victim
        by the backoff only (at most 30 s), and nobody else at all."""
        tries = 0
        blocked = 0
        t_end = time.monotonic() + 3
        while time.monotonic() < t_end or tries < 8:
            code, _, body = login(self.port, "victim", "wrong%d" % tries)
            tries += 1
            blocked += code == 429
            self.assertIn(code, (401, 429))
        self.assertGreater(blocked, 0)
        # Another user logs in at once.
        code, sid, _ = login(self.port, "ops", "ops-password-1")
        self.assertEqual(code, 200)
        # victim gets in once the announced wait has passed.
        code, _, body = login(self.port, "victim", "victim-password-1")
        if code == 429:
            wait = int(re.search(rb"try again in (\d+) s", body).group(1))
            self.assertLessEqual(wait, 30)
            time.sleep(wait + 0.2)
            code, _, body = login(self.port, "victim", "victim-password-1")
        self.assertEqual(code, 200, body)
        record("console", "login flood on one name", inputs=tries, crashes=crashed(self.sim))

    def test_big_headers_and_malformed_http(self):
        """Defect 8: headers of 8 KB and far more get an HTTP status; malformed requests do not
        disturb the simulation."""
        quiet = quiet_baseline(self.c, 2.0)
        w = Window(self.c)
        for n in (8 * 1024, 64 * 1024, 200 * 1024):
            code, _, _ = http(self.port, "GET", "/api/whoami", headers=["X-Big: " + "a" * n])
            self.assertEqual(code, 401, n)
            code, _, _ = http(self.port, "GET", "/api/whoami",
                              headers=["Cookie: artss_session=" + "f" * n])
            self.assertEqual(code, 401, n)
        rnd = random.Random(8)
        junk = 0
        for i in range(300):
            # A reply is read if one comes quickly; many of these never get one (a body that is
            # still to come), and the test does not wait for the server's own timeouts.
            s = socket.create_connection(("127.0.0.1", self.port), timeout=0.2)
            kind = i % 3
            if kind == 0:
                data = bytes(rnd.randrange(256) for _ in range(rnd.randrange(1, 2000)))
            elif kind == 1:
                data = b"POST /api/login HTTP/1.1\r\nHost: x\r\nContent-Length: %d\r\n\r\n" % \
                    rnd.randrange(0, 1 << 30) + os.urandom(rnd.randrange(0, 3000))
            else:
                data = b"GET /" + os.urandom(rnd.randrange(1, 500)).replace(b" ", b"%") + \
                    b" HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"
            try:
                s.sendall(data)
                s.recv(100)
            except OSError:
                pass
            s.close()
            junk += 1
        hostile = w.close()
        self.assertTrue(self.sim.alive())
        code, _, _ = http(self.port, "GET", "/api/whoami")
        self.assertEqual(code, 401)
        record("console", "oversized and malformed HTTP", inputs=junk + 6,
               crashes=crashed(self.sim), quiet_late=quiet["late"] / quiet["wall_s"],
               hostile_late=hostile["late"] / hostile["wall_s"], note="late ticks per wall second")


if __name__ == "__main__":
    unittest.main()
