"""ctest blender.memory: 20 Lucent renders in one Blender process; resident
memory (VmRSS) must not grow beyond noise after the first render.

The first render loads the library and warms allocators, so growth is
measured from after render 1: render 1 -> render 20 must stay under
GROWTH_BAR_MIB, and the second half alone (render 10 -> 20) under
HALF_BAR_MIB, so a steady leak of even ~0.4 MiB a render is caught.
Measured: Blender alone (a stub engine that only writes pixels) grows
+1.0 MiB over 20 renders; with Lucent +1.7 MiB, with swings of up to
6 MiB between renders (allocator caches), hence the bars. The
scene (spheres, 160x120) is re-synced every render (the depsgraph is
unchanged, so a leak would come from the sync or the library). Each RSS
figure is printed.

  run.py test_memory.py -- --zip Z --out DIR
"""

import gc
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import harness  # noqa: E402
import scenes  # noqa: E402

RENDERS = 20
GROWTH_BAR_MIB = 8.0
HALF_BAR_MIB = 4.0


def main():
    args = harness.parse_args()
    harness.install_addon(args.zip)
    engine = harness.engine_module()
    sc = scenes.build("spheres")
    harness.common_render_settings(sc, scenes.WIDTH, scenes.HEIGHT)
    harness.use_lucent(sc, 16, 'PATH')
    out = os.path.join(args.out, "memory.exr")
    rss = []
    for i in range(RENDERS):
        seconds = harness.render_to(out)
        info = engine.last_render_info()
        harness.check(info.get("status") == 'OK', f"render {i + 1}: {info}")
        gc.collect()
        rss.append(harness.rss_kib() / 1024.0)
        harness.log(f"render {i + 1}: {seconds:.2f} s, RSS {rss[-1]:.1f} MiB")
    _, _, px = harness.read_exr(out)
    stats = harness.pixel_stats(px)
    harness.check(stats["finite"] and max(stats["mean"]) > 0.05, f"last render: {stats}")
    growth = rss[-1] - rss[0]
    half = rss[-1] - rss[RENDERS // 2 - 1]
    harness.figure("memory.rss_mib", " ".join(f"{v:.1f}" for v in rss))
    harness.figure("memory.growth_after_first_mib",
                   f"{growth:+.1f} (bar {GROWTH_BAR_MIB}); second half {half:+.1f} "
                   f"(bar {HALF_BAR_MIB}); peak {max(rss) - rss[0]:+.1f}")
    harness.check(growth < GROWTH_BAR_MIB,
                  f"RSS grew {growth:.1f} MiB from render 1 to {RENDERS}")
    harness.check(half < HALF_BAR_MIB,
                  f"RSS grew {half:.1f} MiB from render {RENDERS // 2} to {RENDERS}")
    harness.finish()


main()
