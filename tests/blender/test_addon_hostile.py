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
scene into hostile states and back through depsgraph_update_post.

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

WIDTH, HEIGHT = 48, 36
ARGS = harness.parse_args(lambda ap: (ap.add_argument("--inside", action="store_true"),
                                       ap.add_argument("--only", default="")))
DATA = os.path.join(ARGS.out, "data")


def write(name, data):
    path = os.path.join(DATA, name)
    with open(path, "wb") as f:
        f.write(data)
    return path


def png_bytes(w, h, rgb=(200, 120, 40)):
    """A valid 8-bit RGB PNG (written here: Blender's saver is not needed)."""
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(
            ">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    raw = b"".join(b"\0" + bytes(rgb) * w for _ in range(h))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def forged_png(w, h):
    """A PNG whose header (with a correct CRC) promises w x h RGBA and whose
    data is a few bytes."""
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(
            ">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(b"\0" * 64)) + chunk(b"IEND", b""))


def garbage(n, seed=7):
    x, out = seed, bytearray()
    for _ in range(n):
        x = (1103515245 * x + 12345) & 0x7FFFFFFF
        out.append(x >> 16 & 0xFF)
    return bytes(out)


# --- scene building blocks ---

def base(world=True, cam=True, lamp=True):
    sc = harness.clear_scene()
    harness.common_render_settings(sc, WIDTH, HEIGHT)
    harness.use_lucent(sc, 4, 'PATH')
    sc.render.image_settings.color_depth = '32'
    if world:
        w = sc.world
        w.use_nodes = True
        w.node_tree.nodes["Background"].inputs["Color"].default_value = (0.2, 0.2, 0.25, 1.0)
    else:
        sc.world = None
    if cam:
        camera((0.0, -5.0, 2.0), (0.0, 0.0, 0.3), lens=35)
    if lamp:
        light("Lamp", 'POINT', (2.0, -3.0, 4.0), 800.0)
    return sc


def light(name, kind, loc, power, **attrs):
    data = bpy.data.lights.new(name, kind)
    data.energy = power
    for k, v in attrs.items():
        setattr(data, k, v)
    ob = bpy.data.objects.new(name, data)
    ob.location = loc
    bpy.context.scene.collection.objects.link(ob)
    return ob


def mesh_object(name, verts, faces=(), edges=(), material=None, loc=(0, 0, 0)):
    me = bpy.data.meshes.new(name + "_mesh")
    me.from_pydata([tuple(v) for v in verts], list(edges), [tuple(f) for f in faces])
    ob = bpy.data.objects.new(name, me)
    ob.location = loc
    bpy.context.scene.collection.objects.link(ob)
    if material is not None:
        me.materials.append(material)
    return ob


def cube(name="Cube", material=None, loc=(0, 0, 0.5), size=1.0):
    bpy.ops.mesh.primitive_cube_add(location=loc, size=size)
    ob = bpy.context.active_object
    ob.name = name
    if material is not None:
        ob.data.materials.append(material)
    return ob


def ground(material=None):
    bpy.ops.mesh.primitive_plane_add(size=8)
    ob = bpy.context.active_object
    ob.name = "Ground"
    ob.data.materials.append(material or principled("GroundMat", (0.6, 0.6, 0.6)))
    return ob


def image_material(mat_name, image, into="Base Color"):
    """A Principled material with `image` driving `into` (Base Color directly,
    Roughness through Separate RGB: the addon then reads Blender's pixels)."""
    m = principled(mat_name, (0.7, 0.7, 0.7))
    nt = m.node_tree
    p = nt.nodes["Principled BSDF"]
    tex = nt.nodes.new("ShaderNodeTexImage")
    tex.image = image
    if into == "Base Color":
        nt.links.new(tex.outputs["Color"], p.inputs["Base Color"])
    else:
        sep = nt.nodes.new("ShaderNodeSeparateColor")
        nt.links.new(tex.outputs["Color"], sep.inputs[0])
        nt.links.new(sep.outputs["Red"], p.inputs[into])
    return m


def textured(image_name, path, into="Base Color"):
    base()
    ground()
    img = bpy.data.images.load(path, check_existing=False)
    img.name = image_name
    cube("TexCube", image_material(image_name + "Mat", img, into))
    return img


# --- the cases ---

def CASE_tex_garbage():
    textured("TexGarbage", write("garbage.png", garbage(4096)))


def CASE_tex_truncated_png():
    good = png_bytes(64, 64)
    textured("TexTrunc", write("truncated.png", good[:len(good) * 2 // 5]))


def CASE_tex_zero_size():
    textured("TexEmpty", write("empty.png", b""))


def CASE_tex_1x1():
    textured("Tex1x1", write("one.png", png_bytes(1, 1)))


def CASE_tex_huge_header():
    textured("TexHuge", write("huge.png", forged_png(60000, 60000)))


def CASE_tex_missing():
    img = textured("TexMissing", write("soon_gone.png", png_bytes(4, 4)))
    img.filepath = os.path.join(DATA, "does_not_exist", "nothing.png")


def CASE_tex_missing_channel():
    img = textured("TexMissingRough", write("soon_gone2.png", png_bytes(4, 4)), "Roughness")
    img.filepath = os.path.join(DATA, "does_not_exist", "nothing.png")


def CASE_tex_garbage_channel():
    textured("TexGarbageRough", write("garbage2.png", garbage(4096, seed=11)), "Roughness")


def CASE_tex_wide_channel():
    # Through Blender's pixels (Separate Color): wider than the ABI's 65536.
    textured("TexWide", write("wide.png", png_bytes(70000, 1)), "Roughness")


def _packed(name, data):
    """An image packed into the .blend with `data` as its file (Blender keeps
    its last pixels when a loaded image is repacked, so it starts empty)."""
    base()
    ground()
    img = bpy.data.images.new(name, 8, 8)
    img.source = 'FILE'
    img.filepath = os.path.join(DATA, name + ".png")  # never written
    img.pack(data=data, data_len=len(data))
    img.reload()
    cube("TexCube", image_material(name + "Mat", img))


def CASE_tex_packed_garbage():
    _packed("TexPacked", garbage(300, seed=3))


def CASE_tex_packed_empty():
    _packed("TexPackedEmpty", b"")


def CASE_tex_no_filepath():
    img = textured("TexNoPath", write("no_path.png", png_bytes(4, 4)))
    img.filepath = ""


def CASE_world_env_garbage():
    sc = base()
    ground()
    cube()
    nt = sc.world.node_tree
    env = nt.nodes.new("ShaderNodeTexEnvironment")
    env.image = bpy.data.images.load(write("env.hdr", garbage(2048, seed=5)), check_existing=False)
    env.image.name = "EnvGarbage"
    nt.links.new(env.outputs["Color"], nt.nodes["Background"].inputs["Color"])


def CASE_world_bad_values():
    sc = base()
    ground()
    cube()
    sc.world.name = "BadWorld"
    bg = sc.world.node_tree.nodes["Background"]
    bg.inputs["Strength"].default_value = float("nan")
    bg.inputs["Color"].default_value = (float("inf"), -1.0, 0.2, 1.0)


def CASE_obj_other_geometry():
    """Geometry that is not a mesh and has no surface: an empty text, a curve
    with no points, an empty metaball, a hair-curves object with no curves."""
    base()
    ground()
    cube()
    col = bpy.context.scene.collection
    font = bpy.data.curves.new("EmptyText", 'FONT')
    font.body = ""
    col.objects.link(bpy.data.objects.new("EmptyText", font))
    curve = bpy.data.curves.new("NoPoints", 'CURVE')
    curve.splines.new('BEZIER')
    curve.bevel_depth = 0.1
    col.objects.link(bpy.data.objects.new("NoPoints", curve))
    col.objects.link(bpy.data.objects.new("EmptyBall", bpy.data.metaballs.new("EmptyBall")))
    if hasattr(bpy.data, "hair_curves"):
        col.objects.link(bpy.data.objects.new("NoHair", bpy.data.hair_curves.new("NoHair")))


def CASE_mesh_zero_area():
    base()
    ground()
    mesh_object("Sliver", [(0, 0, 1), (1, 0, 1), (2, 0, 1), (0, 0, 2), (0, 0, 2), (0, 0, 2)],
                [(0, 1, 2), (3, 4, 5), (0, 0, 1)])


def CASE_mesh_one_point():
    base()
    ground()
    ob = mesh_object("Point", [(0.3, 0.1, 1.0)] * 8, [(0, 1, 2), (2, 3, 4, 5), (5, 6, 7)])
    for poly in ob.data.polygons:  # smooth: zero-length vertex normals too
        poly.use_smooth = True


def _poison(name, value):
    base()
    ground()
    ob = mesh_object(name, [(-1, 0, 1), (1, 0, 1), (0, 0, 2), (0, 0, 3), (1, 0, 3)],
                     [(0, 1, 2), (2, 3, 4)])
    co = [0.0] * 15
    ob.data.vertices.foreach_get("co", co)
    co[9] = value  # vertex 3's x
    ob.data.vertices.foreach_set("co", co)
    ob.data.update()


def CASE_mesh_nan():
    _poison("NanMesh", float("nan"))


def CASE_mesh_inf():
    _poison("InfMesh", float("inf"))


def CASE_mesh_huge_coords():
    base()
    ground()
    mesh_object("Huge", [(-1e30, 5, 0), (1e30, 5, 0), (0, 5, 1e30)], [(0, 1, 2)])
    mesh_object("Far", [(1e30, 1e30, 1e30), (1e30 + 1e24, 1e30, 1e30), (1e30, 1e30, 2e30)],
                [(0, 1, 2)])


def CASE_mesh_flt_max():
    base()
    ground()
    ob = mesh_object("FltMax", [(0, 5, 0), (1, 5, 0), (0, 5, 1), (2, 5, 2)], [(0, 1, 2), (1, 2, 3)])
    ob.data.vertices[3].co = (float("inf"), float("-inf"), float("inf"))  # Blender: +-FLT_MAX
    for poly in ob.data.polygons:
        poly.use_smooth = True


def CASE_mesh_nan_uv():
    textured("NanUVImage", write("uv.png", png_bytes(4, 4)))
    ob = bpy.data.objects["TexCube"]
    ob.name = "NanUV"
    uv = ob.data.uv_layers.active.data
    vals = [0.0] * (2 * len(uv))
    uv.foreach_get("uv", vals)
    vals[5] = float("nan")
    uv.foreach_set("uv", vals)


def CASE_mesh_loose_only():
    base()
    ground()
    mesh_object("Loose", [(0, 0, 1), (1, 0, 1), (1, 1, 1), (5, 5, 5)], edges=[(0, 1), (1, 2)])


def CASE_mesh_ngon_repeated():
    base()
    ground()
    mesh_object("Ngon", [(-1, 0, 0.5), (1, 0, 0.5), (1, 0, 1.5), (-1, 0, 1.5)],
                [(0, 1, 1, 2, 3), (0, 2, 0, 3)])


def CASE_mesh_no_faces():
    base()
    ground()
    mesh_object("Verts", [(0, 0, 1), (1, 0, 1)])
    mesh_object("Nothing", [])


def CASE_mesh_nonmanifold():
    base()
    ground()
    # Three faces on one edge, a bow tie through one vertex, a flipped face.
    mesh_object("Fin", [(0, 0, 0.5), (0, 0, 1.5), (1, 0, 1), (-1, 0, 1), (0, 1, 1),
                        (1, 1, 2), (1, -1, 2), (-1, 1, 0.2)],
                [(0, 1, 2), (0, 1, 3), (1, 0, 4), (1, 5, 6), (1, 7, 3), (1, 3, 7)])


def CASE_mesh_material_index():
    base()
    ground()
    ob = cube("Slots", principled("SlotA", (0.8, 0.1, 0.1)))
    ob.data.materials.append(principled("SlotB", (0.1, 0.8, 0.1)))
    idx = [9, -3, 1, 0, 200, 1]
    ob.data.polygons.foreach_set("material_index", idx)
    ob.data.update()


def CASE_obj_scale_zero():
    base()
    ground()
    cube("Flat0").scale = (0.0, 0.0, 0.0)
    cube("FlatZ", loc=(1.5, 0, 0.5)).scale = (1.0, 1.0, 0.0)


def CASE_scene_empty():
    base(world=False, cam=False, lamp=False)


def CASE_scene_no_lights_no_world():
    base(world=False, lamp=False)
    ground()
    cube()


def CASE_cam_clip_equal():
    sc = base()
    ground()
    sc.camera.name = "ClipCam"
    sc.camera.data.clip_start = 0.0  # Blender clamps both to 1e-6
    sc.camera.data.clip_end = 0.0


def CASE_cam_ortho_zero():
    sc = base()
    ground()
    sc.camera.name = "OrthoCam"
    sc.camera.data.type = 'ORTHO'
    sc.camera.data.ortho_scale = 0.0


def CASE_cam_extreme():
    sc = base()
    ground()
    c = sc.camera.data
    c.lens = 1e9
    c.sensor_width = 1e9
    c.sensor_height = 1.0
    c.sensor_fit = 'VERTICAL'
    c.shift_x = 1e9
    c.clip_end = 1e30
    c.dof.use_dof = True
    c.dof.aperture_fstop = 1e-6
    c.dof.focus_distance = 0.0


def _principled_of(mat):
    return mat.node_tree.nodes["Principled BSDF"]


def CASE_mat_reroute_cycle():
    base()
    ground()
    m = principled("LoopMat", (0.2, 0.5, 0.9))
    nt = m.node_tree
    r1, r2 = nt.nodes.new("NodeReroute"), nt.nodes.new("NodeReroute")
    nt.links.new(r1.outputs[0], r2.inputs[0])
    nt.links.new(r2.outputs[0], r1.inputs[0])
    nt.links.new(r2.outputs[0], _principled_of(m).inputs["Base Color"])
    # A mix shader fed by itself.
    mix = nt.nodes.new("ShaderNodeMixShader")
    nt.links.new(mix.outputs[0], mix.inputs[1])
    cube("LoopCube", m)
    cube("MixCube", bpy.data.materials.new("MixLoop"), loc=(1.5, 0, 0.5))
    ml = bpy.data.materials["MixLoop"]
    ml.use_nodes = True
    nt2 = ml.node_tree
    mix2 = nt2.nodes.new("ShaderNodeMixShader")
    nt2.links.new(mix2.outputs[0], mix2.inputs[1])
    nt2.links.new(mix2.outputs[0], nt2.nodes["Material Output"].inputs["Surface"])


def CASE_mat_broken_links():
    base()
    ground()
    m = principled("BrokenMat", (0.9, 0.6, 0.1))
    nt = m.node_tree
    p = _principled_of(m)
    group = nt.nodes.new("ShaderNodeGroup")  # a group node with no tree
    script = nt.nodes.new("ShaderNodeScript")  # OSL: not supported
    script.mode = 'EXTERNAL'
    script.filepath = "/nonexistent/shader.osl"
    diffuse = nt.nodes.new("ShaderNodeBsdfDiffuse")
    nt.links.new(diffuse.outputs[0], p.inputs["Base Color"])  # shader -> colour: invalid
    if group.outputs:
        nt.links.new(group.outputs[0], p.inputs["Roughness"])
    if script.outputs:
        nt.links.new(script.outputs[0], p.inputs["Metallic"])
    tex = nt.nodes.new("ShaderNodeTexImage")  # an image node with no image
    nt.links.new(tex.outputs["Color"], p.inputs["Emission"])
    normal = nt.nodes.new("ShaderNodeNormalMap")  # a normal map with nothing in it
    nt.links.new(normal.outputs[0], p.inputs["Normal"])
    out = nt.nodes["Material Output"]
    out2 = nt.nodes.new("ShaderNodeOutputMaterial")  # two outputs, the second unlinked
    out2.is_active_output = False
    out.is_active_output = True
    cube("BrokenCube", m)
    # A material whose output is fed by a colour (not a shader).
    m2 = bpy.data.materials.new("ColourOut")
    m2.use_nodes = True
    rgb = m2.node_tree.nodes.new("ShaderNodeRGB")
    m2.node_tree.links.new(rgb.outputs[0], m2.node_tree.nodes["Material Output"].inputs["Surface"])
    cube("ColourCube", m2, loc=(1.5, 0, 0.5))


def CASE_mat_bad_values():
    base()
    ground()
    m = principled("BadValues", (0.5, 0.5, 0.5))
    p = _principled_of(m)
    p.inputs["IOR"].default_value = 0.0
    p.inputs["Roughness"].default_value = float("nan")
    p.inputs["Specular"].default_value = -1.0
    p.inputs["Emission Strength"].default_value = -5.0
    p.inputs["Base Color"].default_value = (0.5, float("nan"), 0.5, 1.0)
    p.inputs["Metallic"].default_value = float("inf")
    cube("BadCube", m)


def CASE_light_bad_values():
    base()
    ground()
    cube()
    light("BadSpot", 'SPOT', (0, -2, 3), 500.0, spot_size=float("nan"),
          shadow_soft_size=float("nan"))
    light("BadArea", 'AREA', (0, 0, 3), 500.0, size=float("nan"))
    light("BadSun", 'SUN', (0, 0, 3), float("inf"), angle=float("nan"))


def CASE_render_1x1():
    sc = base()
    ground()
    sc.render.resolution_x = 1
    sc.render.resolution_y = 1


def CASE_sane_after_all():
    base()
    ground()
    cube()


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
    globals()["CASE_" + name]()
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
    if failed:
        harness.fail(f"{len(failed)} of {len(cases)} cases failed: {', '.join(failed)}")
    harness.finish()


main()
