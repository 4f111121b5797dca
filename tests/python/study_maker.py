"""What the Python tests share: the real `pairlab` program and small real studies made with it."""
import csv
import os
import pathlib
import subprocess
import tempfile

import numpy as np

PAIRLAB = os.path.join(os.environ["PAIRLAB_BUILD_DIR"], "app", "cli", "pairlab")


def run(*args, check=True):
    """Runs `pairlab ARGS`; returns the finished process (stdout and stderr as text)."""
    done = subprocess.run([PAIRLAB, *map(str, args)], capture_output=True, text=True, timeout=240)
    if check and done.returncode != 0:
        raise AssertionError(f"pairlab {' '.join(map(str, args))} failed: {done.stderr}")
    return done


def cli_error(*args, code=1):
    """The one-line error `pairlab ARGS` exits `code` with (docs/cli.md), without its "pairlab: "
    and, for a failed disk, server or device (3, 4, 5), without the advice the command adds in
    parentheses: the message is the library's, the advice the terminal's."""
    done = run(*args, check=False)
    assert done.returncode == code, done
    line = done.stderr.strip().splitlines()[-1]
    assert line.startswith("pairlab: "), line
    line = line[len("pairlab: "):]
    if code in (3, 4, 5):
        advice = line.rindex(" (the ")
        assert line.endswith(")") and " failed: " in line[advice:], line
        line = line[:advice]
    return line


class Folder:
    """A temporary folder of the test's own (never a fixed /tmp path)."""

    def __init__(self):
        self._folder = tempfile.TemporaryDirectory(prefix="pairlab-python-")
        self.path = pathlib.Path(self._folder.name)

    def __truediv__(self, name):
        return self.path / name

    def close(self):
        self._folder.cleanup()


def simulated_study(folder, takes=8):
    """A study of simulated takes (with the simulator's ground truth), split 3:1."""
    study = folder / "study.pairlab"
    run("simulate", study, "--takes", takes, "--direct")
    run("split", study, "--name", "main")
    return study


def trained_model(study):
    """Trains a tiny model on the split `main`; returns the model's id."""
    out = run("train", study, "--split", "main", "--labels", "simulator", "--epochs", 1,
              "--hidden", 8).stdout
    return int(out.split(", model ")[1].split()[0])


def csv_frames(folder):
    """frames.csv of a CSV export as {(take, person): (positions [F, J, 3], states [F, J])}, in
    the export's joint order (its *_x columns), NaN where a joint has no position."""
    with open(os.path.join(folder, "frames.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    joints = [c[:-2] for c in rows[0].keys() if c.endswith("_x")]
    out = {}
    for row in rows:
        key = (row["take"], row["person"])
        position = [[float(row[f"{j}_{c}"]) if row[f"{j}_{c}"] else np.nan for c in "xyz"]
                    for j in joints]
        state = [int(row[f"{j}_state"]) if row[f"{j}_state"] else 0 for j in joints]
        out.setdefault(key, ([], [], []))
        out[key][0].append(int(row["frame"]))
        out[key][1].append(position)
        out[key][2].append(state)
    return joints, {k: (np.array(i), np.array(p, dtype=np.float32), np.array(s, dtype=np.uint8))
                    for k, (i, p, s) in out.items()}
