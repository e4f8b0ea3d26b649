# Builds the five Cycles reference scenes in bpy and exports each with the
# glTF exporter bundled with Blender 3.4.1 (io_scene_gltf2), plus the sky HDR
# and the sidecar scenes.json (what glTF cannot say: environment, render size,
# sample counts, light radii).
#
# Run (regenerate.sh does this):
#   blender -b --factory-startup --python reference/cycles/make_scenes.py -- OUTDIR [SCENE...]
# Writes OUTDIR/scenes/<scene>.glb, OUTDIR/scenes/sky.hdr and OUTDIR/scenes.json.
#
# Everything is built from factory settings with fixed numbers; meshes get a
# canonical face order (some Blender primitives are built by threaded code)
# so the exported files are byte-for-byte repeatable.

import json
import math
import os
import sys
import tempfile

import bpy
import mathutils

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from bpy_scene_util import camera, canonical_face_order, principled  # noqa: E402

# Blender takes its Python prefix from the first python3 on PATH; under pyenv
# that one lacks the Debian numpy the glTF add-on needs, so fall back to it.
try:
    import numpy  # noqa: F401
except ImportError:
    sys.path.append("/usr/lib/python3/dist-packages")
    import numpy  # noqa: F401

WIDTH, HEIGHT = 200, 150

# --------------------------------------------------------------------------- helpers


def reset():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    sc = bpy.context.scene
    for ob in list(bpy.data.objects):
        bpy.data.objects.remove(ob, do_unlink=True)
    sc.render.engine = 'CYCLES'
    sc.render.resolution_x = WIDTH
    sc.render.resolution_y = HEIGHT
    sc.render.resolution_percentage = 100
    return sc


def add(op, name, loc=(0, 0, 0), rot=(0, 0, 0), scale=(1, 1, 1), smooth=False, **kw):
    op(location=loc, rotation=rot, **kw)
    ob = bpy.context.active_object
    ob.name = name
    ob.data.name = name + "_mesh"
    canonical_face_order(ob.data)
    if smooth:
        for p in ob.data.polygons:
            p.use_smooth = True
    ob.scale = scale
    return ob


def quad(name, corners):
    """A one-face mesh from four corners (counter-clockwise seen from its front)."""
    me = bpy.data.meshes.new(name + "_mesh")
    me.from_pydata([tuple(c) for c in corners], [], [(0, 1, 2, 3)])
    me.update()
    ob = bpy.data.objects.new(name, me)
    bpy.context.scene.collection.objects.link(ob)
    return ob


def gltf_thickness(m, thickness):
    """Gives material m the exporter's "glTF Material Output" group with a
    Thickness input, so that KHR_materials_volume is written: a refracting
    solid in glTF's terms, as Cycles' glass always is."""
    ng = bpy.data.node_groups.get("glTF Material Output")
    if ng is None:
        ng = bpy.data.node_groups.new("glTF Material Output", 'ShaderNodeTree')
        ng.inputs.new('NodeSocketFloat', 'Thickness')
    node = m.node_tree.nodes.new('ShaderNodeGroup')
    node.node_tree = ng
    node.inputs['Thickness'].default_value = thickness
    return m


def assign(ob, *mats):
    for m in mats:
        ob.data.materials.append(m)
    return ob


def light(name, kind, loc, energy, rgb=(1, 1, 1), rot=(0, 0, 0), radius=0.0, **attrs):
    data = bpy.data.lights.new(name, kind)
    data.color = rgb
    data.energy = energy
    data.shadow_soft_size = radius
    if radius > 0.0:
        # glTF lights are points; the radius travels as extras and in scenes.json.
        data["blender_radius"] = radius
    for k, v in attrs.items():
        setattr(data, k, v)
    ob = bpy.data.objects.new(name, data)
    ob.location = loc
    ob.rotation_euler = rot
    bpy.context.scene.collection.objects.link(ob)
    return ob


