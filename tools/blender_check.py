"""Independent check of PairLab's BVH export: Blender's own BVH importer reads the file and
this script prints every joint's position per frame, as Blender computes it from the file's
hierarchy, offsets and rotations (not PairLab's code).

    blender -b --factory-startup --python tools/blender_check.py -- TAKE_A.bvh \
        [--frames 1,10,50] [--compare FRAMES_CSV --take KEY --person A]

Positions are printed in metres in the Kinect camera axes of the file (y up, z away from the
sensor): "frame joint x y z". With --compare, the PairLab CSV export of the same study
(`pairlab export STUDY FOLDER`, FOLDER/frames.csv) gives the positions PairLab recorded, and the
script prints, over every frame, how far Blender's joints are from them for the joints that are
tracked with every joint above them tracked (the joints docs/formats.md promises within 1 cm).
Exit code 0 unless the file cannot be read; 3 when --compare finds a joint beyond --tolerance-cm.
"""

import argparse
import csv
import math
import sys

import bpy
from mathutils import Matrix


def arguments():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser(prog="blender_check.py")
    parser.add_argument("bvh")
    parser.add_argument("--frames", default="", help="1-based frames to print (default: all)")
    parser.add_argument("--compare", help="frames.csv of a PairLab CSV export")
    parser.add_argument("--take", help="the take key in frames.csv")
    parser.add_argument("--person", choices=["A", "B"], default="A")
    parser.add_argument("--tolerance-cm", type=float, default=1.0)
    parser.add_argument("--quiet", action="store_true", help="with --compare: only the summary")
    return parser.parse_args(argv)


def work_around_debian_blender_bvh_reader():
    """Debian 12's Blender 3.4.1 runs Python 3.11, which removed open()'s "U" mode; its BVH
    importer still opens files with mode "rU" and fails ("invalid mode: 'rU'"). The importer
    module's own open() is replaced by one that drops the "U"; nothing else changes."""
    import builtins
    from io_anim_bvh import import_bvh as module

    def open_without_u(file, mode="r", *args, **kwargs):
        return builtins.open(file, mode.replace("U", ""), *args, **kwargs)

    module.open = open_without_u


def import_bvh(path):
    work_around_debian_blender_bvh_reader()
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj, do_unlink=True)
    # axis_forward Y, axis_up Z is Blender's own frame: no axis conversion, so the coordinates
    # stay the file's (camera axes); global_scale 0.01 turns the file's centimetres into metres.
    bpy.ops.import_anim.bvh(filepath=path, axis_forward="Y", axis_up="Z", global_scale=0.01,
                            rotate_mode="NATIVE", use_fps_scale=False, update_scene_fps=True,
                            update_scene_duration=True)
    armature = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
    return armature


def joint_positions(armature, frame):
    bpy.context.scene.frame_set(frame)
    world = armature.matrix_world
    return {bone.name: world @ bone.head for bone in armature.pose.bones}


def read_expected(path, take, person):
    """frame index (0-based) -> joint -> (x, y, z) or None when not tracked."""
    frames = {}
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        joints = [c[:-2] for c in reader.fieldnames if c.endswith("_x")]
        for row in reader:
            if row["take"] != take or row["person"] != person:
                continue
            pose = {}
            for j in joints:
                state = row.get(j + "_state", "")
                if state in ("", "0"):
                    pose[j] = None
                else:
                    pose[j] = tuple(float(row[j + s]) for s in ("_x", "_y", "_z"))
            frames[int(row["frame"])] = pose
    return frames


def main():
    args = arguments()
    armature = import_bvh(args.bvh)
    scene = bpy.context.scene
    # The action's range, not the scene's: the importer only ever lengthens the scene.
    first, last = (int(round(f)) for f in armature.animation_data.action.frame_range)
    bones = armature.pose.bones
    print(f"blender {bpy.app.version_string}: {args.bvh}: {len(bones)} joints, "
          f"frames {first}..{last}, {scene.render.fps} fps")
    wanted = [int(f) for f in args.frames.split(",") if f] or list(range(first, last + 1))

    if not args.compare:
        for frame in wanted:
            for name, p in joint_positions(armature, frame).items():
                print(f"{frame} {name} {p.x:.4f} {p.y:.4f} {p.z:.4f}")
        return 0

    if not args.take:
        print("blender_check.py: --compare needs --take", file=sys.stderr)
        return 2
    expected = read_expected(args.compare, args.take, args.person)
    parent = {b.name: (b.parent.name if b.parent else None) for b in bones}
    errors = []
    worst = (0.0, None, None)
    for frame in wanted:
        index = frame - first  # Blender's first frame is PairLab's frame 0
        pose = expected.get(index)
        if pose is None:
            continue
        got = joint_positions(armature, frame)
        for name, p in got.items():
            chain, ok = name, True
            while chain is not None:  # the joint and every joint above it tracked
                if pose.get(chain) is None:
                    ok = False
                    break
                chain = parent[chain]
            if not ok:
                continue
            e = math.dist((p.x, p.y, p.z), pose[name]) * 100.0
            errors.append(e)
            if e > worst[0]:
                worst = (e, frame, name)
            if not args.quiet:
                print(f"{frame} {name} {p.x:.4f} {p.y:.4f} {p.z:.4f} error_cm {e:.3f}")
    if not errors:
        print("compare: no tracked joint to compare (wrong --take or --person?)")
        return 2
    errors.sort()
    within = sum(e <= args.tolerance_cm for e in errors)
    print(f"compare: {len(errors)} joint positions, median {errors[len(errors) // 2]:.4f} cm, "
          f"max {worst[0]:.4f} cm (frame {worst[1]}, {worst[2]}), "
          f"{within} within {args.tolerance_cm:g} cm")
    return 0 if within == len(errors) else 3


if __name__ == "__main__":
    code = main()
    sys.stdout.flush()
    # Blender ignores a script's exit status unless the script exits itself.
    import os
    os._exit(code)
