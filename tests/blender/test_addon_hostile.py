"""ctest blender.addon_hostile: hostile scenes through the addon in ONE headless
Blender, which must survive them all and say clearly what was wrong.

Outside Blender (what ctest runs) this script starts Blender on itself
through run.py, echoes its output, and fails unless Blender exited 0 AND
every case of CASES printed its "HOSTILE <name>: PASS" line: a crash (a
signal, an abort, an OOM kill), a hang (run.py's timeout) or a case that
never reported is a failure, whatever the cases printed before.

Inside Blender (--inside) each case builds a scene from an empty one and
renders it twice: the F12 path (bpy.ops.render.render, the engine's
render()) and the viewport path (lucent.viewport.ViewportSession headless:
sync, set_view, wait, latest; what view_update and view_draw call). The
messages are the engine's report path: last_render_info()['warnings'] (each
was also self.report({'WARNING'})) and the render operator's RuntimeError
(self.report({'ERROR'})). A case states the status it expects (OK: the
render completes, every pixel is finite; ERROR: the operator fails and
writes no image), the words its messages must contain (what was wrong and
where: the image, object, material, light or camera's name), and whether
the image must show something. The viewport must raise nothing but a
LucentError (and that only where F12 fails too, or where Blender's own
projection of the camera is all zeros), give finite pixels, and its
warnings must name the same culprits. The EDIT case edits a live viewport
scene into hostile states and back through depsgraph_update_post. After the
last case the library's live objects (lucent_live_counts) must all be 0:
failed renders and closed viewport sessions release what they made.

  python3 test_addon_hostile.py --blender B --zip Z --out DIR [--timeout S]
      [--only case,case]
"""

import os
import struct
import subprocess
import sys
import time
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
SKIP = 77

# (name, expected status, words every one of which (or one of a tuple of
# alternatives) must appear in the messages, case-insensitive; lit: the
# image must not be black). The builders are CASE_<name> below.
CASES = [
    ("tex_garbage", "OK", ["TexGarbage", "garbage.png", "could not be used"], True),
    ("tex_truncated_png", "OK", ["TexTrunc", "truncated"], True),
    ("tex_zero_size", "OK", ["TexEmpty", "empty.png", ("empty", "not a png")], True),
    ("tex_1x1", "OK", [], True),
    ("tex_huge_header", "OK", ["TexHuge", "huge.png", ("promises", "limit", "too large")], True),
    ("tex_missing", "OK", ["TexMissing", "missing"], True),
    ("tex_missing_channel", "OK", ["TexMissingRough", "missing"], True),
    ("tex_garbage_channel", "OK", ["TexGarbageRough", ("no pixels", "could not be read")], True),
    ("tex_wide_channel", "OK", ["TexWide", "70000 x 1", "larger"], True),
    ("tex_packed_garbage", "OK", ["TexPacked", ("no pixels", "could not be read")], True),
    ("tex_packed_empty", "OK", ["TexPackedEmpty", ("no pixels", "could not be read")], True),
    ("tex_no_filepath", "OK", ["TexNoPath", "no file path"], True),
    ("world_env_garbage", "OK", ["World", "EnvGarbage"], True),
    ("world_bad_values", "OK", ["World", "BadWorld", "Strength"], True),
    ("obj_other_geometry", "OK", ["NoHair"], True),
    ("mesh_zero_area", "OK", [], True),
    ("mesh_one_point", "OK", [], True),
    ("mesh_nan", "OK", ["NanMesh", ("not finite", "nan")], True),
    ("mesh_inf", "OK", ["InfMesh", ("not finite", "inf")], True),
    ("mesh_huge_coords", "OK", [], True),
    ("mesh_flt_max", "OK", [], True),
    ("mesh_nan_uv", "OK", ["NanUV", "not finite", "without its UV map"], True),
    ("mesh_loose_only", "OK", [], True),
    ("mesh_ngon_repeated", "OK", [], True),
    ("mesh_no_faces", "OK", [], True),
    ("mesh_nonmanifold", "OK", [], True),
    ("mesh_material_index", "OK", [], True),
    ("obj_scale_zero", "OK", ["Flat0", "scale"], True),
    ("scene_empty", "ERROR", ["no camera"], False),  # Blender's own refusal
    ("scene_no_lights_no_world", "OK", [], False),
    ("cam_clip_equal", "ERROR", ["ClipCam", "clip"], False),
    ("cam_ortho_zero", "ERROR", ["OrthoCam", "ortho"], False),
    ("cam_extreme", "OK", [], False),
    ("mat_reroute_cycle", "OK", ["LoopMat", "Base Color"], True),
    ("mat_broken_links", "OK", ["BrokenMat", "invalid link", "no image", "ColourOut"], True),
    ("mat_bad_values", "OK", ["BadValues", ("ior", "roughness")], True),
    ("light_bad_values", "OK", ["BadSpot", "BadArea"], True),
    ("render_1x1", "OK", [], False),
    # The viewport while the user edits a sane scene into hostile states and back.
    ("viewport_edits", "EDIT", ["EditMesh", "EditMat", "EditLamp", "EditCube"], True),
    ("sane_after_all", "OK", [], True),
]


