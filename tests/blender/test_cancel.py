"""ctest blender.cancel: cancels a Lucent render mid-way and renders again.

test_break() is never true under `blender -b`, so a threading.Timer calls
lucent.engine.cancel_active_renders() (the addon's hook for this) while a
render far too long to finish runs. Checks: the render operator returns, the
addon's last_render_info() says CANCELLED with cancel_latency_s (cancel
request to render() returning) under 100 ms, the wall time measured here from
the timer firing to the operator returning is printed (it adds Blender's own
work after render()), and a second render right after finishes with sane
pixels.

  run.py test_cancel.py -- --zip Z --out DIR
"""

import os
import sys
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import bpy  # noqa: E402
import harness  # noqa: E402
import scenes  # noqa: E402

LATENCY_BAR_S = 0.100
CANCEL_AFTER_S = 1.5


def main():
    args = harness.parse_args()
    harness.install_addon(args.zip)
    engine = harness.engine_module()
    sc = scenes.build("cornell")
    harness.common_render_settings(sc, 320, 240)
    harness.use_lucent(sc, 1000000, 'PATH')  # hours of work: it can only end by cancel

    fired = {}

    def cancel():
        fired["at"] = time.perf_counter()
        engine.cancel_active_renders()

    timer = threading.Timer(CANCEL_AFTER_S, cancel)
    t0 = time.perf_counter()
    timer.start()
    try:
        bpy.ops.render.render()
    except RuntimeError as e:
        harness.log(f"the cancelled render's operator raised: {e}")
    returned = time.perf_counter()
    timer.cancel()
    harness.check("at" in fired, f"the render returned after {returned - t0:.2f} s, "
                  "before the cancel timer fired")
    info = engine.last_render_info()
    harness.log(f"last_render_info after cancel: {info}")
    harness.check(info.get("status") == 'CANCELLED',
                  f"status after cancel is {info.get('status')!r}, not 'CANCELLED'")
    latency = info.get("cancel_latency_s")
    harness.check(latency is not None, "cancel_latency_s is None after a cancel")
    wall = returned - fired["at"]
    harness.figure("cancel.latency_s", f"{latency:.4f} (render() return; bar {LATENCY_BAR_S})")
    harness.figure("cancel.operator_wall_s", f"{wall:.4f} (timer fired to operator returned)")
    harness.check(0.0 <= latency < LATENCY_BAR_S,
                  f"cancel latency {latency:.4f} s is not under {LATENCY_BAR_S} s")

    # A second render right after works.
    harness.use_lucent(sc, 16, 'PATH')
    harness.common_render_settings(sc, scenes.WIDTH, scenes.HEIGHT)
    out = os.path.join(args.out, "after_cancel.exr")
    seconds = harness.render_to(out)
    info = engine.last_render_info()
    harness.check(info.get("status") == 'OK', f"the render after cancel: {info}")
    w, h, px = harness.read_exr(out)
    stats = harness.pixel_stats(px)
    harness.log(f"render after cancel: {seconds:.2f} s, {w}x{h}, {stats}")
    harness.check((w, h) == (scenes.WIDTH, scenes.HEIGHT), f"image is {w}x{h}")
    harness.check(stats["finite"], "NaN or Inf pixels after cancel")
    # The Cornell box fills 100 % of the frame with lit walls.
    harness.check(stats["lit_fraction"] > 0.9 and max(stats["mean"]) > 0.05,
                  f"the render after cancel is (partly) black: {stats}")
    harness.finish()


main()
