"""Installs the build into a staging prefix (DESTDIR) and uses the installed programs as a user
would, from a directory unrelated to the source tree and with no ARTSS_* variable set: they must
find their data beside themselves, even after the installed tree is moved. Then checks the
command-line conventions of every installed program (docs/cli.md) and that every option its
--help prints is in its man page, and verifies the systemd unit.

Generic on purpose: it iterates over whatever programs, subcommands, options and man pages the
build installs, so a new one is covered without a change here.

Environment: ARTSS_BUILD (the build tree), ARTSS_SOURCE (the source tree), ARTSS_SANITIZED."""
import glob
import gzip
import os
import re
import shutil
import subprocess
import tempfile
import unittest

BUILD = os.environ["ARTSS_BUILD"]
SOURCE = os.environ["ARTSS_SOURCE"]
SANITIZED = os.environ.get("ARTSS_SANITIZED", "0") == "1"
VERSION = os.environ["ARTSS_VERSION"]
STAGE = os.path.join(BUILD, "tests", "install", "stage")
PREFIX = "/usr"


def clean_env():
    """The environment of a user who has set nothing for ARTSS."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("ARTSS_")}
    env["LC_ALL"] = "C"
    return env


def run(argv, cwd, **kw):
    return subprocess.run(argv, cwd=cwd, env=clean_env(), capture_output=True, text=True,
                          timeout=120, **kw)


LONG = re.compile(r"(?<![\w-])--[a-z][a-z0-9-]*")
SHORT = re.compile(r"(?<![\w-])-[a-zA-Z](?=[ ,=]|$)")
ENV = re.compile(r"\bARTSS_[A-Z_]+\b")


def options(text):
    return set(LONG.findall(text)) | set(SHORT.findall(text))


# The tools this test uses, with the Debian package of each (scripts/deps.sh --test installs them).
TOOLS = {"xmllint": "libxml2-utils", "groff": "groff-base", "objcopy": "binutils",
         "systemd-analyze": "systemd"}


class Installed(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        missing = ["%s (%s)" % (t, p) for t, p in TOOLS.items() if shutil.which(t) is None]
        assert not missing, "missing: " + ", ".join(missing) + "; run scripts/deps.sh --test"
        shutil.rmtree(STAGE, ignore_errors=True)
        env = dict(os.environ, DESTDIR=STAGE)
        r = subprocess.run(["cmake", "--install", BUILD, "--prefix", PREFIX], env=env,
                           capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, r.stdout + r.stderr
        cls.root = STAGE + PREFIX
        cls.bindir = os.path.join(cls.root, "bin")
        cls.programs = sorted(os.listdir(cls.bindir))
        # Somewhere with no relation to the source or build trees.
        cls.away = tempfile.mkdtemp(prefix="artss-install-")
        for tree in (SOURCE, BUILD):
            assert not os.path.realpath(cls.away).startswith(os.path.realpath(tree) + "/")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.away, ignore_errors=True)

    def prog(self, name):
        return os.path.join(self.bindir, name)

    def test_layout(self):
        self.assertIn("artss", self.programs)
        share = os.path.join(self.root, "share", "artss")
        for sub in ("data/scenarios/default.yaml", "data/spacecraft/artss-geo/tm.yaml",
                    "data/xtce/xtce-1.2.xsd", "data/xtce/xml.xsd", "data/xtce/catalog.xml",
                    "web/index.html", "web/app.js", "web/LICENSES.txt"):
            self.assertTrue(os.path.isfile(os.path.join(share, sub)), sub)
        # Whole directories: everything under data/ (and procedures/, when the sources have
        # it) is there, file for file.
        def files(top):
            return sorted(os.path.relpath(p, top) for p in glob.glob(top + "/**/*", recursive=True)
                          if os.path.isfile(p))
        self.assertEqual(files(SOURCE + "/data"), files(share + "/data"))
        if os.path.isdir(SOURCE + "/procedures"):
            self.assertEqual(files(SOURCE + "/procedures"), files(share + "/procedures"))
        doc = os.path.join(self.root, "share", "doc", "artss")
        for f in ("README.md", "LICENSE", "NOTICE", "copyright", "cli.md", "install.md",
                  "service.md", "xtce-validation.md"):
            self.assertTrue(os.path.isfile(os.path.join(doc, f)), f)
        self.assertTrue(os.path.isfile(os.path.join(self.root, "lib/sysusers.d/artss.conf")))

    def test_check_run_export_from_elsewhere(self):
        r = run([self.prog("artss"), "--check"], self.away)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("configuration ok: scenario default, spacecraft artss-geo", r.stdout)

        proc = os.path.join(self.away, "noop.evt")
        with open(proc, "w") as f:
            f.write("# Two no-op telecommands and the verification counter.\n"
                    "+1 tc TC_NOOP\n"
                    "wait until TC.ACC_COUNT >= 1 timeout 5\n"
                    "+1 tc TC_NOOP\n"
                    "expect TC.ACC_COUNT == 2 within 5\n")
        r = run([self.prog("artss"), "run", "--events", "noop.evt", "--junit", "noop.xml"],
                self.away)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("2 checks, 2 passed, 0 failed", r.stdout)
        self.assertTrue(os.path.isfile(os.path.join(self.away, "noop.xml")))

        r = run([self.prog("artss"), "export", "xtce", "-o", "geo.xml"], self.away)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        # The documented offline validation (docs/xtce-validation.md), with the installed schema.
        xtce = os.path.join(self.root, "share", "artss", "data", "xtce")
        env = dict(clean_env(), XML_CATALOG_FILES=os.path.join(xtce, "catalog.xml"))
        v = subprocess.run(["xmllint", "--nonet", "--noout", "--schema",
                            os.path.join(xtce, "xtce-1.2.xsd"), "geo.xml"], cwd=self.away,
                           env=env, capture_output=True, text=True, timeout=60)
        self.assertEqual(v.returncode, 0, v.stderr)
        self.assertIn("geo.xml validates", v.stderr)

    def test_tools_find_their_data(self):
        r = run([self.prog("artss-tcsend"), "--hex", "TC_NOOP"], self.away)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(r.stdout, r"^[0-9A-F]+\n$")
        r = run([self.prog("artss-tmdump"), "--list"], self.away)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("TC_ACC_COUNT", r.stdout)

    def test_moved_tree_still_finds_its_data(self):
        moved = os.path.join(self.away, "elsewhere")
        shutil.copytree(self.root, moved, symlinks=True)
        r = run([os.path.join(moved, "bin", "artss"), "--help"], self.away)
        self.assertIn(os.path.join(moved, "share", "artss", "data"), r.stdout)
        self.assertIn(os.path.join(moved, "share", "artss", "web"), r.stdout)
        r = run([os.path.join(moved, "bin", "artss"), "--check"], self.away)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        # And with nothing beside it, the refusal says where it looked and what to give.
        lone = os.path.join(self.away, "lone")
        os.makedirs(lone)
        shutil.copy(os.path.join(moved, "bin", "artss"), lone)
        r = run([os.path.join(lone, "artss"), "--check"], self.away)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertIn("no data directory beside the program", r.stderr)
        self.assertIn("--data-dir DIR", r.stderr)

    def test_build_tree_finds_its_data(self):
        r = run([os.path.join(BUILD, "artss"), "--check"], self.away)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)

    @unittest.skipIf(SANITIZED, "sanitizer runtimes embed source locations; this build is "
                     "never installed (the optimised build runs this check)")
    def test_no_source_path_in_programs(self):
        """Only debug information may name the source tree; the code and its data may not."""
        for p in self.programs:
            stripped = os.path.join(self.away, p + ".stripped")
            subprocess.run(["objcopy", "--strip-debug", self.prog(p), stripped], check=True)
            with open(stripped, "rb") as f:
                blob = f.read()
            for tree in {SOURCE, os.path.realpath(SOURCE), BUILD, os.path.realpath(BUILD)}:
                self.assertNotIn(tree.encode(), blob, "%s names %s" % (p, tree))

    def helps(self, prog):
        """--help of PROG and of each subcommand its help lists: [(argv, text)]."""
        r = run([self.prog(prog), "--help"], self.away)
        out = [([prog], r.stdout)]
        if "\nSubcommands:\n" in r.stdout:
            for line in r.stdout.split("\nSubcommands:\n", 1)[1].splitlines():
                words = line.split()
                if len(words) >= 2 and words[0] == prog:
                    sub = run([self.prog(prog), words[1], "--help"], self.away)
                    out.append(([prog, words[1]], sub.stdout))
        return out

    def test_cli_conventions(self):
        """docs/cli.md: --help and --version answer on stdout with 0; a bad option is refused
        on stderr with 2, for every program and every subcommand."""
        for prog in self.programs:
            with self.subTest(prog=prog):
                v = run([self.prog(prog), "--version"], self.away)
                self.assertEqual((v.returncode, v.stdout, v.stderr),
                                 (0, "%s %s\n" % (prog, VERSION), ""))
                for argv, _ in self.helps(prog):
                    h = run([self.prog(argv[0])] + argv[1:] + ["--help"], self.away)
                    self.assertEqual(h.returncode, 0, argv)
                    self.assertTrue(h.stdout.startswith("usage: "), argv)
                    self.assertEqual(h.stderr, "", argv)
                    bad = run([self.prog(argv[0])] + argv[1:] + ["--no-such-option"], self.away)
                    self.assertEqual(bad.returncode, 2, (argv, bad.stdout, bad.stderr))
                    self.assertEqual(bad.stdout, "", argv)
                    self.assertIn("--no-such-option", bad.stderr, argv)

    def man_text(self, prog):
        path = os.path.join(self.root, "share", "man", "man1", prog + ".1.gz")
        self.assertTrue(os.path.isfile(path), "no man page for %s" % prog)
        with gzip.open(path, "rt") as f:
            roff = f.read()
        r = subprocess.run(["groff", "-man", "-Tutf8", "-P-cbou", "-rLL=200n"], input=roff,
                           capture_output=True, text=True, timeout=60, env=clean_env())
        self.assertEqual(r.returncode, 0, r.stderr)
        return r.stdout

    def test_man_pages_cover_help(self):
        """Every option and variable a --help prints is in the man page, and every option the
        man page defines is one a --help prints: the two cannot drift apart."""
        pages = {os.path.basename(p)[:-len(".1.gz")]
                 for p in glob.glob(os.path.join(self.root, "share/man/man1/*.1.gz"))}
        self.assertEqual(pages, set(self.programs), "a man page per installed program")
        for prog in self.programs:
            with self.subTest(prog=prog):
                man = self.man_text(prog)
                for head in ("NAME", "SYNOPSIS", "OPTIONS", "EXIT STATUS"):
                    self.assertRegex(man, r"(?m)^%s$" % head, "%s.1 lacks %s" % (prog, head))
                helped = set()
                for argv, text in self.helps(prog):
                    self.assertTrue(text, argv)
                    helped |= options(text)
                    for name in options(text) | set(ENV.findall(text)):
                        found = re.search(r"(?<![\w-])%s(?![\w-])" % re.escape(name), man)
                        self.assertTrue(found, "%s is in `%s --help` but not in %s.1"
                                        % (name, " ".join(argv), prog))
                # Definition terms sit at the first indent; those naming options must be real.
                for line in man.splitlines():
                    if re.match(r"^ {7}-", line):
                        for name in options(line):
                            self.assertIn(name, helped, "%s.1 defines %s, which no --help of "
                                          "%s prints" % (prog, name, prog))

    def test_systemd_unit(self):
        unit = os.path.join(self.root, "lib", "systemd", "system", "artss@.service")
        with open(unit) as f:
            text = f.read()
        self.assertIn("ExecStart=%s/bin/artss --scenario ${ARTSS_SCENARIO}" % PREFIX, text)
        # The staged copy runs the staged program; otherwise the unit is verified as installed.
        d = os.path.join(self.away, "units")
        os.makedirs(d, exist_ok=True)
        with open(os.path.join(d, "artss@.service"), "w") as f:
            f.write(text.replace("ExecStart=%s/bin/artss" % PREFIX,
                                 "ExecStart=" + self.prog("artss")))
        r = subprocess.run(["systemd-analyze", "verify", "--man=no",
                            os.path.join(d, "artss@default.service")], capture_output=True,
                           text=True, timeout=120, env=clean_env())
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertEqual(r.stderr.strip(), "")
        # The hardening, as systemd scores it: exposure 2.0 at most (docs/service.md says 1.6).
        r = subprocess.run(["systemd-analyze", "security", "--offline=yes", "--threshold=20",
                            os.path.join(d, "artss@default.service")], capture_output=True,
                           text=True, timeout=120, env=clean_env())
        self.assertEqual(r.returncode, 0, r.stdout[-2000:] + r.stderr)
        self.assertRegex(r.stdout, r"Overall exposure level for artss@default.service: 1\.\d")


if __name__ == "__main__":
    unittest.main()
