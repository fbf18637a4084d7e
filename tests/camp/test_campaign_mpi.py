"""artss campaign under mpirun (Open MPI from Debian, 3 ranks: one hands out runs, two run
them): the same results as the local pool, run for run."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
from campaign_util import ARTSS, campaign, junit, values, write_campaign  # noqa: E402


class CampaignMpi(unittest.TestCase):
    def test_mpirun_matches_local(self):
        d = tempfile.mkdtemp(prefix="artss-camp-mpi-")
        try:
            c = write_campaign(d)
            local = campaign(c, "-j", "2", "-o", os.path.join(d, "local"))
            self.assertEqual(local.returncode, 1, local.stderr)
            mpi = subprocess.run([os.environ.get("ARTSS_MPIRUN", "mpirun"), "--allow-run-as-root",
                                  "--oversubscribe", "-np", "3", ARTSS, "campaign", c, "-o",
                                  os.path.join(d, "mpi")],
                                 capture_output=True, text=True, timeout=300)
            self.assertIn("over 2 MPI worker ranks", mpi.stderr)
            self.assertEqual(values(os.path.join(d, "local")), values(os.path.join(d, "mpi")))
            self.assertEqual(len(junit(os.path.join(d, "mpi")).findall("testsuite")), 12)
        finally:
            shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    unittest.main()
