"""Starts the real artss binary on free ports and talks to it over its sockets, as a ground system
or an operator's artss-cli would. Shared by the system tests."""
import os
import re
import shutil
import socket
import sqlite3
import subprocess
import tempfile
import time
import unittest

BUILD = os.environ.get("ARTSS_BUILD", os.path.join(os.path.dirname(__file__), "../../build"))
ARTSS = os.environ.get("ARTSS_BIN", os.path.join(BUILD, "artss"))
CLI = os.environ.get("ARTSS_CLI", os.path.join(BUILD, "artss-cli"))
DATA = os.environ.get("ARTSS_DATA_DIR", os.path.join(os.path.dirname(__file__), "../../data"))


def data_with_link(prefix, link, text, scenario):
    """A copy of the data tree in a new temporary folder with the link profile LINK
    (spacecraft/artss-geo/link-LINK.yaml, holding TEXT) and the scenario SCENARIO: the default
    scenario on that link."""
    d = tempfile.mkdtemp(prefix=prefix)
    shutil.copytree(DATA, d, dirs_exist_ok=True)
    with open(os.path.join(d, "spacecraft/artss-geo/link-%s.yaml" % link), "w") as f:
        f.write(text)
    with open(os.path.join(DATA, "scenarios/default.yaml")) as f:
        scen = f.read().replace("name: default", "name: " + scenario)
    scen = scen.replace("spacecraft: artss-geo", "spacecraft: artss-geo\nlink: " + link)
    with open(os.path.join(d, "scenarios/%s.yaml" % scenario), "w") as f:
        f.write(scen)
    return d


def start_replay(db, speed):
    """`artss replay DB` at SPEED on a free TM port: (the process, its TM port)."""
    p = subprocess.Popen([ARTSS, "replay", db, "--speed", speed, "--tm", "127.0.0.1:0"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    while True:
        line = p.stdout.readline()
        if not line:
            raise RuntimeError("artss replay exited: %s" % p.stderr.read())
        if "telemetry" in line:
            return p, int(line.split(":")[1].split()[0])


class Reply:
    def __init__(self, ok, lines, error=None):
        self.ok, self.lines, self.error = ok, lines, error

    def field(self, key):
        """Value of a 'key value...' data line (as in `status`)."""
        for line in self.lines:
            if line.split(" ", 1)[0] == key:
                return line.split(" ", 1)[1] if " " in line else ""
        raise KeyError(key)


class Client:
    """A control-port connection speaking the documented line protocol."""

    def __init__(self, port, timeout=10.0, auth=True):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=timeout)
        self.buf = b""
        self.asyncs = []
        self.hello = self.readline()
        assert self.hello.startswith("* hello artss"), self.hello
        if auth:
            self.authenticate()

    def authenticate(self, key=None):
        """Sends 'auth KEY' with the key from the file the greeting names (docs/security.md)."""
        r = self.cmd("auth " + (key if key is not None else read_key(self.hello)))
        assert r.ok, "auth refused: %s" % r.error

    def readline(self):
        while b"\n" not in self.buf:
            chunk = self.sock.recv(65536)
            if not chunk:
                raise ConnectionError("control port closed")
            self.buf += chunk
        line, self.buf = self.buf.split(b"\n", 1)
        return line.decode()

    def send_raw(self, data):
        self.sock.sendall(data)

    def reply(self):
        """Reads the next reply, keeping asynchronous lines aside."""
        while True:
            line = self.readline()
            if line.startswith("* "):
                self.asyncs.append(line)
                continue
            if line.startswith("error: "):
                return Reply(False, [], line[len("error: "):])
            m = re.fullmatch(r"ok (\d+)", line)
            assert m, "not a reply header: %r" % line
            return Reply(True, [self.readline() for _ in range(int(m.group(1)))])

    def cmd(self, line):
        self.send_raw((line + "\n").encode())
        return self.reply()

    def ok(self, line):
        r = self.cmd(line)
        assert r.ok, "%s -> error: %s" % (line, r.error)
        return r

    def value(self, name):
        r = self.ok("get " + name)
        parts = r.lines[0].split()
        assert parts[0] == name
        return float(parts[1])

    def close(self):
        self.sock.close()


def key_path(hello):
    """The control key's file, as the greeting names it ('... auth FILE')."""
    m = re.search(r" auth (\S+)$", hello)
    assert m, "the greeting names no key file: %r" % hello
    return m.group(1)


def read_key(hello):
    with open(key_path(hello)) as f:
        return f.read().strip()


def control_socket(port, timeout=10.0):
    """A raw, authenticated control-port socket (greeting and auth reply consumed), for tests
    that send bytes the Client would not."""
    c = Client(port, timeout=timeout)
    assert not c.buf, c.buf
    return c.sock


class Artss:
    """One artss process with its own log file, on a free control port."""

    def __init__(self, *args, scenario="default"):
        self.dir = tempfile.mkdtemp(prefix="artss-test-")
        self.log = os.path.join(self.dir, "artss.log")
        cmd = [ARTSS, "--scenario", scenario, "--data-dir", DATA, "--control", "127.0.0.1:0",
               "--tm", "127.0.0.1:0", "--tc", "127.0.0.1:0", "--console", "127.0.0.1:0",
               "--users", os.path.join(self.dir, "users"), "--log", self.log,
               "--control-key", os.path.join(self.dir, "control.key")] + list(args)
        # Client-named files (save, restore, event load, record) may live in any temporary
        # directory a test makes; a test of the confinement itself passes its own --files.
        if "--files" not in args:
            cmd += ["--files", tempfile.gettempdir()]
        self.proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                     text=True)
        self.banner = []
        self.port = self.tm_port = self.tc_port = self.console_port = None
        deadline = time.time() + 20
        while not self.banner or not self.banner[-1].lstrip().startswith("event log"):
            line = self.proc.stdout.readline()
            if not line:
                raise RuntimeError("artss exited: %s" % self.proc.stderr.read())
            self.banner.append(line)
            m = re.search(r"control port\s+127\.0\.0\.1:(\d+)", line)
            if m:
                self.port = int(m.group(1))
            m = re.search(r"telemetry\s+127\.0\.0\.1:(\d+)", line)
            if m:
                self.tm_port = int(m.group(1))
            m = re.search(r"console\s+http://127\.0\.0\.1:(\d+)/", line)
            if m:
                self.console_port = int(m.group(1))
            m = re.search(r"telecommands\s+127\.0\.0\.1:(\d+)", line)
            if m:
                self.tc_port = int(m.group(1))
            assert time.time() < deadline, "no banner"

    def links(self, first):
        """The TTC ports of each fleet member, by name: FIRST (the first member) on the
        scenario's ports, the others as the banner lists them ("sc NAME tm HOST:PORT tc ...")."""
        ports = {first: (self.tm_port, self.tc_port)}
        for line in self.banner:
            m = re.search(r"sc (\w+)\s+tm 127\.0\.0\.1:(\d+) tc 127\.0\.0\.1:(\d+)", line)
            if m:
                ports[m.group(1)] = (int(m.group(2)), int(m.group(3)))
        return ports

    def client(self):
        return Client(self.port)

    def cli(self, *words, timeout=30):
        return subprocess.run([CLI, "--port", str(self.port)] + list(words), capture_output=True,
                              text=True, timeout=timeout)

    def kill9(self):
        """SIGKILL: no shutdown, no flushing; what a crash leaves behind."""
        self.proc.kill()
        self.proc.wait()
        self.proc.stdout.close()
        self.proc.stderr.close()

    def alive(self):
        return self.proc.poll() is None

    def stop(self):
        if self.alive():
            try:
                c = self.client()
                c.cmd("shutdown")
                c.close()
            except OSError:
                pass
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.proc.stdout.close()
        self.proc.stderr.close()
        return self.proc.returncode


