#!/bin/sh
# Regenerates the Blender-exported reference scenes (blender_*.pov) in this
# directory with Blender 3.4's bundled render_povray exporter.
# Usage: reference/pov/blender/export.sh [SCENE...]   (needs `blender` on PATH)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
# Fixed environment so output does not depend on the user's setup.
export LC_ALL=C TZ=UTC PYTHONHASHSEED=0
blender -b --factory-startup --python-exit-code 1 \
    --python "$here/make_scenes.py" -- "$here" "$@"