def selected(only):
    names = [n for n in only.split(",") if n]
    unknown = set(names) - {c[0] for c in CASES}
    if unknown:
        raise SystemExit(f"unknown cases: {', '.join(sorted(unknown))}")
    return [c for c in CASES if not names or c[0] in names]


# ------------------------------------------------------------------ outside Blender

def outside(argv):
    import argparse
    ap = argparse.ArgumentParser()
    ap.add_argument("--blender", default="blender")
    ap.add_argument("--zip", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--timeout", type=float, default=280)
    ap.add_argument("--only", default="", help="comma-separated case names (debugging)")
    args = ap.parse_args(argv)
    cases = selected(args.only)
    cmd = [sys.executable, os.path.join(HERE, "run.py"), "--blender", args.blender,
           "--timeout", str(args.timeout), os.path.abspath(__file__), "--",
           "--inside", "--zip", args.zip, "--out", args.out, "--only", args.only]
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            errors="replace")
    lines = []
    for line in proc.stdout:
        sys.stdout.write(line)
        lines.append(line.rstrip("\n"))
    rc = proc.wait()
    seconds = time.perf_counter() - t0
    if rc == SKIP:
        return SKIP
    results = {}
    for line in lines:
        if line.startswith("HOSTILE ") and ": " in line:
            name, _, rest = line[len("HOSTILE "):].partition(": ")
            results[name] = rest
    problems = []
    if rc != 0:
        problems.append(f"Blender exited with {rc} (a crash, a timeout or a failed case)")
    for name, _, _, _ in cases:
        if name not in results:
            problems.append(f"case {name} never reported (Blender died or hung before it?)")
        elif not results[name].startswith("PASS"):
            problems.append(f"case {name}: {results[name]}")
    print(f"FIGURE addon_hostile.cases: {len(cases)}")
    print(f"FIGURE addon_hostile.seconds: {seconds:.1f}")
    if problems:
        for p in problems:
            print(f"FAIL: {p}")
        return 1
    print(f"PASS: {len(cases)} hostile cases, Blender exited 0 ({seconds:.1f} s)")
    return 0


if "--inside" not in sys.argv:
    sys.exit(outside(sys.argv[1:]))


# ------------------------------------------------------------------ inside Blender

sys.path.insert(0, HERE)
import bpy  # noqa: E402
import mathutils  # noqa: E402

import harness  # noqa: E402
sys.path.insert(0, os.path.join(HERE, "..", "..", "reference"))
from bpy_scene_util import camera, principled  # noqa: E402

ARGS = harness.parse_args(lambda ap: (ap.add_argument("--inside", action="store_true"),
                                       ap.add_argument("--only", default="")))
DATA = os.path.join(ARGS.out, "data")


import hostile_scenes  # noqa: E402
from hostile_scenes import (  # noqa: E402
    HEIGHT, WIDTH, _principled_of, base, cube, ground, light, mesh_object)
hostile_scenes.DATA = DATA


# --- running a case ---

def _finite(px):
    return all(v == v and abs(v) != float("inf") for v in px)


def _view(sc, depsgraph):
    if sc.camera is not None:
        cam = sc.camera.evaluated_get(depsgraph)
        view = cam.matrix_world.inverted()
        proj = cam.calc_matrix_camera(depsgraph, x=WIDTH, y=HEIGHT)
    else:
        view = mathutils.Matrix.Translation((0, 0, -6))
        proj = mathutils.Matrix(((1.5, 0, 0, 0), (0, 2, 0, 0), (0, 0, -1, -0.2), (0, 0, -1, 0)))
    return view, proj


def viewport(lucent, sc):
    """The viewport path headless: (error text or None, pixels or None,
    whether Blender's own projection matrix is degenerate, its warnings)."""
    from lucent import capi, library, viewport as vp
    depsgraph = bpy.context.evaluated_depsgraph_get()
    session = vp.ViewportSession(library.get())
    degenerate = False
    try:
        session.sync(depsgraph)
        view, proj = _view(sc, depsgraph)
        degenerate = not any(float(x) for row in proj for x in row)
        session.set_view(view, proj, WIDTH, HEIGHT)
        session.wait(30.0)
        latest = session.latest()
        return None, (latest[3] if latest is not None else None), degenerate, session.warnings
    except capi.LucentError as e:
        return str(e), None, degenerate, session.warnings
    finally:
        session.close()


