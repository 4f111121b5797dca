"""A stored model's generator stepped from Python gives what `pairlab generate` stores."""
import unittest

import numpy as np

import pairlab
import study_maker as sm


class GeneratorTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = sm.Folder()
        cls.study_path = sm.simulated_study(cls.folder, takes=8)
        cls.model = sm.trained_model(cls.study_path)

    @classmethod
    def tearDownClass(cls):
        cls.folder.close()

    def generated_by_cli(self, take, y0):
        out = sm.run("generate", self.study_path, "--model", self.model, "--take", take,
                     "--y0", y0).stdout
        return out.split("generated take ")[1].split()[0]

    def check_steps_equal_generate(self, y0):
        study = pairlab.open(self.study_path)
        take = study.takes()[0]
        stored = study.frames(self.generated_by_cli(take.key, y0))
        frames = study.frames(take.key)
        gen = study.generator(self.model)
        self.assertEqual(gen.joints, frames.joints)
        gen.reset(frames.b[0], frames.b_state[0], y0=y0)
        for f in range(len(frames)):
            b = gen.step(frames.a[f], frames.a_state[f])
            np.testing.assert_array_equal(gen.state, stored.b_state[f])
            known = gen.state != 0
            np.testing.assert_array_equal(b[known], stored.b[f][known], err_msg=f"frame {f}")

    def test_StepEqualsPairlabGenerateExactly(self):
        self.check_steps_equal_generate("true")

    def test_StepFromTheMeanPoseEqualsPairlabGenerate(self):
        self.check_steps_equal_generate("mean")

    def test_AStepBeforeResetOrOfAWrongShapeIsRefused(self):
        study = pairlab.open(self.study_path)
        gen = study.generator(self.model)
        frames = study.frames(study.takes()[0].key)
        with self.assertRaisesRegex(ValueError, "reset"):
            gen.step(frames.a[0])
        gen.reset(frames.b[0])
        with self.assertRaisesRegex(ValueError, r"\[25, 3\]"):
            gen.step(frames.a[0][:3])

    def test_AModelThatIsNotStoredRaisesTheStudysMessage(self):
        study = pairlab.open(self.study_path)
        message = sm.cli_error("generate", self.study_path, "--model", 999, "--take",
                               study.takes()[0].key)
        with self.assertRaises(pairlab.Error) as raised:
            study.generator(999)
        self.assertEqual(str(raised.exception), message)


if __name__ == "__main__":
    unittest.main()