def image(name, w, h, fn, path, float_buffer=False, file_format='PNG', non_color=False):
    """An image whose pixel (x, y) (y = 0 the bottom row, Blender's order) is fn(x, y)."""
    img = bpy.data.images.new(name, w, h, alpha=False, float_buffer=float_buffer)
    px = []
    for y in range(h):
        for x in range(w):
            r, g, b = fn(x, y)
            px += [r, g, b, 1.0]
    img.pixels = px
    img.filepath_raw = path
    img.file_format = file_format
    img.save()
    if non_color:
        img.colorspace_settings.name = 'Non-Color'
    return img


# --------------------------------------------------------------------------- the sky HDR

SKY_W, SKY_H = 128, 64
SUN_DIR_BLENDER = mathutils.Vector((0.55, -0.45, 0.70)).normalized()


def sky_value(x, y):
    """Sky radiance at pixel (x, y), y = 0 the bottom row, Cycles' equirect mapping."""
    u = (x + 0.5) / SKY_W
    v = (y + 0.5) / SKY_H
    phi = (0.5 - u) * 2.0 * math.pi  # Cycles: u = 0.5 - atan2(dy, dx) / 2pi
    theta = (v - 0.5) * math.pi      # elevation: v = 0.5 + asin(dz) / pi
    d = mathutils.Vector((math.cos(theta) * math.cos(phi), math.cos(theta) * math.sin(phi),
                          math.sin(theta)))
    if theta < 0.0:
        col = (0.18, 0.16, 0.14)
    else:
        t = math.sin(theta)
        col = (0.9 - 0.6 * t, 0.95 - 0.45 * t, 1.0 - 0.2 * t)
    ang = d.angle(SUN_DIR_BLENDER)
    sun = 150.0 * math.exp(-(ang / 0.06) ** 2)
    return (col[0] + sun, col[1] + 0.95 * sun, col[2] + 0.85 * sun)


def rgbe(r, g, b):
    m = max(r, g, b)
    if m < 1e-32:
        return bytes((0, 0, 0, 0))
    mant, exp = math.frexp(m)
    scale = mant * 256.0 / m
    return bytes((min(255, int(r * scale)), min(255, int(g * scale)), min(255, int(b * scale)),
                  exp + 128))


def write_hdr(path, w, h, fn):
    """A Radiance RGBE file with flat (uncompressed) scanlines, top row first.

    Written here because Blender 3.4's own HDR writer clips bright values
    (a pixel of 100 saved as 4.875)."""
    out = bytearray(f"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y {h} +X {w}\n".encode())
    for row in range(h):
        y = h - 1 - row
        for x in range(w):
            out += rgbe(*fn(x, y))
    with open(path, "wb") as f:
        f.write(bytes(out))


# --------------------------------------------------------------------------- scenes


def scene_cornell(tex_dir):
    sc = reset()
    white = principled("White", (0.73, 0.73, 0.73), roughness=1.0)
    red = principled("Red", (0.63, 0.065, 0.05), roughness=1.0)
    green = principled("Green", (0.14, 0.45, 0.091), roughness=1.0)
    lamp = principled("Lamp", (0.0, 0.0, 0.0), roughness=1.0, emission=(1.0, 0.85, 0.6),
                      strength=30.0)
    assign(quad("Floor", [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]), white)
    assign(quad("Ceiling", [(-1, -1, 2), (-1, 1, 2), (1, 1, 2), (1, -1, 2)]), white)
    assign(quad("Back", [(-1, 1, 0), (1, 1, 0), (1, 1, 2), (-1, 1, 2)]), white)
    assign(quad("Left", [(-1, -1, 0), (-1, 1, 0), (-1, 1, 2), (-1, -1, 2)]), red)
    assign(quad("Right", [(1, -1, 0), (1, -1, 2), (1, 1, 2), (1, 1, 0)]), green)
    assign(quad("Light", [(-0.25, -0.25, 1.98), (-0.25, 0.25, 1.98), (0.25, 0.25, 1.98),
                          (0.25, -0.25, 1.98)]), lamp)
    assign(add(bpy.ops.mesh.primitive_cube_add, "TallBox", loc=(-0.35, 0.35, 0.6),
               rot=(0, 0, math.radians(18)), scale=(0.3, 0.3, 0.6), size=2.0), white)
    assign(add(bpy.ops.mesh.primitive_cube_add, "ShortBox", loc=(0.38, -0.3, 0.3),
               rot=(0, 0, math.radians(-17)), scale=(0.3, 0.3, 0.3), size=2.0), white)
    camera((0, -3.4, 1.0), (0, 0, 1.0), lens=38)
    return {"env": {"type": "none"}, "spp": 1024}


