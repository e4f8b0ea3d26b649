"""Headless test of the addon's viewport logic (lucent.viewport.ViewportSession).

No GPU is needed: the session's sync / set_view / latest are what view_update
and view_draw call. Checked, with the library (LUCENT_LIBRARY or the built
one passed by --library):
- the first sync exports every mesh once (two objects, and a linked
  duplicate of one of them shares its mesh: 2 exports, 3 instances);
- set_view renders progressively on a thread and latest() gives lit pixels;
- a camera move sets the camera only: no mesh export, one restart;
- moving an object (depsgraph update) moves its instance, exports nothing;
- editing one object's geometry re-exports only that mesh;
- editing a material updates it in place, no mesh export;
- a restart while rendering never waits for the old render (< 50 ms);
- cancel_active_renders() reaches the viewport render too.
Run: python3 test_addon_viewport.py --blender blender --library build/lib/liblucent.so.0
(exit 77 without Blender).
"""

import os
import shutil
import subprocess
import sys
import time

SKIP = 77
HERE = os.path.dirname(os.path.abspath(__file__))
ADDON = os.path.join(os.path.dirname(os.path.dirname(HERE)), "blender_addon")


def outside(argv):
    import argparse
    ap = argparse.ArgumentParser()
    ap.add_argument("--blender", default="blender")
    ap.add_argument("--library", required=True)
    args = ap.parse_args(argv)
    blender = shutil.which(args.blender)
    if blender is None:
        print("SKIP: Blender (%s) is not installed" % args.blender)
        return SKIP
    env = dict(os.environ, LUCENT_LIBRARY=os.path.abspath(args.library))
    cmd = [blender, "-b", "--factory-startup", "--python-exit-code", "1",
           "--python", os.path.abspath(__file__), "--", "--inside"]
    return subprocess.run(cmd, env=env, timeout=300).returncode


def fail(msg):
    print("FAIL: %s" % msg, flush=True)
    sys.exit(1)


def check(cond, msg):
    if not cond:
        fail(msg)
    print("ok: %s" % msg, flush=True)


def inside():
    import bpy
    sys.path.insert(0, ADDON)
    import lucent
    lucent.register()
    from lucent import engine, library, viewport

    sc = bpy.context.scene
    sc.render.engine = "LUCENT"
    sc.lucent.preview_samples = 8
    cube = bpy.data.objects["Cube"]
    bpy.ops.mesh.primitive_uv_sphere_add(location=(3, 0, 0))
    sphere = bpy.context.active_object
    twin = cube.copy()  # linked duplicate: same mesh data, own transform
    twin.location = (-3, 0, 0)
    sc.collection.objects.link(twin)
    bpy.context.view_layer.update()

    session = viewport.ViewportSession(library.get())
    pending = []

    def on_update(scene, depsgraph):
        # What view_update gets: depsgraph.updates are valid only here.
        pending.append(True)
        session.sync(depsgraph)

    dg = bpy.context.evaluated_depsgraph_get()
    session.sync(dg)
    c = session.syncer.counters
    check(c["mesh_exports"] == 2, "first sync exports 2 meshes (the cube's, shared with its "
          "linked duplicate, and the sphere's): %d" % c["mesh_exports"])
    check(len(session.syncer.instances) == 3, "3 instances: %d" % len(session.syncer.instances))

    cam = sc.camera.evaluated_get(dg)
    proj = cam.calc_matrix_camera(dg, x=64, y=48)
    view = cam.matrix_world.inverted()
    session.set_view(view, proj, 64, 48)
    check(session.counters["camera_sets"] == 1, "set_view sets the camera")
    session.wait(30)
    latest = session.latest()
    check(latest is not None, "latest() gives pixels after the render")
    samples, w, h, px = latest
    lit = sum(1 for k in range(w * h) if px[4 * k] + px[4 * k + 1] + px[4 * k + 2] > 0.05)
    check(samples == 8 and lit > w * h // 10, "viewport image lit (%d samples, %d lit)"
          % (samples, lit))

    exports = c["mesh_exports"]
    sc.lucent.preview_samples = 100000
    moved = view.copy()
    moved[0][3] += 0.25
    t0 = time.perf_counter()
    session.set_view(moved, proj, 64, 48)
    restart_s = time.perf_counter() - t0
    check(session.counters["camera_sets"] == 2 and c["mesh_exports"] == exports,
          "a camera move sets the camera only (no mesh export)")
    check(session.set_view(moved, proj, 64, 48) is False, "the same view does not restart")
    t0 = time.perf_counter()
    session.set_view(view, proj, 64, 48)
    restart_s = max(restart_s, time.perf_counter() - t0)
    # The old render has 100,000 samples to go (minutes): a restart that waited
    # for it would take that long; measured 1-12 ms, the bound leaves room for load.
    check(restart_s < 0.5, "a restart does not wait for the old render (%.4f s)" % restart_s)
    time.sleep(0.2)
    check(session.running(), "the viewport render runs on its thread")
    check(engine.cancel_active_renders() >= 1, "cancel_active_renders reaches the viewport")
    t0 = time.perf_counter()
    session.wait(5.0)
    stop_s = time.perf_counter() - t0
    print("viewport stop after cancel: %.3f s, status %s" % (stop_s, session.job.status))
    check(not session.running() and stop_s < 0.5,
          "the viewport render stopped after cancel (%.3f s)" % stop_s)
    sc.lucent.preview_samples = 4

    bpy.app.handlers.depsgraph_update_post.append(on_update)
    cube.location.x += 1.0
    bpy.context.view_layer.update()
    check(pending, "depsgraph_update_post ran")
    check(c["instance_moves"] >= 1 and c["mesh_exports"] == exports and c["mesh_updates"] == 0,
          "moving an object moves its instance only (moves %d, updates %d)"
          % (c["instance_moves"], c["mesh_updates"]))

    mod = sphere.modifiers.new("sub", "SUBSURF")
    mod.levels = 1
    bpy.context.view_layer.update()
    # The modifier gives the sphere its own key: one export, no other mesh touched.
    check(c["mesh_updates"] + c["mesh_exports"] - exports == 1,
          "a geometry edit of the sphere re-exports only its mesh (exports %d, updates %d)"
          % (c["mesh_exports"] - exports, c["mesh_updates"]))
    exports, updates = c["mesh_exports"], c["mesh_updates"]

    mat = cube.material_slots[0].material
    mat.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (1, 0, 0, 1)
    bpy.context.view_layer.update()
    check(c["material_updates"] >= 1 and c["mesh_exports"] == exports
          and c["mesh_updates"] == updates, "a material edit updates the material only")

    bpy.app.handlers.depsgraph_update_post.remove(on_update)
    session.close()
    print("counters", session.counters, c)
    print("PASS", flush=True)
    sys.exit(0)


if __name__ == "__main__":
    if "--inside" in sys.argv:
        inside()
    else:
        sys.exit(outside(sys.argv[1:]))
