"""A take whose bones keep their length, for checking the BVH export with Blender
(tools/blender_check.py): docs/formats.md promises BVH joints within 1 cm of the recorded ones
only when bone lengths are constant, which recorded (or simulated, noisy) takes are not.

    /usr/bin/python3 tools/rigid_take.py EXPORT.h5 TAKE OUT_FOLDER [--frames 90]

Reads the layout (joints, parents) and A's first frame of TAKE from a PairLab HDF5 export
(`pairlab export STUDY DIR --format hdf5`), and writes a PairLab CSV folder (takes.csv,
frames.csv) with one take "rigid": every bone of that first pose turned by a smooth rotation
per frame, lengths unchanged; B is A moved 1 m along -x. Import it with
`pairlab import NEW.pairlab OUT_FOLDER`.
"""

import argparse
import csv
import math
import os

import h5py
import numpy as np


def rotation(axis, angle):
    axis = np.asarray(axis, dtype=float)
    axis /= np.linalg.norm(axis)
    x, y, z = axis
    c, s = math.cos(angle), math.sin(angle)
    k = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return np.eye(3) * c + s * k + (1 - c) * np.outer(axis, axis)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("h5")
    parser.add_argument("take")
    parser.add_argument("out")
    parser.add_argument("--frames", type=int, default=90)
    args = parser.parse_args()

    with h5py.File(args.h5, "r") as f:
        take = f["takes"][args.take]
        joints = list(take.attrs["joints"])
        parents = [int(p) for p in take.attrs["parents"]]
        rest = take["a"][0].astype(float)  # [joints, 3]
    if np.isnan(rest).any():
        raise SystemExit(f"{args.take}: A is not fully tracked in frame 0")
    n = len(joints)
    order = []  # every joint after its parent
    while len(order) < n:
        for j in range(n):
            if j not in order and (parents[j] < 0 or parents[j] in order):
                order.append(j)
    rng = np.random.default_rng(7)
    axes = rng.normal(size=(n, 3))
    phases = rng.uniform(0, 2 * math.pi, size=n)

    poses = []
    for frame in range(args.frames):
        t = frame / 30.0
        world = [None] * n  # accumulated rotation per joint
        pos = np.zeros((n, 3))
        for j in order:
            p = parents[j]
            local = rotation(axes[j], 0.35 * math.sin(2 * math.pi * 0.5 * t + phases[j]))
            if p < 0:
                world[j] = local
                pos[j] = rest[j] + np.array([0.2 * math.sin(t), 0.0, 0.1 * t])
                continue
            world[j] = world[p] @ local
            pos[j] = pos[p] + world[p] @ (rest[j] - rest[p])
        poses.append(pos)

    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "takes.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["take", "participant_a", "participant_b", "fps", "layout", "source"])
        w.writerow(["rigid", "P01", "P02", "30", "kinect_v2", "import: tools/rigid_take.py"])
    with open(os.path.join(args.out, "frames.csv"), "w", newline="") as f:
        w = csv.writer(f)
        header = ["take", "frame", "time_s", "person"]
        for j in joints:
            header += [j + "_x", j + "_y", j + "_z", j + "_state"]
        w.writerow(header)
        for frame, pos in enumerate(poses):
            for person, shift in (("A", 0.0), ("B", -1.0)):
                row = ["rigid", frame, repr(frame / 30.0), person]
                for j in range(n):
                    row += [repr(float(np.float32(pos[j, 0] + shift))),
                            repr(float(np.float32(pos[j, 1]))),
                            repr(float(np.float32(pos[j, 2]))), 2]
                w.writerow(row)
    print(f"wrote take 'rigid' ({args.frames} frames, {n} joints) to {args.out}")


if __name__ == "__main__":
    main()
