"""ctest blender.viewport_sessions: viewport sessions free what they make.

In ONE Blender process, with the library's live-object counts
(lucent_live_counts) checked after each step:
1. SESSIONS viewport sessions through the engine as Blender runs it: a
   RenderEngine made of Lucent's engine functions whose render() does what Blender asks of
   a viewport engine (view_update, then the view of a 3D view and its
   progressive render until it has pixels) and returns; Blender then frees
   the engine (__del__, its free), which must stop the render and release the
   session's scene. After each, once the render thread is done, no scene,
   render or snapshot is alive; free() ran once per engine.
2. SESSIONS ViewportSession objects opened, rendered and close()d directly.
3. SESSIONS sessions freed while their render is running (100,000 samples):
   the engine's free does not wait (under 0.25 s), and the render thread
   releases the render when it stops.
4. Three final renders (F12) whose lucent_render_run fails (the library's
   function replaced by one returning LUCENT_ERROR_INTERNAL): the operator
   fails and the render handle is released all the same.
Before issue 16 the engine's free only stopped the render: one scene (and its
snapshot) stayed alive per viewport session, 20 after 20; and a final render
whose run failed kept its render (and snapshot).

  run.py test_viewport_sessions.py -- --zip Z --out DIR
"""

import os
import sys
import time

import bpy

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import harness  # noqa: E402

SESSIONS = 20
W, H = 64, 48