def scene_spheres(tex_dir):
    sc = reset()
    ground = add(bpy.ops.mesh.primitive_plane_add, "Ground", size=60)
    assign(ground, principled("Ground", (0.4, 0.4, 0.4), roughness=1.0))
    # Two staggered rows of five: metals at the back, a red dielectric in
    # front, roughness rising from left to right.
    base = add(bpy.ops.mesh.primitive_uv_sphere_add, "Sphere_proto", radius=0.45,
               segments=32, ring_count=16, smooth=True)
    roughness = [0.05, 0.25, 0.45, 0.65, 0.9]
    for row, (metal, col, yy) in enumerate(((1.0, (0.95, 0.75, 0.35), 1.3),
                                            (0.0, (0.7, 0.08, 0.06), -0.8))):
        for i, r in enumerate(roughness):
            ob = base.copy()
            ob.data = base.data.copy()
            ob.data.name = f"Sphere_{row}{i}_mesh"
            ob.name = f"Sphere_{row}{i}"
            ob.location = ((i - 2) * 1.05 + 0.26 * (1 - 2 * row), yy, 0.45)
            sc.collection.objects.link(ob)
            assign(ob, principled(f"M{row}{i}", col, metallic=metal, roughness=r))
    bpy.data.objects.remove(base, do_unlink=True)
    camera((0, -6.5, 2.4), (0, 0.3, 0.45), lens=35)
    return {"env": {"type": "hdr", "file": "sky.hdr", "strength": 1.0}, "spp": 1024}


def scene_glass(tex_dir):
    sc = reset()
    ground = add(bpy.ops.mesh.primitive_plane_add, "Ground", size=10)
    assign(ground, principled("Ground", (0.7, 0.7, 0.7), roughness=1.0))
    glass = add(bpy.ops.mesh.primitive_uv_sphere_add, "Glass", loc=(0, 0, 0.8), radius=0.8,
                segments=48, ring_count=24, smooth=True)
    # ior 1.45, not glTF's default 1.5, so that KHR_materials_ior is written.
    assign(glass, gltf_thickness(principled("Glass", (1.0, 1.0, 1.0), roughness=0.0,
                                            transmission=1.0, ior=1.45), 1.6))
    assign(add(bpy.ops.mesh.primitive_cube_add, "RedBlock", loc=(-0.9, 1.8, 0.5), size=1.0,
               rot=(0, 0, math.radians(25))), principled("Red", (0.8, 0.1, 0.08)))
    assign(add(bpy.ops.mesh.primitive_cube_add, "BlueBlock", loc=(1.0, 1.6, 0.35),
               size=0.7, rot=(0, 0, math.radians(-30))), principled("Blue", (0.1, 0.2, 0.8)))
    light("Lamp", 'POINT', (2.5, -2.0, 4.0), energy=600.0)
    camera((0.6, -4.6, 1.9), (0, 0.3, 0.7), lens=40)
    return {"env": {"type": "color", "color": [0.2, 0.25, 0.3]}, "spp": 1024}


