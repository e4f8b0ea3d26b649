"""Smoke test of the Blender addon: install the built zip, render the default cube.

Run by ctest (label blender) as a plain Python script:
    python3 test_addon_smoke.py --blender blender --zip build/lucent-blender.zip
Outside Blender it exits 77 (skip) when Blender is missing, else starts
`blender -b --factory-startup` on itself with a fresh temporary user-scripts
folder. Inside Blender it installs the zip with
bpy.ops.preferences.addon_install, enables `lucent` (and checks the copy in
the temporary folder is the one imported, with its bundled library), renders
the factory cube scene with engine LUCENT at 64x48 to an EXR, reads it back
and asserts the cube is lit (non-black pixels, a bright centre, dark corners
above the horizon's grey world), the operator FINISHED and
last_render_info() says OK. Then the Depth, Normal and Albedo passes are
switched on, written to a multilayer EXR and checked with oiiotool (normals
back in Blender's Z-up axes, depth along the view axis, albedo 0.8).
"""

import os
import shutil
import subprocess
import sys
import tempfile

SKIP = 77


def outside(argv):
    import argparse
    ap = argparse.ArgumentParser()
    ap.add_argument("--blender", default="blender")
    ap.add_argument("--zip", required=True)
    args = ap.parse_args(argv)
    blender = shutil.which(args.blender)
    if blender is None:
        print("SKIP: Blender (%s) is not installed" % args.blender)
        return SKIP
    if not os.path.isfile(args.zip):
        print("FAIL: addon zip %s not found (make addon)" % args.zip)
        return 1
    with tempfile.TemporaryDirectory(prefix="lucent-smoke-") as tmp:
        env = dict(os.environ)
        env.pop("LUCENT_LIBRARY", None)  # the bundled library must be the one used
        env["BLENDER_USER_SCRIPTS"] = os.path.join(tmp, "scripts")
        env["BLENDER_USER_CONFIG"] = os.path.join(tmp, "config")
        os.makedirs(env["BLENDER_USER_SCRIPTS"])
        cmd = [blender, "-b", "--factory-startup", "--python-exit-code", "1",
               "--python", os.path.abspath(__file__), "--",
               "--zip", os.path.abspath(args.zip), "--tmp", tmp]
        proc = subprocess.run(cmd, env=env, timeout=300)
        if proc.returncode != 0:
            return proc.returncode
        return check_passes(os.path.join(tmp, "passes.exr"))


def channel_range(path, channel):
    """(min, max) of one EXR channel through oiiotool --stats."""
    out = subprocess.run(["oiiotool", path, "--ch", channel, "--printinfo:stats=1"],
                         capture_output=True, text=True, check=True).stdout
    lo = hi = None
    for line in out.splitlines():
        if "Stats Min:" in line:
            lo = float(line.split(":")[1].split()[0])
        if "Stats Max:" in line:
            hi = float(line.split(":")[1].split()[0])
    return lo, hi


def check_passes(path):
    """The default camera sees the cube's +X, -Y and +Z faces: Blender-space
    normals have x >= 0, y <= 0, z >= 0 with each face's +-1 present; depth
    is about 9.6 m at the nearest corner and 1e10 on the world; albedo 0.8."""
    if shutil.which("oiiotool") is None:
        print("passes not checked: oiiotool is not installed")
        return 0
    ok = True
    expect = {"ViewLayer.Normal.X": (0.0, 1.0), "ViewLayer.Normal.Y": (-1.0, 0.0),
              "ViewLayer.Normal.Z": (0.0, 1.0), "ViewLayer.Albedo.R": (0.0, 0.8)}
    for ch, (lo, hi) in expect.items():
        got = channel_range(path, ch)
        good = abs(got[0] - lo) < 1e-3 and abs(got[1] - hi) < 1e-3
        print("%s range %s, expected %s: %s" % (ch, got, (lo, hi), "ok" if good else "WRONG"))
        ok = ok and good
    zlo, zhi = channel_range(path, "ViewLayer.Depth.Z")
    good = 8.5 < zlo < 10.5 and zhi >= 1e9
    print("Depth range (%s, %s): %s" % (zlo, zhi, "ok" if good else "WRONG"))
    ok = ok and good
    print("PASS" if ok else "FAIL: passes")
    return 0 if ok else 1


def fail(msg):
    print("FAIL: %s" % msg, flush=True)
    sys.exit(1)


def check(cond, msg):
    if not cond:
        fail(msg)


def read_exr(bpy, path):
    im = bpy.data.images.load(path)
    px = list(im.pixels)
    w, h = im.size
    bpy.data.images.remove(im)
    return w, h, px