def main():
    args = harness.parse_args()
    harness.install_addon(args.zip)
    from lucent import engine, library, viewport
    lib = library.get()

    def settled(timeout=5.0):
        """The live counts once no render is left (render threads end within ~100 ms)."""
        t0 = time.monotonic()
        while True:
            live = lib.live_counts()
            if live["renders"] == 0 or time.monotonic() - t0 > timeout:
                return live

    sc = bpy.context.scene
    sc.render.engine = "LUCENT"
    sc.render.resolution_x, sc.render.resolution_y = W, H
    sc.render.use_persistent_data = False
    sc.lucent.preview_samples = 4
    sc.lucent.threads = 2
    base = lib.live_counts()
    harness.check(all(v == 0 for v in base.values()), f"objects alive before the test: {base}")

    def view_of_camera(depsgraph):
        cam = sc.camera.evaluated_get(depsgraph)
        return cam.matrix_world.inverted(), cam.calc_matrix_camera(depsgraph, x=W, y=H)

    # --- 1. the engine's lifecycle, as Blender runs a viewport --------------
    stats = {"engines": 0, "frees": 0, "lit": [], "live_during": [], "errors": []}

    real = engine.LucentRenderEngine

    class ViewportLifecycleEngine(bpy.types.RenderEngine):
        """Lucent's engine code (its own functions) with a render() that runs a
        viewport session. Not a subclass of LucentRenderEngine: registering a
        subclass of a registered engine takes the Python class from Blender's
        LUCENT ("unable to get Python class for RNA struct 'LUCENT'")."""
        bl_idname = "LUCENT_VIEWPORT_LIFECYCLE_TEST"
        bl_label = "Lucent viewport lifecycle (test)"
        __init__ = real.__init__
        __del__ = real.__del__
        view_update = real.view_update

        def render(self, depsgraph):
            stats["engines"] += 1
            try:
                self.view_update(bpy.context, depsgraph)
                session = self.viewport
                if session is None:
                    stats["errors"].append(getattr(self, "_viewport_error", "no session"))
                    return
                view, proj = view_of_camera(depsgraph)
                session.set_view(view, proj, W, H)
                session.wait(30)
                latest = session.latest()
                stats["lit"].append(latest is not None and max(latest[3]) > 0.01)
                stats["live_during"].append(lib.live_counts())
            except Exception as e:  # noqa: BLE001 (reported by the test below)
                stats["errors"].append(f"{type(e).__name__}: {e}")

        def free(self):
            stats["frees"] += 1
            real.free(self)

    bpy.utils.register_class(ViewportLifecycleEngine)
    sc.render.engine = ViewportLifecycleEngine.bl_idname
    after_engine = []
    for i in range(SESSIONS):
        bpy.ops.render.render()
        live = settled()
        after_engine.append(live)
        harness.log(f"engine session {i + 1}: during {stats['live_during'][-1] if stats['live_during'] else None}, "
                    f"after free {live}")
        harness.check(not stats["errors"], f"session {i + 1}: {stats['errors']}")
        harness.check(stats["frees"] == i + 1,
                      f"Blender freed {stats['frees']} of {i + 1} engines (__del__ did not run)")
        harness.check(live["scenes"] == 0 and live["renders"] == 0 and live["snapshots"] == 0,
                      f"after engine session {i + 1} the library still holds {live}")
    harness.check(stats["engines"] == SESSIONS and all(stats["lit"]),
                  f"every session rendered lit pixels: {stats['lit']}")
    harness.check(all(d["scenes"] == 1 for d in stats["live_during"]),
                  "each live session held exactly one scene: %s" % [d["scenes"] for d in stats["live_during"]])
    bpy.utils.unregister_class(ViewportLifecycleEngine)
    sc.render.engine = "LUCENT"
    harness.figure("viewport_sessions.engine_live_scenes",
                   "during each session %s; after each free %s" % (
                       [d["scenes"] for d in stats["live_during"]], [d["scenes"] for d in after_engine]))

    # --- 2. sessions opened and closed directly ------------------------------
    dg = bpy.context.evaluated_depsgraph_get()
    view, proj = view_of_camera(dg)
    for i in range(SESSIONS):
        session = viewport.ViewportSession(lib)
        session.sync(dg)
        session.set_view(view, proj, W, H)
        session.wait(30)
        harness.check(session.latest() is not None, f"direct session {i + 1} gave no pixels")
        harness.check(lib.live_counts()["scenes"] == 1, "a direct session holds one scene")
        session.close()
        live = settled()
        harness.check(all(v == 0 for v in live.values()), f"after direct session {i + 1}: {live}")
        session.close()  # again: nothing happens
    harness.figure("viewport_sessions.direct_after_close", str(lib.live_counts()))

    # --- 3. freed while rendering --------------------------------------------
    sc.lucent.preview_samples = 100000
    worst_free_s = 0.0
    for i in range(SESSIONS):
        session = viewport.ViewportSession(lib)
        session.sync(dg)
        session.set_view(view, proj, W, H)
        time.sleep(0.05)
        harness.check(session.running(), f"busy session {i + 1} is not rendering")
        # The engine's free on a stand-in (an engine exists only inside Blender's calls).
        holder = _Holder(session)
        t0 = time.perf_counter()
        engine.LucentRenderEngine.free(holder)
        worst_free_s = max(worst_free_s, time.perf_counter() - t0)
        harness.check(holder.viewport is None, "free() let go of the session")
        harness.check(lib.live_counts()["scenes"] == 0, "free released the scene at once")
        live = settled()
        harness.check(all(v == 0 for v in live.values()),
                      f"busy session {i + 1}: after its render thread ended the library holds {live}")
    # The render has minutes of samples left: a free that waited for it would
    # take that long (or close()'s 2 s); measured 0.1 ms, the bar leaves room for load.
    harness.figure("viewport_sessions.free_while_rendering_s", f"{worst_free_s:.4f} (bar 0.25)")
    harness.check(worst_free_s < 0.25, f"the engine's free waited {worst_free_s:.3f} s for the render")

    # --- 4. a final render whose run fails releases its render -------------
    sc.lucent.preview_samples = 4
    real_run = lib.lucent_render_run
    calls = []

    def failing_run(handle, progress, user):
        calls.append(handle)
        return 6  # LUCENT_ERROR_INTERNAL, as a run that failed inside the library

    lib.lucent_render_run = failing_run
    try:
        for i in range(3):
            failed_with = None
            try:
                harness.render_to(os.path.join(args.out, "failed_run.exr"))
            except RuntimeError as e:
                failed_with = str(e)
            info = engine.last_render_info()
            harness.check(failed_with is not None and info["status"] == "ERROR" and "INTERNAL" in
                          info.get("error", ""), f"a final render whose run failed: operator error "
                          f"{failed_with!r}, last_render_info {info}")
    finally:
        lib.lucent_render_run = real_run
    live = settled()
    harness.check(len(calls) == 3, f"the failing run was called {len(calls)} times")
    harness.figure("viewport_sessions.after_failed_final_renders", str(live))
    harness.check(all(v == 0 for v in live.values()),
                  f"after 3 final renders whose run failed the library holds {live}")
    harness.finish()


class _Holder:
    """Stands for an engine in LucentRenderEngine.free (an attribute `viewport`)."""

    def __init__(self, session):
        self.viewport = session


main()
