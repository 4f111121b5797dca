#!/usr/bin/env bash
# The independent BVH check end to end (docs/formats.md, "BVH"): a simulated take's first pose
# turned into a take with constant bone lengths (tools/rigid_take.py, through the HDF5 export),
# imported, exported as BVH, and read by Blender's own BVH importer (tools/blender_check.py),
# which compares every joint with the positions PairLab was given. Needs blender
# (PAIRLAB_WITH_BLENDER=1 scripts/install-deps.sh) and python3-h5py; not part of the unit suite.
#   tools/blender_check.sh [BUILD]      exit 0 when every joint is within 1 cm
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
pairlab=$build/app/cli/pairlab
work=$(mktemp -d /tmp/pairlab-blender-check.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$pairlab" init sim.pairlab >/dev/null
"$pairlab" participants add sim.pairlab --code P01 --height 1.72 --handedness R >/dev/null
"$pairlab" participants add sim.pairlab --code P02 --height 1.65 --handedness R >/dev/null
"$pairlab" plan sim.pairlab >/dev/null
"$pairlab" simulate sim.pairlab --takes 1 --direct --seed 3 >/dev/null
"$pairlab" export sim.pairlab h5 --format hdf5 >/dev/null
take=$(/usr/bin/python3 -c 'import h5py, sys; print(next(iter(h5py.File(sys.argv[1])["takes"])))' h5/pairlab.h5)
/usr/bin/python3 "$root/tools/rigid_take.py" h5/pairlab.h5 "$take" rigid
"$pairlab" import rigid.pairlab rigid
"$pairlab" export rigid.pairlab bvh --format bvh
status=0
for person in A B; do
  blender -b --factory-startup --python "$root/tools/blender_check.py" -- "bvh/rigid_$person.bvh" \
    --compare rigid/frames.csv --take rigid --person "$person" --quiet 2>&1 |
    grep -E '^(blender|compare)' || true
  code=${PIPESTATUS[0]}
  ((code == 0)) || status=$code
done
exit $status
