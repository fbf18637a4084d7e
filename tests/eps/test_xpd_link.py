"""The transponder serial link end to end with the real programs: artss-xpdsim on a
pseudo-terminal, artss --xpd-device on its path. Payload telemetry follows the emulator (its
tubes run at gain step 12, 25.06 W, where the model would give 50 W), payload telecommands reach
it, and a silent, garbled or vanished transponder is reported in telemetry and the log while the
simulation carries on with the model."""
import os
import subprocess
import time
import unittest

from eps_sys import Artss, BUILD, values

XPDSIM = os.environ.get("ARTSS_XPDSIM", os.path.join(BUILD, "artss-xpdsim"))
RF_STEP12_W = 50.0 * 10 ** (-0.3)  # 3 dB below the 50 W saturation
TIMEOUT_S = 1.5                    # spacecraft.yaml payload.link_timeout_s (wall clock)


def wait_for(client, name, want, timeout=5.0):
    deadline = time.time() + timeout
    while time.time() < deadline:
        v = values(client, name)[name]
        if v == want:
            return time.time()
        time.sleep(0.05)
    raise AssertionError("%s did not become %s in %.1f s (is %s)" % (name, want, timeout, v))


class TransponderLink(unittest.TestCase):
    def setUp(self):
        self.emu = subprocess.Popen([XPDSIM], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                    stderr=subprocess.PIPE, text=True)
        line = self.emu.stdout.readline()
        self.assertTrue(line.startswith("pty /dev/"), line)
        self.pty = line.split()[1]
        self.sim = Artss("--xpd-device", self.pty)
        self.c = self.sim.client()

    def tearDown(self):
        self.c.close()
        self.sim.stop()
        if self.emu.poll() is None:
            self.emu.kill()
        self.emu.wait()
        for f in (self.emu.stdin, self.emu.stdout, self.emu.stderr):
            f.close()

    def control(self, word):
        self.emu.stdin.write(word + "\n")
        self.emu.stdin.flush()
        self.assertEqual(self.emu.stdout.readline().strip(), "ok " + word)

    def log(self):
        return "\n".join(self.c.ok("log --last 100").lines)

    def test_follows_hardware_and_survives_loss(self):
        c = self.c
        self.assertIn("transponder    %s" % self.pty, "".join(self.sim.banner))
        wait_for(c, "PLD.LINK", 1.0)
        wait_for(c, "PLD.SOURCE", 1.0)
        time.sleep(0.5)
        v = values(c, "PLD.CH1.RF_POWER", "PLD.CH1.GAIN_STEP", "PLD.CH1.TEMP", "PLD.CH3.TWTA")
        self.assertAlmostEqual(v["PLD.CH1.RF_POWER"], RF_STEP12_W, delta=0.005)  # 2 decimals
        self.assertEqual(v["PLD.CH1.GAIN_STEP"], 12.0)
        self.assertGreater(v["PLD.CH1.TEMP"], 29.9)  # the bench unit's 30 degC baseplate
        self.assertEqual(v["PLD.CH3.TWTA"], 1.0)
        # Telecommands go to the hardware, and what it reports comes back.
        c.ok("tc PLD_TWTA_OFF 3")
        c.ok("tc PLD_GAIN %d" % (16 * 1 + 15))
        wait_for(c, "PLD.CH3.TWTA", 0.0)
        wait_for(c, "PLD.CH1.RF_POWER", 50.0)
        self.assertIn("payload telemetry now from the transponder hardware", self.log())

        # A silent transponder: lost after the timeout, logged, the model takes over from the
        # hardware's last configuration (channel 3 off, channel 1 at step 15) and time goes on.
        self.control("mute")
        t_mute = time.time()
        t_lost = wait_for(c, "PLD.LINK", 2.0, timeout=TIMEOUT_S + 2.0)
        self.assertGreater(t_lost - t_mute, TIMEOUT_S - 0.5)
        t0 = values(c, "SIM.TIME")["SIM.TIME"]
        v = values(c, "PLD.SOURCE", "PLD.CH3.TWTA", "PLD.CH1.RF_POWER")
        self.assertEqual(v["PLD.SOURCE"], 0.0)
        self.assertEqual(v["PLD.CH3.TWTA"], 0.0)
        self.assertEqual(v["PLD.CH1.RF_POWER"], 50.0)
        self.assertIn("transponder link lost: no reply within the timeout", self.log())
        time.sleep(0.3)
        self.assertGreater(values(c, "SIM.TIME")["SIM.TIME"], t0)
        self.control("unmute")
        wait_for(c, "PLD.LINK", 1.0)

        # Garbled replies (wrong checksums) are detected as a lost link too.
        self.control("garble")
        wait_for(c, "PLD.LINK", 2.0)
        self.assertIn("transponder link lost: garbled replies", self.log())
        self.control("clean")
        wait_for(c, "PLD.LINK", 1.0)

        # The transponder goes away altogether: lost, and artss keeps running.
        self.emu.stdin.write("quit\n")
        self.emu.stdin.flush()
        self.emu.wait(timeout=5)
        wait_for(c, "PLD.LINK", 2.0, timeout=TIMEOUT_S + 2.0)
        time.sleep(1.5)  # the link retries the device every second
        self.assertTrue(self.sim.alive())
        self.assertEqual(values(c, "PLD.SOURCE")["PLD.SOURCE"], 0.0)
        self.assertIn("transponder link lost: device hung up", self.log())
        self.assertIn("cannot open %s" % self.pty, self.log())
        self.assertEqual(values(c, "PLD.LINK")["PLD.LINK"], 2.0)


if __name__ == "__main__":
    unittest.main()
