"""ctest blender.export_speed: the addon's depsgraph sync of a 1,000,000-
triangle mesh (scenes.scene_million) takes under 2 s
(last_render_info()['export_seconds']), and of the 1,000-instance scene
under 1 s (instances are placed by matrices, never copied). Each render is
tiny (64x48, 1 sample) so the figure is the sync; it is printed together
with the whole operator's time.

  run.py test_export_speed.py -- --zip Z --out DIR
"""

import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import harness  # noqa: E402
import scenes  # noqa: E402

MILLION_BAR_S = 2.0
INSTANCES_BAR_S = 1.0


def timed(engine, out, label, triangles):
    seconds = harness.render_to(out)
    info = engine.last_render_info()
    harness.check(info.get("status") == 'OK', f"{label}: {info}")
    sync = info.get("export_seconds")
    harness.check(sync is not None, f"{label}: no export_seconds in {info}")
    _, _, px = harness.read_exr(out)
    stats = harness.pixel_stats(px)
    harness.check(stats["finite"] and max(stats["mean"]) > 0.01, f"{label}: {stats}")
    harness.figure(f"export.{label}_seconds",
                   f"{sync:.3f} sync ({triangles} triangles; whole render operator "
                   f"{seconds:.2f} s)")
    return sync


def main():
    args = harness.parse_args()
    harness.install_addon(args.zip)
    engine = harness.engine_module()

    grid = scenes.scene_million()
    tris = scenes.evaluated_triangles(grid)
    harness.check(tris == 1000000, f"the grid has {tris} triangles")
    sc = grid.users_scene[0]
    harness.common_render_settings(sc, 64, 48)
    harness.use_lucent(sc, 1, 'PATH')
    sync = timed(engine, os.path.join(args.out, "million.exr"), "million", tris)
    harness.check(sync < MILLION_BAR_S,
                  f"syncing 1M triangles took {sync:.3f} s (bar {MILLION_BAR_S} s)")

    sc = scenes.build("instances")
    harness.common_render_settings(sc, 64, 48)
    harness.use_lucent(sc, 1, 'PATH')
    sync = timed(engine, os.path.join(args.out, "instances.exr"), "instances_1000",
                 "1000 x 320")
    harness.check(sync < INSTANCES_BAR_S,
                  f"syncing 1,000 instances took {sync:.3f} s (bar {INSTANCES_BAR_S} s)")
    harness.finish()


main()
