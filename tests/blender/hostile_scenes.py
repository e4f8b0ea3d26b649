"""The scene builders of blender.addon_hostile (test_addon_hostile.py): each
CASE_<name>() builds one hostile scene from an empty one, inside Blender.
The running script sets DATA (the folder for the files the cases write)
before it calls any of them."""

import os
import struct
import zlib

import bpy
import mathutils  # noqa: F401 (cases may use it)

import harness
from bpy_scene_util import camera, principled  # noqa: F401

WIDTH, HEIGHT = 48, 36
DATA = None  # set by test_addon_hostile.py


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