def _missing(words, messages):
    """The words (or alternatives, joined by ' or ') no message contains."""
    text = " | ".join(messages).lower()
    out = []
    for w in words:
        alts = w if isinstance(w, tuple) else (w,)
        if not any(a.lower() in text for a in alts):
            out.append(" or ".join(alts))
    return out


def run_case(lucent, name, status, words, lit):
    engine = lucent.engine
    getattr(hostile_scenes, "CASE_" + name)()
    sc = bpy.context.scene
    bpy.context.view_layer.update()
    out = os.path.join(ARGS.out, f"{name}.exr")
    # Blender may refuse before the engine runs (no camera): no stale summary.
    engine._set_info(status=None, warnings=[])
    error = None
    t0 = time.perf_counter()
    try:
        harness.render_to(out)
    except RuntimeError as e:
        error = str(e).strip()
    seconds = time.perf_counter() - t0
    info = engine.last_render_info()
    messages = list(info.get("warnings", [])) + ([error] if error else [])
    for m in messages:
        harness.log(f"{name}: message: {m}")
    problems = []
    got = "ERROR" if error else info.get("status")
    if got != status:
        problems.append(f"status {got}, expected {status} (error {error!r})")
    for alts in _missing(words, messages):
        problems.append(f"no message names {alts!r}")
    if status == "OK" and got == "OK":
        if not os.path.isfile(out):
            problems.append("no image written")
        else:
            _, _, px = harness.read_exr(out)
            if not _finite(px):
                problems.append("NaN or Inf pixels")
            elif lit and harness.pixel_stats(px)["lit_fraction"] < 0.2:
                problems.append(f"the image is black: {harness.pixel_stats(px)}")
    if status == "ERROR" and os.path.exists(out):
        problems.append("an image was written although the render failed")
    # The viewport path on the same scene.
    try:
        v_error, v_px, degenerate, v_warnings = viewport(lucent, sc)
        missing = _missing(words, list(v_warnings)) if status == "OK" else []
        if missing:
            problems.append(f"the viewport's warnings name no {' / '.join(missing)}")
        if v_error is not None:
            harness.log(f"{name}: viewport: {v_error}")
            # Blender itself gives an all-zero projection for a camera it
            # cannot project (shift 1e9): the viewport may only refuse it.
            if status == "OK" and not (degenerate and "projection" in v_error):
                problems.append(f"the viewport failed where F12 renders: {v_error}")
        elif v_px is None:
            problems.append("the viewport gave no pixels")
        elif not _finite(v_px):
            problems.append("the viewport gave NaN or Inf pixels")
    except Exception as e:  # noqa: BLE001 (anything else escaping is the finding)
        import traceback
        traceback.print_exc()
        problems.append(f"the viewport raised {type(e).__name__}: {e}")
    first = messages[0] if messages else "(no message)"
    if problems:
        print(f"HOSTILE {name}: FAIL {'; '.join(problems)}", flush=True)
        return False
    print(f"HOSTILE {name}: PASS {got} {seconds:.2f} s; {len(messages)} message(s); "
          f"first: {first}", flush=True)
    return True


def _set_co(ob, index, value):
    co = [0.0] * (3 * len(ob.data.vertices))
    ob.data.vertices.foreach_get("co", co)
    co[3 * index] = value
    ob.data.vertices.foreach_set("co", co)
    ob.data.update()


