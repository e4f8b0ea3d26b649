"""The addon's POV-Ray import (blender_addon/lucent/pov_import.py) in a real
headless Blender 3.4.

Run with plain Python, it starts Blender on itself (exit 77, a skip, when
Blender is not installed):

    python3 tests/blender/test_pov_import.py --library build/lib/liblucent.so.0 [--source .]

Inside Blender it imports the addon package from blender_addon/ (sys.path),
with LUCENT_LIBRARY set to --library, registers the operator, runs
bpy.ops.import_scene.lucent_pov on reference/pov/scenes/whitted_classic.pov
and checks the objects, their placement (the export's mirror and the Lucent
-> Blender axis change: the mirror ball must land on the camera's right, as
in POV-Ray's image), materials, camera, light and warnings; then a file with
a syntax error, which must fail with file:line.
"""

import argparse
import ctypes
import math
import os
import shutil
import subprocess
import sys
import tempfile

SKIP = 77
HERE = os.path.dirname(os.path.abspath(__file__))


def parse(argv):
    ap = argparse.ArgumentParser(prog="test_pov_import.py")
    ap.add_argument("--library", required=True, help="liblucent.so.0")
    ap.add_argument("--source", default=os.path.dirname(os.path.dirname(HERE)))
    ap.add_argument("--blender", default=os.environ.get("BLENDER", "blender"))
    return ap.parse_args(argv)


def launch():
    args = parse(sys.argv[1:])
    blender = shutil.which(args.blender)
    if blender is None:
        print("test_pov_import: SKIP: Blender (%s) is not installed" % args.blender, flush=True)
        return SKIP
    if not os.path.isfile(args.library):
        print("test_pov_import: FAIL: no library at %s" % args.library, flush=True)
        return 1
    with tempfile.TemporaryDirectory(prefix="lucent-pov-import-") as tmp:
        env = dict(os.environ, LC_ALL="C", BLENDER_USER_SCRIPTS=os.path.join(tmp, "scripts"),
                   BLENDER_USER_CONFIG=os.path.join(tmp, "config"), TMPDIR=tmp,
                   LUCENT_LIBRARY=os.path.abspath(args.library))
        cmd = [blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python",
               os.path.abspath(__file__), "--", "--library", os.path.abspath(args.library),
               "--source", os.path.abspath(args.source)]
        print("test_pov_import:", " ".join(cmd), flush=True)
        try:
            return subprocess.run(cmd, env=env, timeout=240).returncode
        except subprocess.TimeoutExpired:
            print("test_pov_import: FAIL: Blender ran past 240 s", flush=True)
            return 1


def fail(message):
    print("[pov-import] FAIL: %s" % message, flush=True)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)


def close(a, b, tol):
    return all(abs(x - y) <= tol for x, y in zip(a, b))


def bounds_center(ob):
    from mathutils import Vector
    pts = [ob.matrix_world @ v.co for v in ob.data.vertices]
    lo = Vector([min(p[i] for p in pts) for i in range(3)])
    hi = Vector([max(p[i] for p in pts) for i in range(3)])
    return (lo + hi) / 2, hi - lo


def principled(ob):
    mat = ob.data.materials[0]
    return next(n for n in mat.node_tree.nodes if n.type == 'BSDF_PRINCIPLED')


