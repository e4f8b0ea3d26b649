"""Helpers for the headless-Blender tests (tests/blender): run inside Blender 3.4
(bpy). They install the built addon zip into a temporary user-scripts folder,
render the current scene with a chosen engine to a linear EXR, read the
process's resident memory, compare images with `lucent diff`, and report
results in one greppable format ("FIGURE name: value") for the closing note.

A test script does:
    import harness
    args = harness.parse_args()      # the options after Blender's "--"
    harness.install_addon(args.zip)  # Lucent, registered
    ...
    harness.finish()                 # or harness.fail("why") / harness.skip("why")
"""

import argparse
import json
import os
import subprocess
import sys
import time

import bpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "reference"))
import bpy_scene_util  # noqa: E402 (needs bpy, imported above)

SKIP = 77  # ctest's SKIP_RETURN_CODE for the blender label


def parse_args(extra=None):
    """Parses the arguments after "--": --zip, --lucent (the CLI), --out (a
    folder for this test's images), --source (the repository); `extra` is a
    function adding a script's own options to the parser."""
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    ap = argparse.ArgumentParser(prog=os.path.basename(sys.argv[-1]))
    ap.add_argument("--zip", help="build/lucent-blender.zip")
    ap.add_argument("--lucent", help="build/bin/lucent (for `lucent diff`)")
    ap.add_argument("--out", default="/tmp/lucent-blender-tests")
    ap.add_argument("--source", default=os.path.dirname(os.path.dirname(HERE)))
    if extra is not None:
        extra(ap)
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    _RECORD["out"] = args.out
    return args


HERE = os.path.dirname(os.path.abspath(__file__))


def log(message):
    print(f"[blender-test] {message}", flush=True)


# What the test measured, written to OUT/figures.json when it ends (pass or
# fail) for the report (tests/blender/report.py).
_RECORD = {"out": None, "figures": {}, "images": {}}


def figure(name, value):
    """Prints one measured figure (collected for the closing note and the report)."""
    print(f"FIGURE {name}: {value}", flush=True)
    _RECORD["figures"][name] = str(value)


def images(**paths):
    """Names the test's images for the report (e.g. lucent=, reference=, heatmap=)."""
    _RECORD["images"].update({k: os.path.abspath(v) for k, v in paths.items()})


def _write_record(status, message=""):
    if not _RECORD["out"]:
        return
    record = {"status": status, "message": message, "figures": _RECORD["figures"],
              "images": _RECORD["images"]}
    try:
        with open(os.path.join(_RECORD["out"], "figures.json"), "w") as f:
            json.dump(record, f, indent=1)
    except OSError as e:
        log(f"could not write figures.json: {e}")


def fail(message):
    log(f"FAIL: {message}")
    _write_record("fail", message)
    sys.stdout.flush()
    sys.exit(1)


def skip(message):
    log(f"SKIP: {message}")
    sys.stdout.flush()
    sys.exit(SKIP)


def check(condition, message):
    if not condition:
        fail(message)


def finish():
    log("PASS")
    _write_record("pass")
    sys.stdout.flush()
    sys.exit(0)


def install_addon(zip_path):
    """Installs and enables the Lucent addon from the built zip, into the
    user-scripts folder (BLENDER_USER_SCRIPTS, which run.py points at a fresh
    temporary folder). Returns the imported `lucent` package."""
    if not zip_path or not os.path.isfile(zip_path):
        fail(f"addon zip not found: {zip_path!r} (build it with `make addon`)")
    scripts = bpy.utils.script_path_user()
    if "BLENDER_USER_SCRIPTS" in os.environ:
        check(os.path.realpath(scripts) == os.path.realpath(os.environ["BLENDER_USER_SCRIPTS"]),
              f"Blender's user-scripts folder {scripts} is not BLENDER_USER_SCRIPTS")
    result = bpy.ops.preferences.addon_install(filepath=os.path.abspath(zip_path),
                                               overwrite=True)
    check(result == {'FINISHED'}, f"addon_install returned {result}")
    result = bpy.ops.preferences.addon_enable(module="lucent")
    check(result == {'FINISHED'}, f"addon_enable(lucent) returned {result}")
    import lucent  # noqa: E402 (installed just now)
    where = os.path.realpath(lucent.__file__)
    check(where.startswith(os.path.realpath(scripts)),
          f"lucent was imported from {where}, not from the installed copy in {scripts}")
    check("LUCENT" in {e.bl_idname for e in bpy.types.RenderEngine.__subclasses__()},
          "no RenderEngine with bl_idname LUCENT is registered")
    log(f"addon installed from {zip_path} into {scripts}")
    return lucent


def engine_module():
    import lucent.engine  # noqa: E402
    return lucent.engine


def rss_kib():
    """Resident set size of this Blender process (VmRSS, KiB)."""
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError("no VmRSS in /proc/self/status")


def common_render_settings(sc, width, height):
    """Size, Standard view transform, opaque film, EXR output: the same for
    every engine."""
    r = sc.render
    r.resolution_x = width
    r.resolution_y = height
    r.resolution_percentage = 100
    r.film_transparent = False
    r.use_persistent_data = False
    r.threads_mode = 'FIXED'
    r.threads = 2
    vs = sc.view_settings
    vs.view_transform = 'Standard'
    vs.look = 'None'
    vs.exposure = 0.0
    vs.gamma = 1.0
    for prop in dir(r):
        if prop.startswith("use_stamp") and isinstance(getattr(r, prop), bool):
            setattr(r, prop, False)
    im = r.image_settings
    im.file_format = 'OPEN_EXR'
    im.color_mode = 'RGB'
    im.color_depth = '16'
    im.exr_codec = 'ZIP'


