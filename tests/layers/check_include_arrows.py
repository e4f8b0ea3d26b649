#!/usr/bin/env python3
"""Checks every project #include against the layer order of docs/DESIGN.md
("Layers are libraries"): a folder may include only itself and the layers it
is built on (transitively). A wrong arrow (core/geometry including
core/scene, say) fails this test even where the linker would not notice (a
header-only include). Prints each violation as file:line: and exits 1."""
import os
import re
import sys

# Each layer and the layers right below it (core/CMakeLists.txt's DEPS).
LAYERS = {
    "core/base": [],
    "core/math": ["core/base"],
    "core/desc": ["core/math"],
    "core/mesh": ["core/math"],
    "core/geometry": ["core/desc", "core/mesh"],
    "core/image": ["core/math"],
    "core/sampling": ["core/math"],
    "core/accel": ["core/geometry"],
    "core/bsdf": ["core/math"],
    "core/materials": ["core/desc", "core/image"],
    "core/lights": ["core/desc", "core/sampling", "core/bsdf"],
    "core/scene": ["core/accel", "core/materials", "core/lights"],
    "core/export": ["core/scene"],
    "core/render": ["core/scene", "core/sampling", "core/bsdf"],
    "importers/gltf": ["core/desc", "core/image"],
    "importers/pov": ["core/scene"],
    "importers": ["importers/pov", "importers/gltf"],
    "apps": ["core/render", "core/export", "importers"],
    "capi": ["core/render", "core/export", "importers"],
    "plugins/oiio": ["core/image"],
    "reference": ["apps"],
}


def closure(layer, seen=None):
    seen = set() if seen is None else seen
    for below in LAYERS[layer]:
        if below not in seen:
            seen.add(below)
            closure(below, seen)
    return seen


def layer_of(path):
    best = None
    for layer in LAYERS:
        if path == layer or path.startswith(layer + "/"):
            if best is None or len(layer) > len(best):
                best = layer
    return best


def main():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    include = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
    bad = checked = 0
    for top in ("core", "importers", "apps", "capi", "plugins", "reference"):
        for folder, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                if not name.endswith((".h", ".cpp", ".c")):
                    continue
                path = os.path.join(folder, name)
                rel = os.path.relpath(path, root)
                here = layer_of(os.path.dirname(rel))
                if here is None:
                    continue
                allowed = closure(here) | {here}
                with open(path, encoding="utf-8", errors="replace") as f:
                    for n, line in enumerate(f, 1):
                        m = include.match(line)
                        if not m or "/" not in m.group(1):
                            continue
                        target = layer_of(os.path.dirname(m.group(1)))
                        checked += 1
                        if target is not None and target not in allowed and not target.startswith(here + "/"):
                            print(f"{rel}:{n}: {here} includes {m.group(1)} ({target} is not below it)")
                            bad += 1
    print(f"{checked} includes checked, {bad} against the layer order")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
