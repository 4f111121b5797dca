"""A study on a PostgreSQL server reads in Python as its file does (a private cluster of
scripts/pg-cluster.sh, the one the CLI's server tests use)."""
import os
import subprocess
import unittest

import numpy as np

import pairlab
import study_maker as sm

CLUSTER = os.path.join(os.environ["PAIRLAB_SOURCE_DIR"], "scripts", "pg-cluster.sh")


class ServerTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = sm.Folder()
        cls.cluster = cls.folder / "cluster"
        cls.uri = subprocess.run([CLUSTER, "start", str(cls.cluster)], capture_output=True,
                                 text=True, check=True, timeout=240).stdout.strip()
        env = dict(line.split("=", 1) for line in (cls.cluster / "env").read_text().splitlines())
        os.environ["PGPASSFILE"] = env["PGPASSFILE"]  # libpq reads the password from there
        cls.file = sm.simulated_study(cls.folder, takes=4)
        sm.run("copy", cls.file, cls.uri)

    @classmethod
    def tearDownClass(cls):
        subprocess.run([CLUSTER, "stop", str(cls.cluster)], check=False, timeout=240)
        cls.folder.close()

    def test_AServerStudyReadsAsItsFile(self):
        on_file, on_server = pairlab.open(self.file), pairlab.open(self.uri)
        self.assertEqual(on_server.location, self.uri)
        self.assertEqual([p.code for p in on_server.participants()],
                         [p.code for p in on_file.participants()])
        self.assertEqual([t.key for t in on_server.takes()], [t.key for t in on_file.takes()])
        for take in on_file.takes():
            a, b = on_file.frames(take.key), on_server.frames(take.key)
            np.testing.assert_array_equal(a.a, b.a)
            np.testing.assert_array_equal(a.b_state, b.b_state)
        sets_file = on_file.training_set("main", labels="simulator")
        sets_server = on_server.training_set("main", labels="simulator")
        self.assertEqual([t.take.key for t in sets_server.train.takes],
                         [t.take.key for t in sets_file.train.takes])

    def test_AServerThatIsNotThereRaisesTheCliMessage(self):
        gone = "postgresql://nobody@127.0.0.1:1/nothing"
        message = sm.cli_error("info", gone, code=4)  # the server failed
        with self.assertRaises(pairlab.StudyError) as raised:
            pairlab.open(gone)
        self.assertEqual(str(raised.exception), message)


if __name__ == "__main__":
    unittest.main()
