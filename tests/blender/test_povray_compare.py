"""ctest blender.povray.NAME: scene NAME of scenes.POV_SCENES (diffuse
materials, one sun, built so both sides mean the same thing, see scenes.py)
exported by Blender 3.4's bundled render_povray addon and rendered by real
POV-Ray 3.7 (linear EXR, adaptive antialiasing), then rendered by the Lucent
addon with the Whitted integrator (scene.lucent.integrator = 'WHITTED') and
compared by `lucent diff` (relative L1 of 4x4 blocks) against the bar in
scenes.POV_SCENES. Skips (77) without povray.

  run.py test_povray_compare.py -- --zip Z --lucent CLI --out DIR --povray P NAME
"""

import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import addon_utils  # noqa: E402
import bpy  # noqa: E402
import harness  # noqa: E402 (puts reference/ on the path)
import bpy_scene_util  # noqa: E402
import scenes  # noqa: E402

POVRAY_SWITCHES = ["-D", "-V", "+FE", "+A0.05", "+AM2", "+R3", "-J", "+WT2"]


def export_pov(sc, path):
    addon_utils.enable("render_povray", default_set=True)
    from render_povray import render  # noqa: E402 (enabled just now)
    bpy_scene_util.plain_povray(sc)
    sc.world.pov.use_sky_blend = False
    sc.world.pov.horizon_color = (0.0, 0.0, 0.0)
    sc.world.pov.ambient_color = (0.0, 0.0, 0.0)
    # render_povray writes an empty texture{} for node materials; with
    # use_nodes off it exports material.diffuse_color and the pov finish,
    # which scenes.pov_material set to the Principled node's values. Lucent
    # renders the node materials (use_nodes back on).
    node_mats = [m for m in bpy.data.materials if m.use_nodes]
    for m in node_mats:
        m.use_nodes = False
    bpy.context.view_layer.update()
    try:
        render.write_pov(path, sc)
    finally:
        for m in node_mats:
            m.use_nodes = True
    harness.check(os.path.isfile(path), f"render_povray wrote no {path}")


def run_povray(povray, pov, out, width, height):
    cmd = [povray] + POVRAY_SWITCHES + [f"+W{width}", f"+H{height}",
                                        f"+I{os.path.basename(pov)}", f"+O{out}"]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=os.path.dirname(pov), capture_output=True, text=True)
    seconds = time.perf_counter() - t0
    if proc.returncode != 0 or not os.path.isfile(out):
        harness.fail(f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stderr[-2000:]}")
    return seconds


def main():
    def extra(ap):
        ap.add_argument("--povray", default="povray")
        ap.add_argument("scene", choices=sorted(scenes.POV_SCENES))
    args = harness.parse_args(extra)
    povray = shutil.which(args.povray)
    if povray is None:
        harness.skip(f"POV-Ray ({args.povray}) is not installed")
    name = args.scene
    build, bar = scenes.POV_SCENES[name]
    harness.install_addon(args.zip)
    engine = harness.engine_module()

    # render_povray first: it registers the material.pov properties the
    # builder sets.
    addon_utils.enable("render_povray", default_set=True)
    build()
    sc = bpy.context.scene
    harness.common_render_settings(sc, scenes.WIDTH, scenes.HEIGHT)
    pov = os.path.join(args.out, name + ".pov")
    export_pov(sc, pov)
    pov_exr = os.path.join(args.out, name + "_povray.exr")
    pov_seconds = run_povray(povray, pov, pov_exr, scenes.WIDTH, scenes.HEIGHT)

    harness.use_lucent(sc, 16, 'WHITTED')
    out = os.path.join(args.out, name + "_lucent.exr")
    seconds = harness.render_to(out)
    info = engine.last_render_info()
    harness.log(f"last_render_info: {info}")
    harness.check(info.get("status") == 'OK', f"status {info.get('status')}")
    harness.check("whitted" in str(info.get("integrator", "")).lower(),
                  f"integrator {info.get('integrator')!r}, not Whitted")
    _, _, px = harness.read_exr(out)
    stats = harness.pixel_stats(px)
    harness.check(stats["finite"] and max(stats["mean"]) > 0.02, f"Lucent's image: {stats}")

    heatmap = os.path.join(args.out, name + "_heatmap.png")
    harness.images(lucent=out, reference=pov_exr, heatmap=heatmap)
    passed, result = harness.lucent_diff(args.lucent, out, pov_exr, block=4,
                                         fail_relative=bar, heatmap=heatmap)
    rel = result["relative_l1"]
    harness.figure(f"povray.{name}.relative_l1", f"{rel:.4f} (bar {bar}, bias "
                   f"{result['bias']:+.4f})")
    harness.figure(f"povray.{name}.seconds", f"Lucent Whitted {seconds:.2f}, POV-Ray "
                   f"{pov_seconds:.2f}")
    harness.check(passed, f"relative L1 error {rel:.4f} against POV-Ray exceeds {bar} "
                  f"(bias {result['bias']:+.4f}; heatmap {heatmap})")
    harness.finish()


main()
