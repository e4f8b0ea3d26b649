"""Renders the Cycles references of the headless-Blender tests: each scene of
scenes.py built in bpy, rendered by Cycles on the CPU (Standard view, no
denoising, box pixel filter, fixed seed; harness.use_cycles) at 160x120 to
tests/blender/refs/NAME.exr (half-float RGB, ZIP).

Two references per scene:
  refs/NAME.exr            every Principled BSDF replaced by the glTF 2.0 BRDF
                           built from Cycles nodes (reference/cycles/
                           gltf_brdf_nodes.py): the model Lucent implements,
                           so the test's bar checks the addon's conversion of
                           geometry, camera, lights, units and textures;
  refs/principled/NAME.exr the Principled BSDF as it is (what a Blender user
                           sees); compared for the record only.
Render times go to refs/times.json.

  blender -b --factory-startup --python-exit-code 1 \
      --python tests/blender/make_cycles_refs.py -- [--only gltf|principled] [NAME...]
"""

import argparse
import json
import os
import sys
import time

import bpy

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "reference", "cycles"))
import gltf_brdf_nodes  # noqa: E402
import harness  # noqa: E402
import scenes  # noqa: E402

REFS = os.path.join(HERE, "refs")


def to_gltf_brdf():
    for mat in sorted(bpy.data.materials, key=lambda m: m.name):
        if mat.use_nodes and mat.node_tree is not None:
            what = gltf_brdf_nodes.replace_principled(mat, None)
            harness.log(f"material {mat.name}: {what or 'no Principled BSDF, left as is'}")


def render(name, kind):
    spec = scenes.SCENES[name]
    sc = scenes.build(name)
    harness.common_render_settings(sc, scenes.WIDTH, scenes.HEIGHT)
    # The Principled references are for the record (Lucent differs from them
    # by design), so a quarter of the samples does.
    spp = spec.cycles_spp if kind == "gltf" else max(spec.cycles_spp // 4, 32)
    harness.use_cycles(sc, spp)
    if kind == "gltf":
        to_gltf_brdf()
    folder = REFS if kind == "gltf" else os.path.join(REFS, "principled")
    os.makedirs(folder, exist_ok=True)
    out = os.path.join(folder, name + ".exr")
    seconds = harness.render_to(out)
    harness.check(os.path.isfile(out), f"Cycles wrote no {out}")
    harness.log(f"{name} ({kind}): {spp} spp, {seconds:.1f} s -> {out}")
    return {"spp": spp, "seconds": round(seconds, 2), "threads": 2,
            "blender": bpy.app.version_string, "width": scenes.WIDTH, "height": scenes.HEIGHT}


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    ap = argparse.ArgumentParser(prog="make_cycles_refs.py")
    ap.add_argument("--only", choices=("gltf", "principled"))
    ap.add_argument("names", nargs="*")
    args = ap.parse_args(argv)
    names = args.names or list(scenes.SCENES)
    kinds = [args.only] if args.only else ["gltf", "principled"]
    times_path = os.path.join(REFS, "times.json")
    times = {}
    if os.path.exists(times_path):
        with open(times_path) as f:
            times = json.load(f)
    t0 = time.time()
    for name in names:
        for kind in kinds:
            times.setdefault(kind, {})[name] = render(name, kind)
            with open(times_path, "w") as f:
                json.dump({k: dict(sorted(v.items())) for k, v in sorted(times.items())}, f,
                          indent=2)
                f.write("\n")
    harness.log(f"all done in {time.time() - t0:.0f} s")


main()