def scene_area(tex_dir):
    sc = reset()
    ground = add(bpy.ops.mesh.primitive_plane_add, "Ground", size=10)
    assign(ground, principled("Ground", (0.6, 0.6, 0.55), roughness=0.9))
    panel = quad("Panel", [(-0.6, -0.4, 2.6), (-0.6, 0.4, 2.6), (0.6, 0.4, 2.6),
                           (0.6, -0.4, 2.6)])
    panel.rotation_euler = (0, math.radians(-25), 0)
    panel.location = (-0.8, 0, 0)
    assign(panel, principled("Panel", (0, 0, 0), emission=(1.0, 1.0, 1.0), strength=12.0))
    assign(add(bpy.ops.mesh.primitive_cube_add, "Cube", loc=(-1.2, 0.3, 0.45), size=0.9,
               rot=(0, 0, math.radians(30))),
           principled("Plastic", (0.1, 0.35, 0.75), roughness=0.3))
    assign(add(bpy.ops.mesh.primitive_uv_sphere_add, "Ball", loc=(0.3, -0.2, 0.55),
               radius=0.55, segments=32, ring_count=16, smooth=True),
           principled("Copper", (0.95, 0.64, 0.54), metallic=1.0, roughness=0.3))
    assign(add(bpy.ops.mesh.primitive_cylinder_add, "Post", loc=(1.5, 0.5, 0.6), radius=0.35,
               depth=1.2, vertices=32), principled("Clay", (0.8, 0.45, 0.25), roughness=0.8))
    light("Bulb", 'POINT', (2.2, -1.8, 2.2), energy=150.0, rgb=(1.0, 0.8, 0.6), radius=0.3)
    camera((0.3, -5.5, 2.8), (0.1, 0.2, 0.5), lens=38)
    return {"env": {"type": "none"}, "spp": 1024}


