"""ctest blender.animation: `-a` style rendering (bpy.ops.render.render(
animation=True)) of frames 1-2 with Lucent writes both frames, each a sane
image, and they differ where the scene moved (the ball is keyframed from one
side to the other), so each frame was synced from its own depsgraph.

  run.py test_animation.py -- --zip Z --lucent CLI --out DIR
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
    sc = scenes.build("light_point")
    ball = bpy.data.objects["Ball"]
    ball.location = (-1.5, 0.2, 0.7)
    ball.keyframe_insert("location", frame=1)
    ball.location = (1.5, -1.0, 0.7)
    ball.keyframe_insert("location", frame=2)
    sc.frame_start, sc.frame_end = 1, 2
    harness.common_render_settings(sc, 96, 72)
    harness.use_lucent(sc, 16, 'PATH')
    pattern = os.path.join(args.out, "anim_####")
    frames = [os.path.join(args.out, f"anim_{f:04d}.exr") for f in (1, 2)]
    for f in frames:
        if os.path.exists(f):
            os.remove(f)
    seconds = harness.render_to(pattern, animation=True)
    for f in frames:
        harness.check(os.path.isfile(f), f"frame {f} was not written")
        _, _, px = harness.read_exr(f)
        stats = harness.pixel_stats(px)
        harness.check(stats["finite"] and stats["lit_fraction"] > 0.9, f"{f}: {stats}")
    _, result = harness.lucent_diff(args.lucent, frames[1], frames[0], block=1)
    harness.figure("animation.seconds", f"{seconds:.2f} for 2 frames")
    harness.figure("animation.frame_difference", f"{result['relative_l1']:.4f} relative L1")
    harness.check(result["relative_l1"] > 0.05,
                  f"frames 1 and 2 are (nearly) the same ({result['relative_l1']:.4f}): "
                  "the moved ball is not in frame 2")
    harness.finish()


main()
