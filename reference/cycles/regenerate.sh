#!/bin/sh
# Rebuilds the Cycles reference suite: the glTF scenes, sky.hdr and scenes.json
# (make_scenes.py), then each scene's Cycles reference refs/NAME.exr with its
# render time in refs/times.json (render_cycles.py). Needs Blender 3.4 on PATH.
#   reference/cycles/regenerate.sh [--no-scenes] [NAME...]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
BLENDER=${BLENDER:-blender}
make=1
if [ "${1:-}" = "--no-scenes" ]; then make=0; shift; fi
names="$*"
[ -n "$names" ] || names="area cornell glass spheres textured"
if [ $make = 1 ]; then
  "$BLENDER" -b --factory-startup --python "$here/make_scenes.py" -- "$here" $* \
    > "${TMPDIR:-/tmp}/cycles_make_scenes.log" 2>&1 ||
    { tail -30 "${TMPDIR:-/tmp}/cycles_make_scenes.log"; exit 1; }
  grep '^wrote' "${TMPDIR:-/tmp}/cycles_make_scenes.log"
fi
mkdir -p "$here/refs"
for n in $names; do
  log="${TMPDIR:-/tmp}/cycles_render_$n.log"
  "$BLENDER" -b --factory-startup --python "$here/render_cycles.py" -- \
    "$here/scenes/$n.glb" "$here/refs/$n.exr" --times "$here/refs/times.json" > "$log" 2>&1 ||
    { tail -30 "$log"; exit 1; }
  grep '^render_cycles.py:' "$log"
done
