"""Python reading a take while `pairlab record` writes it sees only committed frames: each read
is a whole prefix of the finished take, as long as a count the recorder acknowledged."""
import subprocess
import time
import unittest

import numpy as np

import pairlab
import study_maker as sm

DEADLINE_S = 120  # generous: sanitizer builds and a busy machine are slow


class ReadingWhileRecordingTest(unittest.TestCase):
    def setUp(self):
        self.folder = sm.Folder()
        self.study_path = self.folder / "study.pairlab"
        sm.run("simulate", self.study_path, "--takes", 1, "--direct")

    def tearDown(self):
        self.folder.close()

    def test_ReadingWhileARecorderWritesSeesOnlyCommittedFrames(self):
        study = pairlab.open(self.study_path)
        before = {t.id for t in study.takes()}
        # A pending cell of the plan; three seconds of the virtual Kinect in real time.
        recorder = subprocess.Popen([sm.PAIRLAB, "record", str(self.study_path), "--cell", "2",
                                     "--duration", "3"], stdout=subprocess.PIPE,
                                    stderr=subprocess.PIPE, text=True)
        seen = []
        deadline = time.monotonic() + DEADLINE_S
        while recorder.poll() is None and time.monotonic() < deadline:
            new = [t for t in study.takes() if t.id not in before]
            if new:
                frames = study.frames(new[0].id)
                seen.append((frames.index.copy(), frames.a.copy(), frames.b_state.copy()))
            time.sleep(0.05)
        out, err = recorder.communicate(timeout=DEADLINE_S)
        self.assertEqual(recorder.returncode, 0, err)
        acknowledged = {0} | {int(line.split()[1]) for line in out.splitlines()
                              if line.startswith("committed ")}
        take = next(t for t in study.takes() if t.id not in before)
        self.assertEqual(take.status, "complete")
        final = study.frames(take.id)
        self.assertEqual(len(final), max(acknowledged))
        partial = [s for s in seen if 0 < len(s[0]) < len(final)]
        self.assertTrue(partial, "no read fell while the take was being recorded")
        for index, a, b_state in seen:
            n = len(index)
            self.assertIn(n, acknowledged)
            np.testing.assert_array_equal(index, np.arange(n))
            np.testing.assert_array_equal(a, final.a[:n])
            np.testing.assert_array_equal(b_state, final.b_state[:n])


if __name__ == "__main__":
    unittest.main()