def run_in_blender():
    import bpy
    from bpy_extras.object_utils import world_to_camera_view
    from mathutils import Vector

    args = parse(sys.argv[sys.argv.index("--") + 1:])
    os.environ["LUCENT_LIBRARY"] = args.library
    sys.path.insert(0, os.path.join(args.source, "blender_addon"))
    from lucent import pov_import  # noqa: E402

    pov_import.register()
    check(hasattr(bpy.ops.import_scene, "lucent_pov"), "no bpy.ops.import_scene.lucent_pov")
    check(pov_import.menu_func_import in bpy.types.TOPBAR_MT_file_import._dyn_ui_initialize(),
          "the operator is not in File > Import")
    for ob in list(bpy.data.objects):  # the factory scene's cube, camera and light
        bpy.data.objects.remove(ob)
    scene = bpy.context.scene
    path = os.path.join(args.source, "reference", "pov", "scenes", "whitted_classic.pov")
    result = bpy.ops.import_scene.lucent_pov(filepath=path)
    check(result == {'FINISHED'}, "import returned %s" % result)
    info = pov_import.last_import_info()
    print("[pov-import] %d objects, %d lights, %d warnings in %.3f s" % (
        len(info["objects"]), len(info["lights"]), len(info["warnings"]), info["seconds"]), flush=True)
    print("FIGURE pov_import_whitted_classic_s: %.3f" % info["seconds"], flush=True)
    for w in info["warnings"]:
        print("[pov-import] warning:", w, flush=True)

    # Objects: the floor plane, the mirror ball and the glass shell (a difference).
    check(len(info["objects"]) == 3, "expected 3 objects, got %s" % info["objects"])
    obs = [bpy.data.objects[n] for n in info["objects"]]
    coll = bpy.data.collections.get("whitted_classic")
    check(coll is not None and all(o.name in coll.objects for o in obs), "objects not in their collection")
    for o in obs:
        check(o.type == 'MESH' and len(o.data.polygons) > 0, "%s has no faces" % o.name)
        check(len(o.data.materials) == 1 and o.data.materials[0].use_nodes, "%s has no material" % o.name)
    floor, mirror, glass = obs
    check(all(abs(v.co.z) < 1e-4 for v in floor.data.vertices), "the floor is not at z = 0")
    centre, size = bounds_center(mirror)
    # POV-Ray <1.4, 1.3, 2.2> -> mirrored Lucent <1.4, 1.3, -2.2> -> Blender (1.4, 2.2, 1.3).
    check(close(centre, (1.4, 2.2, 1.3), 0.01), "mirror ball centre %s" % (tuple(centre),))
    check(close(size, (2.2, 2.2, 2.2), 0.01), "mirror ball size %s" % (tuple(size),))
    centre, size = bounds_center(glass)
    check(close(centre, (-0.5, 0.0, 1.2), 0.01), "glass ball centre %s" % (tuple(centre),))
    check(len(glass.data.polygons) > len(mirror.data.polygons), "the glass shell lost its inner sphere")

    # Materials.
    red = principled(floor).inputs["Base Color"].default_value
    check(0.5 < red[0] < 1.0 and red[2] < 0.2, "floor colour %s (the checker's average)" % (tuple(red),))
    m = principled(mirror)
    check(abs(m.inputs["Metallic"].default_value - 0.7) < 1e-4, "mirror metallic")
    check(m.inputs["Roughness"].default_value < 1e-4, "mirror roughness")
    g = principled(glass)
    check(abs(g.inputs["Transmission"].default_value - 0.95) < 1e-4, "glass transmission")
    check(abs(g.inputs["IOR"].default_value - 1.5) < 1e-4, "glass ior")

    # Camera: POV-Ray <0, 1.6, -6> -> Blender (0, -6, 1.6), the scene's camera.
    cam = bpy.data.objects[info["camera"]]
    check(scene.camera == cam, "the imported camera is not the scene's camera")
    check(close(cam.location, (0.0, -6.0, 1.6), 1e-4), "camera at %s" % (tuple(cam.location),))
    # POV-Ray's angle 50 is horizontal across right 1.33: the render gets that aspect.
    check(abs(scene.render.resolution_x / scene.render.resolution_y - 1.33) < 0.01, "render aspect")
    hfov = 2 * math.atan(math.tan(cam.data.angle_y / 2) * 1.33)
    check(abs(math.degrees(hfov) - 50.0) < 0.5, "horizontal fov %.2f" % math.degrees(hfov))
    # Not mirrored: the mirror ball is right of the image centre, the glass ball left, both up.
    mv = world_to_camera_view(scene, cam, mirror.matrix_world @ bounds_center(mirror)[0])
    gv = world_to_camera_view(scene, cam, glass.matrix_world @ bounds_center(glass)[0])
    check(mv.x > 0.55 and gv.x < 0.5 and mv.z > 0 and gv.z > 0, "image positions %s %s" % (mv, gv))

    # The light: POV-Ray <-4, 8, -6> -> Blender (-4, -6, 8) (POV-Ray (x, y, z) is Blender (x, z, y)), power 4 pi I with I = 0.6 pi d^2.
    check(len(info["lights"]) == 1, "lights %s" % info["lights"])
    light = bpy.data.objects[info["lights"][0]]
    check(light.data.type == 'POINT', "light type %s" % light.data.type)
    check(close(light.location, (-4.0, -6.0, 8.0), 1e-4), "light at %s" % (tuple(light.location),))
    d2 = light.data.energy / (4 * math.pi) / (0.6 * math.pi)
    check(5.0 ** 2 < d2 < 15.0 ** 2, "light power %.1f W (d^2 = %.1f)" % (light.data.energy, d2))

    # Warnings: the plane, the difference and the approximated materials.
    text = "\n".join(info["warnings"])
    for what in ("plane: a finite square", "difference approximated", "whitted_classic.pov:"):
        check(what in text, "no warning with %r" % what)

    # Spot and parallel lights; where the addon's own light conversion (lights.py) is
    # there, the imported lights must convert back to the export's LucentLights.
    spot = os.path.join(tempfile.gettempdir(), "spot_import.pov")
    with open(spot, "w") as f:
        f.write("light_source { <0, 5, 0> color rgb <1, 0.5, 0.25> spotlight point_at <0, 0, 1> "
                "radius 10 falloff 20 }\n"
                "light_source { <0, 10, 10> color rgb 2 parallel point_at <0, 0, 0> }\n"
                "sphere { 0, 1 }\n")
    check(bpy.ops.import_scene.lucent_pov(filepath=spot, set_camera=False) == {'FINISHED'}, "spot import")
    info = pov_import.last_import_info()
    s_ob, p_ob = (bpy.data.objects[n] for n in info["lights"])
    check(s_ob.data.type == 'SPOT' and abs(math.degrees(s_ob.data.spot_size) - 40.0) < 1e-3, "spot size")
    check(p_ob.data.type == 'SUN' and abs(p_ob.data.energy - 2 * 0.6 * math.pi) < 1e-4, "sun strength")
    # POV-Ray <0, -5, 1> -> mirrored <0, -5, -1> -> Blender (0, 1, -5).
    down = s_ob.matrix_world.to_3x3() @ Vector((0.0, 0.0, -1.0))
    check(close(down.normalized(), Vector((0.0, 1.0, -5.0)).normalized(), 1e-4), "spot aims %s" % (tuple(down),))
    try:
        from lucent import lights as addon_lights  # the addon engineer's module (may be absent here)
    except ImportError:
        print("[pov-import] round trip through lucent.lights skipped: not on this branch", flush=True)
    else:
        from lucent import capi
        lib = capi.load()
        sc, ex = ctypes.c_void_p(), ctypes.c_void_p()
        lib.check(lib.lucent_scene_load_file(None, spot.encode(), 320, 240, ctypes.byref(sc)))
        lib.check(lib.lucent_scene_export(sc, 1, ctypes.byref(ex)))
        for i, ob in enumerate((s_ob, p_ob)):
            want = capi.LucentLight()
            lib.check(lib.lucent_export_light(ex, i, ctypes.byref(want)))
            got = addon_lights.convert(ob, ob.matrix_world, [])
            for field in ("position", "direction", "intensity"):
                check(close(getattr(got, field), getattr(want, field), 1e-3 * max(1.0, max(getattr(want, field)))),
                      "light %d %s: %s vs %s" % (i, field, tuple(getattr(got, field)), tuple(getattr(want, field))))
            if want.kind == capi.LIGHT_SPOT:
                check(abs(got.inner_cone - want.inner_cone) < 1e-4 and abs(got.outer_cone - want.outer_cone) < 1e-4,
                      "spot cones %s vs %s" % ((got.inner_cone, got.outer_cone), (want.inner_cone, want.outer_cone)))
        lib.lucent_export_release(ex)
        lib.lucent_scene_release(sc)
        print("[pov-import] lights round trip through lucent.lights: OK", flush=True)

    # A file with an error fails with its file:line.
    bad = os.path.join(tempfile.gettempdir(), "bad_import.pov")
    with open(bad, "w") as f:
        f.write("#version 3.7;\nsphere { <0, 0, 0>, 1 pigment { color rgb <1, 0 } }\nsphere {\n")
    try:
        result = bpy.ops.import_scene.lucent_pov(filepath=bad)
    except RuntimeError as e:  # an ERROR report raises in Python
        message = str(e)
    else:
        message = ""
        check(result == {'CANCELLED'}, "a bad file gave %s" % result)
    info = pov_import.last_import_info()
    check(info["status"] == "ERROR" and "bad_import.pov:" in info["error"], "error %r" % info["error"])
    check("bad_import.pov:" in message, "the report %r lacks file:line" % message)
    pov_import.unregister()
    print("[pov-import] PASS", flush=True)
    sys.exit(0)


if __name__ == "__main__":
    try:
        import bpy  # noqa: F401
    except ImportError:
        sys.exit(launch())
    run_in_blender()