def use_cycles(sc, samples, seed=0):
    """Cycles on the CPU set up as a plain unbiased path tracer (the settings
    of reference/cycles/render_cycles.py: no denoising, box pixel filter, no
    clamping, no filter glossy, fixed seed)."""
    bpy_scene_util.plain_cycles(sc, samples, seed)
    # Cycles 3.x offsets shadow rays of smooth low-poly meshes; a plain path
    # tracer (Lucent) does not.
    for ob in sc.objects:
        for prop in ("shadow_terminator_geometry_offset", "shadow_terminator_offset"):
            if hasattr(ob, prop):
                setattr(ob, prop, 0.0)


def use_lucent(sc, samples, integrator='PATH', seed=0, threads=2):
    """Lucent through the addon's properties (scene.lucent)."""
    sc.render.engine = 'LUCENT'
    p = sc.lucent
    p.samples = samples
    p.integrator = integrator
    p.seed = seed
    p.threads = threads
    p.max_bounces = 16
    p.max_diffuse = 8
    p.max_glossy = 8
    p.max_transmission = 16
    p.max_transparent = 8
    p.clamp_indirect = 0.0


def render_to(path, animation=False):
    """Renders the current scene with its engine (F12, or -a with animation)
    and writes `path` (for an animation, a '#' pattern). Returns the seconds
    the render operator took. Raises RuntimeError when the operator fails."""
    sc = bpy.context.scene
    sc.render.filepath = os.path.abspath(path)
    if os.path.exists(path):
        os.remove(path)
    t0 = time.perf_counter()
    if animation:
        bpy.ops.render.render(animation=True)
    else:
        bpy.ops.render.render(write_still=True)
    return time.perf_counter() - t0


def render_result_pixels():
    """The Combined pass of the last render (Render Result), as a flat list of
    RGBA floats, row 0 at the bottom; None when there is none. It goes through
    a temporary EXR because bpy cannot read Render Result pixels directly."""
    img = bpy.data.images.get("Render Result")
    if img is None:
        return None
    path = os.path.join(bpy.app.tempdir or "/tmp", f"render_result_{os.getpid()}.exr")
    try:
        img.save_render(path)
    except RuntimeError:
        return None
    return read_exr(path, remove=True)


def read_exr(path, remove=False):
    """(width, height, flat RGBA list) of an image file, through bpy."""
    img = bpy.data.images.load(path, check_existing=False)
    try:
        w, h = img.size
        px = list(img.pixels[:])
    finally:
        bpy.data.images.remove(img)
        if remove:
            os.remove(path)
    return w, h, px


def pixel_stats(px):
    """Mean RGB, largest value and the fraction of pixels that are not black
    of a flat RGBA list."""
    n = len(px) // 4
    total = [0.0, 0.0, 0.0]
    lit = 0
    biggest = 0.0
    finite = True
    for i in range(n):
        r, g, b = px[4 * i], px[4 * i + 1], px[4 * i + 2]
        if not (r == r and g == g and b == b) or max(r, g, b) == float("inf"):
            finite = False
            continue
        total[0] += r
        total[1] += g
        total[2] += b
        m = max(r, g, b)
        biggest = max(biggest, m)
        if m > 1e-4:
            lit += 1
    return {"mean": [t / max(n, 1) for t in total], "max": biggest,
            "lit_fraction": lit / max(n, 1), "finite": finite}


def lucent_diff(cli, image, reference, block=4, fail_relative=None, fail_mean_relative=None,
                heatmap=None):
    """Runs `lucent diff image reference --json` and returns (passed, result
    dict). The relative errors take `reference` as the reference."""
    if not cli or not os.path.isfile(cli):
        fail(f"lucent CLI not found: {cli!r}")
    cmd = [cli, "diff", image, reference, "--json", "--block", str(block)]
    if fail_relative is not None:
        cmd += ["--fail-relative", str(fail_relative)]
    if fail_mean_relative is not None:
        cmd += ["--fail-mean-relative", str(fail_mean_relative)]
    if heatmap:
        cmd += ["--heatmap", heatmap]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode not in (0, 1):
        fail(f"{' '.join(cmd)} failed ({proc.returncode}): {proc.stderr.strip()}")
    result = json.loads(proc.stdout)
    return proc.returncode == 0, result


def clear_scene():
    """An empty scene: every object and data-block of the startup file
    removed (not read_factory_settings, which would unregister the addon),
    and a fresh world."""
    sc = bpy.context.scene
    for ob in list(bpy.data.objects):
        bpy.data.objects.remove(ob, do_unlink=True)
    for coll in (bpy.data.meshes, bpy.data.materials, bpy.data.lights, bpy.data.cameras,
                 bpy.data.images, bpy.data.textures, bpy.data.worlds, bpy.data.node_groups):
        for block in list(coll):
            if block.name != "Render Result":
                coll.remove(block)
    for coll in list(bpy.data.collections):
        bpy.data.collections.remove(coll)
    sc.world = bpy.data.worlds.new("World")
    sc.frame_start = sc.frame_end = sc.frame_current = 1
    return sc
