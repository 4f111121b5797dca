"""A take's frames in Python are the study's: the same values the CSV export writes."""
import unittest

import numpy as np

import pairlab
import study_maker as sm


class FramesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = sm.Folder()
        cls.study_path = sm.simulated_study(cls.folder, takes=4)
        sm.run("export", cls.study_path, cls.folder / "csv")

    @classmethod
    def tearDownClass(cls):
        cls.folder.close()

    def test_FramesEqualTheCsvExportBitForBit(self):
        study = pairlab.open(self.study_path)
        joints, exported = sm.csv_frames(self.folder / "csv")
        takes = study.takes()
        self.assertEqual(len(takes), 4)
        for take in takes:
            frames = study.frames(take.key)
            self.assertEqual(frames.joints, joints)
            self.assertEqual(frames.a.shape, (take.frame_count, len(joints), 3))
            self.assertEqual(frames.a.dtype, np.float32)
            for person, positions, states in (("A", frames.a, frames.a_state),
                                              ("B", frames.b, frames.b_state)):
                index, csv_positions, csv_states = exported[(take.key, person)]
                np.testing.assert_array_equal(frames.index, index)
                np.testing.assert_array_equal(states, csv_states)
                known = states != 0
                self.assertTrue(known.any())
                np.testing.assert_array_equal(positions[known], csv_positions[known])
                self.assertTrue(np.isnan(positions[~known]).all())

    def test_ATakeIsFoundByKeyOrId(self):
        study = pairlab.open(self.study_path)
        take = study.takes()[1]
        np.testing.assert_array_equal(study.frames(take.id).a, study.frames(take.key).a)
        with self.assertRaisesRegex(pairlab.InputError, "no take 'nosuch' in "):
            study.frames("nosuch")

    def test_RecordsAreTheExportsParticipantsAndTakes(self):
        study = pairlab.open(self.study_path)
        with open(self.folder / "csv" / "takes.csv") as f:
            exported = [line.split(",")[:5] for line in f.read().splitlines()[1:]]
        codes = {p.id: p.code for p in study.participants()}
        shown = [[t.key, codes[t.participant_a], codes[t.participant_b], t.hands, t.height]
                 for t in study.takes()]
        self.assertEqual(shown, exported)
        annotation = study.annotation(study.takes()[0].key, "simulator")
        self.assertIsNotNone(annotation.contact_frame)
        self.assertEqual(study.annotations(study.takes()[0].id)[-1].version, annotation.version)


if __name__ == "__main__":
    unittest.main()