def run_edit_case(lucent, name, words):
    """A viewport session on a sane scene; through depsgraph_update_post (what
    view_update gets) a vertex becomes NaN, the material's values NaN and 0,
    the lamp's radius NaN, the cube's scale 0, then all is put right. After
    each edit: nothing raised, finite pixels; at the end the scene is whole
    again (3 instances, 1 light) and the warnings named each culprit."""
    from lucent import library, viewport as vp
    base(lamp=False)
    ground()
    mat = principled("EditMat", (0.3, 0.6, 0.3))
    tri = mesh_object("EditMesh", [(-1, 0, 0.5), (1, 0, 0.5), (0, 0, 1.8)], [(0, 1, 2)],
                      material=mat)
    box = cube("EditCube", loc=(1.5, 0, 0.5))
    lamp = light("EditLamp", 'POINT', (-2.0, -2.0, 3.0), 800.0, shadow_soft_size=0.1)
    bpy.context.view_layer.update()
    sc = bpy.context.scene
    session = vp.ViewportSession(library.get())
    raised, problems = [], []

    def on_update(scene, depsgraph):
        try:
            session.sync(depsgraph)
        except Exception as e:  # noqa: BLE001 (Blender would only print it)
            raised.append(f"{type(e).__name__}: {e}")

    p = _principled_of(mat)
    steps = [
        ("a vertex became NaN", lambda: _set_co(tri, 2, float("nan"))),
        ("Roughness became NaN, IOR 0", lambda: (
            p.inputs["Roughness"].__setattr__("default_value", float("nan")),
            p.inputs["IOR"].__setattr__("default_value", 0.0))),
        ("the lamp's radius became NaN",
         lambda: setattr(lamp.data, "shadow_soft_size", float("nan"))),
        ("the cube was scaled to 0", lambda: setattr(box, "scale", (0.0, 0.0, 0.0))),
        ("all was put right", lambda: (
            _set_co(tri, 2, 0.0), p.inputs["Roughness"].__setattr__("default_value", 0.5),
            p.inputs["IOR"].__setattr__("default_value", 1.45),
            setattr(lamp.data, "shadow_soft_size", 0.1), setattr(box, "scale", (1, 1, 1)))),
    ]
    t0 = time.perf_counter()
    try:
        dg = bpy.context.evaluated_depsgraph_get()
        session.sync(dg)
        view, proj = _view(sc, dg)
        session.set_view(view, proj, WIDTH, HEIGHT)
        session.wait(30.0)
        bpy.app.handlers.depsgraph_update_post.append(on_update)
        for label, edit in steps:
            edit()
            bpy.context.view_layer.update()
            session.wait(30.0)
            latest = session.latest()
            if raised:
                problems.append(f"after {label} the sync raised {raised}")
                raised.clear()
            if latest is None or not _finite(latest[3]):
                problems.append(f"after {label}: no pixels or NaN pixels")
        latest = session.latest()
        if latest is not None and harness.pixel_stats(latest[3])["lit_fraction"] < 0.2:
            problems.append("the viewport image is black after all was put right")
        n_inst, n_lights = len(session.syncer.instances), len(session.syncer.lights)
        if (n_inst, n_lights) != (3, 1):
            problems.append(f"after all was put right: {n_inst} instances and {n_lights} "
                            f"lights, expected 3 and 1")
    finally:
        if on_update in bpy.app.handlers.depsgraph_update_post:
            bpy.app.handlers.depsgraph_update_post.remove(on_update)
        session.close()
    messages = session.warnings.list()
    for m in messages:
        harness.log(f"{name}: message: {m}")
    for alts in _missing(words, messages):
        problems.append(f"no warning names {alts!r}")
    if problems:
        print(f"HOSTILE {name}: FAIL {'; '.join(problems)}", flush=True)
        return False
    print(f"HOSTILE {name}: PASS {len(steps)} edits {time.perf_counter() - t0:.2f} s; "
          f"{len(messages)} message(s); first: {messages[0] if messages else '(none)'}",
          flush=True)
    return True


def main():
    os.makedirs(DATA, exist_ok=True)
    lucent = harness.install_addon(ARGS.zip)
    import lucent.engine  # noqa: F401 (installed just now)
    t0 = time.perf_counter()
    failed = []
    cases = selected(ARGS.only)
    for name, status, words, lit in cases:
        try:
            if status == "EDIT":
                ok = run_edit_case(lucent, name, words)
            else:
                ok = run_case(lucent, name, status, words, lit)
        except Exception as e:  # noqa: BLE001 (a broken case must not hide the others)
            import traceback
            traceback.print_exc()
            print(f"HOSTILE {name}: FAIL the case raised {type(e).__name__}: {e}", flush=True)
            ok = False
        if not ok:
            failed.append(name)
    harness.figure("addon_hostile.inside_seconds", f"{time.perf_counter() - t0:.1f}")
    # Every case, failed renders and viewport sessions included, released what
    # it made in the library (render threads end within ~100 ms of a cancel).
    from lucent import library
    t_live = time.monotonic()
    live = library.get().live_counts()
    while live["renders"] and time.monotonic() - t_live < 5.0:
        time.sleep(0.02)
        live = library.get().live_counts()
    harness.figure("addon_hostile.live_objects_after_all_cases", str(live))
    if any(live.values()):
        failed.append(f"(the library still holds {live} after the cases)")
    if failed:
        harness.fail(f"{len(failed)} of {len(cases)} cases failed: {', '.join(failed)}")
    harness.finish()


main()
