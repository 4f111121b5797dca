"""The training set of a split in Python is the one `pairlab train` learns from: the same takes,
the same takes left out for the same reasons, the frames cleaned and trimmed the same way."""
import unittest

import numpy as np

import pairlab
import study_maker as sm


class TrainingSetTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = sm.Folder()
        cls.study_path = sm.simulated_study(cls.folder, takes=8)
        study = pairlab.open(cls.study_path)
        split = study.split("main")
        cls.cleaned, cls.rejected = (study.take(t) for t in split.train[:2])
        contact = study.annotation(cls.cleaned.key, "simulator").contact_frame
        cls.trim = (5, contact + 10)
        sm.run("clean", cls.study_path, cls.cleaned.key, "swap", "--annotator", "ida")
        sm.run("clean", cls.study_path, cls.cleaned.key, "trim", f"{cls.trim[0]}:{cls.trim[1]}",
               "--annotator", "ida")
        sm.run("annotate", "set", cls.study_path, cls.rejected.key, "--annotator", "ida",
               "--reject")
        trained = sm.run("train", cls.study_path, "--split", "main", "--labels", "simulator",
                         "--epochs", 1, "--hidden", 8)
        cls.train_stderr = trained.stderr
        cls.run_id = int(trained.stdout.split("run ")[1].split()[0])

    @classmethod
    def tearDownClass(cls):
        cls.folder.close()

    def test_TheTrainingSetLeavesOutWhatTrainLeavesOut(self):
        study = pairlab.open(self.study_path)
        sets = study.training_set("main", labels="simulator")
        self.assertEqual(sets.train.labels, "simulator")
        printed = [line.strip() for line in self.train_stderr.splitlines()
                   if line.startswith("  take ")]
        shown = [f"take {s.key}: {s.reason}" for s in sets.train.skipped + sets.test.skipped]
        self.assertEqual(shown, printed)
        self.assertEqual([s.key for s in sets.train.skipped], [self.rejected.key])
        split = study.split("main")
        self.assertEqual([t.take.id for t in sets.train.takes],
                         [t for t in split.train if t != self.rejected.id])

    def test_TheTestTakesAreTheOnesTrainMeasured(self):
        study = pairlab.open(self.study_path)
        sets = study.training_set("main", labels="simulator")
        measured = sorted({m.take for m in study.metrics(self.run_id) if m.take is not None})
        self.assertEqual(sorted(t.take.id for t in sets.test.takes), measured)

    def test_TheFramesAreCleanedAndTrimmedAsTrainSeesThem(self):
        study = pairlab.open(self.study_path)
        sets = study.training_set("main", labels="simulator")
        cleaned = next(t for t in sets.train.takes if t.take.id == self.cleaned.id)
        raw = study.frames(self.cleaned.id)
        first, last = self.trim
        frames = cleaned.frames
        np.testing.assert_array_equal(frames.index, np.arange(last - first + 1))
        # The recipe swapped the persons: training's A is the recorded B.
        np.testing.assert_array_equal(frames.a_state, raw.b_state[first:last + 1])
        np.testing.assert_array_equal(frames.a, raw.b[first:last + 1])
        np.testing.assert_array_equal(frames.b, raw.a[first:last + 1])
        contact = study.annotation(self.cleaned.key, "simulator").contact_frame
        self.assertEqual(cleaned.annotation.contact_frame, contact - first)

    def test_AnUnknownSplitOrLabelPolicyRaisesTrainsMessage(self):
        study = pairlab.open(self.study_path)
        message = sm.cli_error("train", self.study_path, "--split", "nosuch")
        with self.assertRaises(pairlab.InputError) as raised:
            study.training_set("nosuch")
        self.assertEqual(str(raised.exception), message)
        message = sm.cli_error("train", self.study_path, "--split", "main", "--labels", "nobody")
        with self.assertRaises(pairlab.InputError) as raised:
            study.training_set("main", labels="nobody")
        self.assertEqual(str(raised.exception), message)


if __name__ == "__main__":
    unittest.main()
