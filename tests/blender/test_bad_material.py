"""ctest blender.bad_material: errors in materials must give warnings, never
stop the render. The textured scene with (1) its checker image pointing at a
file that does not exist and (2) one more object whose material is a shader
Lucent does not support (Toon BSDF, no Principled). Checks: the render
finishes (status OK), last_render_info()['warnings'] names both materials,
and the pixels are sane (finite, not black; the missing texture falls back
to a plain colour, Blender's magenta or the Principled's base colour).

  run.py test_bad_material.py -- --zip Z --out DIR
"""

import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import bpy  # noqa: E402
import harness  # noqa: E402
import scenes  # noqa: E402


def main():
    args = harness.parse_args()
    harness.install_addon(args.zip)
    engine = harness.engine_module()
    sc = scenes.build("textured")
    img = next(i for i in bpy.data.images if i.filepath)
    img.filepath = "/nonexistent/missing_texture.png"
    img.reload()
    toon = bpy.data.materials.new("ToonOnly")
    toon.use_nodes = True
    nt = toon.node_tree
    nt.nodes.remove(nt.nodes["Principled BSDF"])
    shader = nt.nodes.new("ShaderNodeBsdfToon")
    nt.links.new(shader.outputs[0], nt.nodes["Material Output"].inputs["Surface"])
    scenes.add(bpy.ops.mesh.primitive_uv_sphere_add, "ToonBall", toon, loc=(0.2, -1.2, 0.4),
               radius=0.4, smooth=True)
    bpy.context.view_layer.update()

    harness.common_render_settings(sc, scenes.WIDTH, scenes.HEIGHT)
    harness.use_lucent(sc, 16, 'PATH')
    out = os.path.join(args.out, "bad_material.exr")
    try:
        seconds = harness.render_to(out)
    except RuntimeError as e:
        harness.fail(f"the render failed on a bad material instead of warning: {e}")
    info = engine.last_render_info()
    harness.log(f"last_render_info: {info}")
    harness.check(info.get("status") == 'OK', f"status {info.get('status')}")
    warnings = info.get("warnings", [])
    for w in warnings:
        harness.log(f"warning: {w}")
    harness.check(any("Checker" in w or "missing_texture" in w for w in warnings),
                  "no warning about the missing texture of material Checker")
    harness.check(any("ToonOnly" in w for w in warnings),
                  "no warning about the unsupported material ToonOnly")
    harness.check(len([w for w in warnings if "ToonOnly" in w]) == 1,
                  "ToonOnly should be warned about once")
    w, h, px = harness.read_exr(out)
    stats = harness.pixel_stats(px)
    harness.log(f"{seconds:.2f} s, {stats}")
    harness.check(stats["finite"], "NaN or Inf pixels")
    harness.check(stats["lit_fraction"] > 0.9 and max(stats["mean"]) > 0.05,
                  f"the render is black: {stats}")
    harness.figure("bad_material.warnings", " | ".join(warnings))
    harness.finish()


main()
