#!/usr/bin/env bash
# make deb: the Debian packages (pairlab, pairlab-studio, pairlab-virtual-kinect,
# python3-pairlab) from the working copy, built by dpkg-buildpackage in a copy of it under
# build-packages/ (dpkg-buildpackage writes beside the source folder, so never into the folder
# that holds the clone), then checked by lintian. The .deb files end in build-packages/.
set -euo pipefail
cd "$(dirname "$0")/.."
out=build-packages
version=$(dpkg-parsechangelog -S Version)
source="$out/source/pairlab-$version"
rm -rf "$out/source" "$out"/*.deb "$out"/*.changes "$out"/*.buildinfo
mkdir -p "$source"
# What git has and what is new but not ignored: the working copy as it is, without build trees.
git ls-files -z --cached --others --exclude-standard |
  (while IFS= read -r -d '' f; do [[ -e $f ]] && printf '%s\0' "$f"; done) |
  tar --null -T - -cf - | tar -xf - -C "$source"
# The copy has no .git: the commit it was made from goes beside it for `pairlab --version`
# (schema/version.cmake).
commit=$(git rev-parse --short=12 HEAD)
git diff --quiet HEAD -- || commit="$commit-dirty"
echo "$commit" >"$source/.pairlab-commit"
(cd "$source" && dpkg-buildpackage -b -us -uc -j"${JOBS:-2}")
mv "$out"/source/*.deb "$out"/source/*.changes "$out"/source/*.buildinfo "$out"/
echo "make deb: $(ls "$out"/*.deb | wc -l) packages in $out/"
# Every tag lintian still gives is explained in debian/pairlab.lintian-overrides and friends.
lintian --fail-on error,warning --info "$out"/*.changes