def status(client):
    return client.ok("status")


def late_ticks(client):
    """(late, paced, slips) from `status`."""
    m = re.match(r"(\d+) of (\d+) paced, slips (\d+)", status(client).field("late_ticks"))
    return tuple(int(x) for x in m.groups())


def run_batch(*args, timeout=120):
    """Runs `artss run` (headless batch validation) with the test data; returns the
    CompletedProcess (returncode 0 all checks held, 1 one failed, 2 could not start)."""
    return subprocess.run([ARTSS, "run", "--data-dir", DATA] + list(args), capture_output=True,
                          text=True, timeout=timeout)


class FleetCase(unittest.TestCase):
    """A test of a fleet on one artss: the class's SIM and its client C, started by the subclass's
    setUpClass, stopped here; pool values by spacecraft and waits on a condition."""

    @classmethod
    def tearDownClass(cls):
        cls.c.close()
        cls.sim.stop()

    def value(self, sc, name):
        return float(self.c.ok("get %s:%s" % (sc, name)).lines[0].split()[1])

    def wait(self, pred, what, timeout=20):
        deadline = time.time() + timeout
        while time.time() < deadline:
            if pred():
                return
            time.sleep(0.05)
        self.fail(what)


class ScratchCase(unittest.TestCase):
    """A test case with a scratch directory of its own, removed afterwards, and the TM packets
    of a recording read back in order."""
    prefix = "artss-test-"

    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix=self.prefix)

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def path(self, name):
        return os.path.join(self.dir, name)

    def write(self, name, text):
        with open(self.path(name), "w") as f:
            f.write(text)
        return self.path(name)

    def tm(self, db, after_ns=-1):
        con = sqlite3.connect(db)
        rows = [bytes(r[0]) for r in
                con.execute("SELECT data FROM tm WHERE t_ns > ? ORDER BY seq", (after_ns,))]
        con.close()
        return rows