def inside(argv):
    import bpy
    i = argv.index("--zip")
    zip_path = argv[i + 1]
    tmp = argv[argv.index("--tmp") + 1]
    r = bpy.ops.preferences.addon_install(filepath=zip_path, overwrite=True)
    check(r == {"FINISHED"}, "addon_install returned %s" % r)
    r = bpy.ops.preferences.addon_enable(module="lucent")
    check(r == {"FINISHED"}, "addon_enable returned %s" % r)
    import lucent
    from lucent import engine, library
    scripts = os.path.realpath(os.environ["BLENDER_USER_SCRIPTS"])
    check(os.path.realpath(lucent.__file__).startswith(scripts),
          "lucent imported from %s, not the installed copy" % lucent.__file__)
    lib = library.get()
    check(os.path.realpath(lib.path) == os.path.realpath(
        os.path.join(os.path.dirname(lucent.__file__), "liblucent.so.0")),
        "library loaded from %s, not the bundled one" % lib.path)

    sc = bpy.context.scene
    sc.render.engine = "LUCENT"
    check(sc.render.engine == "LUCENT", "engine LUCENT not selectable")
    sc.render.resolution_x, sc.render.resolution_y = 64, 48
    sc.render.resolution_percentage = 100
    sc.view_settings.view_transform = "Standard"
    sc.lucent.samples = 16
    sc.render.image_settings.file_format = "OPEN_EXR"
    out = os.path.join(tmp, "smoke.exr")
    sc.render.filepath = out
    r = bpy.ops.render.render(write_still=True)
    info = engine.last_render_info()
    print("render:", r, info, flush=True)
    check(r == {"FINISHED"}, "render returned %s" % r)
    check(info["status"] == "OK", "last_render_info status %s" % info["status"])
    check(os.path.isfile(out), "no image written")
    w, h, px = read_exr(bpy, out)
    check((w, h) == (64, 48), "image size %dx%d" % (w, h))
    lum = [px[4 * k] + px[4 * k + 1] + px[4 * k + 2] for k in range(w * h)]
    lit = sum(1 for v in lum if v > 0.05)
    centre = lum[(h // 2) * w + w // 2]
    corner = lum[(h - 1) * w]  # top-left: the world behind the cube
    print("lit pixels %d of %d, centre %.3f, corner %.3f" % (lit, w * h, centre, corner))
    check(lit > w * h // 10, "only %d lit pixels: a black image" % lit)
    check(centre > 0.3, "cube centre too dark (%.3f)" % centre)
    check(centre > 2.0 * corner, "cube centre (%.3f) not brighter than the world (%.3f)"
          % (centre, corner))

    # The extra passes go into the result in the same single foreach_set.
    vl = sc.view_layers[0]
    vl.use_pass_z = True
    vl.use_pass_normal = True
    vl.lucent.use_pass_albedo = True
    sc.render.image_settings.file_format = "OPEN_EXR_MULTILAYER"
    sc.render.filepath = os.path.join(tmp, "passes.exr")
    r = bpy.ops.render.render(write_still=True)
    info = engine.last_render_info()
    print("render with passes:", r, info, flush=True)
    check(not info["warnings"], "passes rendered without warnings: %s" % info["warnings"])
    check(r == {"FINISHED"} and info["status"] == "OK", "render with passes: %s %s" % (r, info))

    # The settings are saved in the .blend and come back with it.
    sc.lucent.samples = 37
    sc.lucent.integrator = "WHITTED"
    sc.lucent.clamp_indirect = 2.5
    sc.lucent.max_bounces = 9
    blend = os.path.join(tmp, "settings.blend")
    bpy.ops.wm.save_as_mainfile(filepath=blend)
    sc.lucent.samples = 5  # changed after saving: the file must bring back 37
    sc.lucent.integrator = "PATH"
    bpy.ops.wm.open_mainfile(filepath=blend)
    p = bpy.context.scene.lucent
    check((p.samples, p.integrator, p.max_bounces) == (37, "WHITTED", 9)
          and abs(p.clamp_indirect - 2.5) < 1e-6 and bpy.context.scene.render.engine == "LUCENT",
          "settings after reopening the .blend: %s %s %s %s" % (p.samples, p.integrator,
                                                               p.max_bounces, p.clamp_indirect))
    print("PASS", flush=True)
    sys.exit(0)


if __name__ == "__main__":
    if "--tmp" in sys.argv:
        inside(sys.argv[sys.argv.index("--") + 1:])
    else:
        sys.exit(outside(sys.argv[1:]))