def scene_textured(tex_dir):
    sc = reset()

    def checker(x, y):
        c = 0.9 if ((x // 8) + (y // 8)) % 2 == 0 else 0.15
        return (c, c * (0.55 + 0.45 * x / 63.0), c * (0.3 + 0.7 * y / 63.0))

    def bumps(x, y):
        # Tangent-space normals of a grid of rounded bumps, encoded 0..1.
        fx = ((x % 16) + 0.5) / 16.0 * 2.0 - 1.0
        fy = ((y % 16) + 0.5) / 16.0 * 2.0 - 1.0
        nx, ny = -0.6 * fx * math.exp(-2 * (fx * fx + fy * fy)), -0.6 * fy * math.exp(
            -2 * (fx * fx + fy * fy))
        nz = math.sqrt(max(0.0, 1.0 - nx * nx - ny * ny))
        return (0.5 + 0.5 * nx, 0.5 + 0.5 * ny, 0.5 + 0.5 * nz)

    def metal_rough(x, y):
        metal = 1.0 if (x // 16) % 2 == 1 else 0.0
        return (0.0, 0.15 + 0.75 * y / 63.0, metal)

    base_img = image("checker", 64, 64, checker, os.path.join(tex_dir, "checker.png"))
    normal_img = image("bumps", 64, 64, bumps, os.path.join(tex_dir, "bumps.png"),
                       non_color=True)
    mr_img = image("metal_rough", 64, 64, metal_rough, os.path.join(tex_dir, "metal_rough.png"),
                   non_color=True)

    m = bpy.data.materials.new("Textured")
    m.use_nodes = True
    nt = m.node_tree
    p = nt.nodes["Principled BSDF"]
    tb = nt.nodes.new("ShaderNodeTexImage")
    tb.image = base_img
    nt.links.new(tb.outputs["Color"], p.inputs["Base Color"])
    tn = nt.nodes.new("ShaderNodeTexImage")
    tn.image = normal_img
    nm = nt.nodes.new("ShaderNodeNormalMap")
    nt.links.new(tn.outputs["Color"], nm.inputs["Color"])
    nt.links.new(nm.outputs["Normal"], p.inputs["Normal"])
    tm = nt.nodes.new("ShaderNodeTexImage")
    tm.image = mr_img
    sep = nt.nodes.new("ShaderNodeSeparateColor")
    nt.links.new(tm.outputs["Color"], sep.inputs["Color"])
    nt.links.new(sep.outputs["Green"], p.inputs["Roughness"])
    nt.links.new(sep.outputs["Blue"], p.inputs["Metallic"])

    ground = add(bpy.ops.mesh.primitive_plane_add, "Ground", size=10)
    assign(ground, principled("Ground", (0.5, 0.5, 0.5), roughness=1.0))
    assign(add(bpy.ops.mesh.primitive_cube_add, "Crate", loc=(-0.9, 0.2, 0.6), size=1.2,
               rot=(0, 0, math.radians(28))), m)
    assign(add(bpy.ops.mesh.primitive_uv_sphere_add, "Globe", loc=(0.9, -0.1, 0.7),
               radius=0.7, segments=32, ring_count=16, smooth=True), m)
    light("Sun", 'SUN', (0, 0, 5), energy=3.0, rot=(math.radians(40), 0, math.radians(35)))
    camera((0.2, -4.8, 2.6), (0, 0, 0.55), lens=40)
    return {"env": {"type": "color", "color": [0.25, 0.27, 0.3]}, "spp": 1024, "tangents": True}


SCENES = {
    "cornell": scene_cornell,
    "spheres": scene_spheres,
    "glass": scene_glass,
    "area": scene_area,
    "textured": scene_textured,
}


def camera_record(sc):
    cam = sc.camera
    return {"name": cam.name, "lens_mm": cam.data.lens, "sensor_width_mm": cam.data.sensor_width,
            "location_blender": [round(v, 6) for v in cam.location]}


def export(path, tangents):
    bpy.ops.export_scene.gltf(
        filepath=path, export_format='GLB', export_lights=True, export_cameras=True,
        export_apply=True, export_yup=True, export_tangents=tangents, export_extras=True,
        export_colors=False, export_animations=False, export_skins=False,
        export_morph=False, export_image_format='AUTO')


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    outdir = os.path.abspath(argv[0] if argv else os.path.dirname(__file__))
    names = argv[1:] or list(SCENES)
    scene_dir = os.path.join(outdir, "scenes")
    os.makedirs(scene_dir, exist_ok=True)
    sidecar = os.path.join(outdir, "scenes.json")
    records = {}
    if os.path.exists(sidecar):
        with open(sidecar) as f:
            records = json.load(f).get("scenes", {})

    write_hdr(os.path.join(scene_dir, "sky.hdr"), SKY_W, SKY_H, sky_value)

    with tempfile.TemporaryDirectory() as tex_dir:
        for name in names:
            extra = SCENES[name](tex_dir)
            sc = bpy.context.scene
            bpy.context.view_layer.update()
            lights = {ob.name: {"type": ob.data.type, "radius": ob.data.shadow_soft_size}
                      for ob in sorted(sc.objects, key=lambda o: o.name) if ob.type == 'LIGHT'}
            path = os.path.join(scene_dir, name + ".glb")
            export(path, tangents=extra.get("tangents", False))
            records[name] = {
                "file": "scenes/" + name + ".glb",
                "width": WIDTH, "height": HEIGHT,
                "spp": extra["spp"],
                "environment": extra["env"],
                "camera": camera_record(sc),
                "lights": lights,
            }
            print("wrote", path, os.path.getsize(path), "bytes")

    doc = {
        "comment": "Written by make_scenes.py. environment: none | color (linear RGB "
                   "radiance) | hdr (file in scenes/, strength; Cycles' equirect mapping: "
                   "in glTF axes u = 0.5 + atan2(z, x) / 2pi, v = 0.5 + asin(y) / pi with v "
                   "= 0 the bottom row, so the image centre looks along +X). lights: the "
                   "Blender light radius (shadow_soft_size, m), which glTF cannot carry.",
        "scenes": {k: records[k] for k in sorted(records)},
    }
    with open(sidecar, "w") as f:
        json.dump(doc, f, indent=2, sort_keys=True)
        f.write("\n")
    print("wrote", sidecar)


main()
