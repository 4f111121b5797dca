"""A study PairLab cannot read raises a Python exception with the words the CLI prints."""
import shutil
import struct
import unittest

import pairlab
import study_maker as sm

# The SQLite header's user_version (big-endian, offset 60): the study's schema version.
USER_VERSION_OFFSET = 60


class ErrorsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = sm.Folder()
        cls.study_path = sm.simulated_study(cls.folder, takes=4)
        cls.original = cls.study_path.read_bytes()

    @classmethod
    def tearDownClass(cls):
        cls.folder.close()

    def copy_with(self, name, change):
        path = self.folder / name
        data = bytearray(self.original)
        change(data)
        path.write_bytes(bytes(data))
        return path

    def assert_raises_cli_message(self, path, read=lambda study: None):
        message = sm.cli_error("info", path)
        before = path.read_bytes()
        with self.assertRaises(pairlab.StudyError) as raised:
            read(pairlab.open(path))
        self.assertEqual(str(raised.exception), message)
        self.assertEqual(path.read_bytes(), before)  # read-only: the file is left as it was

    def test_ANewerStudyRaisesTheCliMessage(self):
        path = self.copy_with("newer.pairlab",
                              lambda d: d.__setitem__(slice(USER_VERSION_OFFSET,
                                                            USER_VERSION_OFFSET + 4),
                                                      struct.pack(">I", 999)))
        self.assert_raises_cli_message(path)

    def test_ACutOffStudyRaisesTheCliMessage(self):
        path = self.copy_with("cut.pairlab", lambda d: d.__delitem__(slice(len(d) // 2, None)))
        self.assert_raises_cli_message(path)

    def test_ADamagedPageRaisesTheCliMessageWhenRead(self):
        page = 4096
        path = self.copy_with("damaged.pairlab",
                              lambda d: d.__setitem__(slice(3 * page, 4 * page), b"\xa5" * page))
        self.assert_raises_cli_message(path, read=lambda study: study.participants())

    def test_AFileThatIsNoStudyRaisesTheCliMessage(self):
        path = self.folder / "notes.pairlab"
        path.write_text("not a study\n" * 100)
        self.assert_raises_cli_message(path)

    def test_AMissingStudyRaisesAndCreatesNothing(self):
        path = self.folder / "missing.pairlab"
        with self.assertRaisesRegex(pairlab.StudyError, "no study file at '.*missing.pairlab'"):
            pairlab.open(path)
        self.assertFalse(path.exists())

    def test_EveryPairlabErrorIsAPairlabError(self):
        self.assertTrue(issubclass(pairlab.StudyError, pairlab.Error))
        self.assertTrue(issubclass(pairlab.ModelFileError, pairlab.Error))
        self.assertTrue(issubclass(pairlab.InputError, ValueError))
        shutil.copy(self.study_path, self.folder / "copy.pairlab")
        with self.assertRaises(pairlab.Error):
            pairlab.open(self.folder / "copy.pairlab").take(10_000)


if __name__ == "__main__":
    unittest.main()
