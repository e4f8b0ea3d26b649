#!/usr/bin/env bash
# Regenerates the suite's committed POV-Ray 3.7 reference images
# (reference/pov/povray/*.png) with the real povray: all scenes, or the named
# ones. With --blender it first re-exports the Blender scenes
# (reference/pov/blender/export.sh). See reference/pov/README.md.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
if [ "${1:-}" = "--blender" ]; then
  shift
  "${here}/blender/export.sh"
fi
exec python3 "${here}/suite.py" regenerate "$@"
