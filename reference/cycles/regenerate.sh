#!/bin/sh
# Rebuilds the Cycles reference suite: the glTF scenes, sky.hdr and scenes.json
# (make_scenes.py), then each scene's Cycles references (render_cycles.py):
# refs/NAME.exr with the glTF BRDF built from Cycles nodes (--brdf gltf, the
# suite's reference) and refs/principled/NAME.exr with the importer's
# Principled BSDF (--brdf principled), their render times in refs/times.json
# and refs/principled/times.json. One render at a time. Needs Blender 3.4.
#   reference/cycles/regenerate.sh [--no-scenes] [--brdf gltf|principled] [NAME...]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
BLENDER=${BLENDER:-blender}
make=1
brdfs="gltf principled"
if [ "${1:-}" = "--no-scenes" ]; then make=0; shift; fi
if [ "${1:-}" = "--brdf" ]; then brdfs=$2; shift 2; fi
names="$*"
[ -n "$names" ] || names="area cornell glass spheres textured"
if [ $make = 1 ]; then
  "$BLENDER" -b --factory-startup --python "$here/make_scenes.py" -- "$here" $* \
    > "${TMPDIR:-/tmp}/cycles_make_scenes.log" 2>&1 ||
    { tail -30 "${TMPDIR:-/tmp}/cycles_make_scenes.log"; exit 1; }
  grep '^wrote' "${TMPDIR:-/tmp}/cycles_make_scenes.log"
fi
for b in $brdfs; do
  case $b in
    gltf) dir="$here/refs" ;;
    principled) dir="$here/refs/principled" ;;
    *) echo "regenerate.sh: --brdf must be gltf or principled" >&2; exit 2 ;;
  esac
  mkdir -p "$dir"
  for n in $names; do
    log="${TMPDIR:-/tmp}/cycles_render_${b}_$n.log"
    "$BLENDER" -b --factory-startup --python "$here/render_cycles.py" -- \
      "$here/scenes/$n.glb" "$dir/$n.exr" --brdf "$b" --times "$dir/times.json" > "$log" 2>&1 ||
      { tail -30 "$log"; exit 1; }
    grep '^render_cycles.py:' "$log"
  done
done
