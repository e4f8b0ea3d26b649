# Builds the Blender-exported reference scenes for Lucent's POV-Ray importer.
#
# Each scene is built with bpy from factory settings (default objects
# deleted) and written as POV-Ray 3.7 SDL by Blender's bundled
# render_povray exporter (Blender 3.4.1), with radiosity, photons, media,
# comments and tempfiles off so the output is deterministic.
#
# Run (from the repository root; export.sh does this):
#   blender -b --factory-startup --python reference/pov/blender/make_scenes.py -- OUTDIR [SCENE...]
# With no SCENE names all five are written as OUTDIR/<scene>.pov.

import math
import os
import sys

import addon_utils
import bpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
from bpy_scene_util import camera, canonical_face_order, plain_povray  # noqa: E402

addon_utils.enable("render_povray", default_set=True)
from render_povray import render  # noqa: E402


def reset():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    addon_utils.enable("render_povray", default_set=True)
    sc = bpy.context.scene
    for ob in list(bpy.data.objects):
        bpy.data.objects.remove(ob, do_unlink=True)
    plain_povray(sc)
    sc.render.resolution_x = 320
    sc.render.resolution_y = 240
    sc.render.resolution_percentage = 100
    if sc.world is None:
        sc.world = bpy.data.worlds.new("World")
    sc.world.pov.use_sky_blend = False
    sc.world.pov.horizon_color = (0.05, 0.05, 0.08)
    sc.world.pov.ambient_color = (0.0, 0.0, 0.0)
    return sc


def material(name, rgb, spec=0.5, hard=50, diffuse=0.8, alpha=1.0):
    m = bpy.data.materials.new(name)
    m.diffuse_color = (rgb[0], rgb[1], rgb[2], alpha)
    m.pov.diffuse_color = rgb
    m.pov.diffuse_intensity = diffuse
    m.pov.specular_intensity = spec
    m.pov.specular_hardness = hard
    m.pov.specular_color = (1.0, 1.0, 1.0)
    m.pov.ambient = 0.0
    m.pov.emit = 0.0
    # No fake caustics / photons: Lucent has neither.
    m.pov.caustics_enable = False
    m.pov.refraction_caustics = False
    m.pov.photons_reflection = False
    return m


def assign(ob, *mats):
    for m in mats:
        ob.data.materials.append(m)
    return ob


def add(op, name, loc=(0, 0, 0), rot=(0, 0, 0), scale=(1, 1, 1), **kw):
    op(location=loc, rotation=rot, **kw)
    ob = bpy.context.active_object
    ob.name = name
    ob.data.name = name + "_mesh"
    canonical_face_order(ob.data)
    ob.scale = scale
    return ob


def light(name, kind, loc, rgb=(1, 1, 1), rot=(0, 0, 0), **attrs):
    data = bpy.data.lights.new(name, kind)
    data.color = rgb
    for k, v in attrs.items():
        setattr(data, k, v)
    data.pov.shadow_method = 'RAY_SHADOW'
    ob = bpy.data.objects.new(name, data)
    ob.location = loc
    ob.rotation_euler = rot
    bpy.context.scene.collection.objects.link(ob)
    return ob


def ground(size=12, rgb=(0.6, 0.6, 0.6)):
    g = add(bpy.ops.mesh.primitive_plane_add, "Ground", size=size)
    assign(g, material("GroundMat", rgb, spec=0.1, hard=20))
    return g


# --------------------------------------------------------------------------- scenes

def scene_primitives():
    sc = reset()
    ground()
    assign(add(bpy.ops.mesh.primitive_cube_add, "Cube", loc=(-2.2, 0, 0.6), size=1.2),
           material("RedMat", (0.8, 0.1, 0.1), spec=0.6, hard=80))
    assign(add(bpy.ops.mesh.primitive_uv_sphere_add, "Sphere", loc=(-0.4, 1.0, 0.7),
               radius=0.7, segments=32, ring_count=16),
           material("GreenMat", (0.1, 0.7, 0.2), spec=0.9, hard=120))
    assign(add(bpy.ops.mesh.primitive_cylinder_add, "Cylinder", loc=(1.2, 0.2, 0.75),
               radius=0.5, depth=1.5, vertices=32),
           material("BlueMat", (0.15, 0.25, 0.85), spec=0.4, hard=40))
    assign(add(bpy.ops.mesh.primitive_cone_add, "Cone", loc=(2.8, 1.2, 0.8),
               radius1=0.6, radius2=0.0, depth=1.6, vertices=32),
           material("YellowMat", (0.9, 0.8, 0.1), spec=0.3, hard=30))
    light("Lamp", 'POINT', (3.0, -4.0, 6.0), falloff_type='CONSTANT')
    camera((0.5, -8.0, 4.0), (0.3, 0.5, 0.5))
    return sc


def scene_lights():
    sc = reset()
    ground(rgb=(0.7, 0.7, 0.7))
    m = add(bpy.ops.mesh.primitive_monkey_add, "Suzanne", loc=(0, 0, 1.0),
            rot=(math.radians(-20), 0, 0), size=2.0)
    assign(m, material("MonkeyMat", (0.8, 0.6, 0.4), spec=0.5, hard=60))
    light("Sun", 'SUN', (5, -5, 8), rgb=(0.6, 0.6, 0.55),
          rot=(math.radians(40), 0, math.radians(30)))
    light("Spot", 'SPOT', (-3.0, -3.0, 5.0), rgb=(0.55, 0.55, 0.65),
          rot=(math.radians(40), 0, math.radians(-45)),
          spot_size=math.radians(50), spot_blend=0.3, falloff_type='CONSTANT')
    light("RedLamp", 'POINT', (3.0, -1.0, 2.0), rgb=(1.0, 0.2, 0.1),
          falloff_type='CONSTANT')
    camera((0.0, -7.0, 3.0), (0.0, 0.0, 1.0))
    return sc


def scene_mirror_glass():
    sc = reset()
    sc.world.pov.horizon_color = (0.3, 0.4, 0.6)
    ground(size=14, rgb=(0.5, 0.5, 0.45))
    # A vertical mirror panel behind the objects.
    mir = add(bpy.ops.mesh.primitive_cube_add, "Mirror", loc=(0, 2.5, 1.5),
              scale=(2.5, 0.05, 1.5), size=2.0)
    mm = material("MirrorMat", (0.1, 0.1, 0.1), spec=0.8, hard=200, diffuse=0.1)
    mm.pov_raytrace_mirror.use = True
    mm.pov_raytrace_mirror.reflect_factor = 0.9
    mm.pov.mirror_color = (0.9, 0.9, 0.9)
    assign(mir, mm)
    # Glass sphere.
    gl = add(bpy.ops.mesh.primitive_uv_sphere_add, "Glass", loc=(-0.8, 0, 1.0),
             radius=1.0, segments=48, ring_count=24)
    bpy.ops.object.shade_smooth()
    gm = material("GlassMat", (0.9, 0.95, 1.0), spec=0.9, hard=300, diffuse=0.1,
                  alpha=0.1)
    gm.pov.use_transparency = True
    gm.pov.transparency_method = 'RAYTRACE'
    gm.pov.alpha = 0.1
    gm.pov_raytrace_transparency.ior = 1.5
    gm.pov_raytrace_transparency.filter = 0.5
    assign(gl, gm)
    # Opaque coloured objects to see through / in the mirror.
    assign(add(bpy.ops.mesh.primitive_cube_add, "RedCube", loc=(1.6, 0.3, 0.6), size=1.2,
               rot=(0, 0, math.radians(30))),
           material("RedMat", (0.85, 0.1, 0.1), spec=0.5, hard=50))
    assign(add(bpy.ops.mesh.primitive_cylinder_add, "GreenPost", loc=(-1.2, 1.6, 0.6),
               radius=0.25, depth=1.2, vertices=24),
           material("GreenMat", (0.1, 0.7, 0.2), spec=0.5, hard=50))
    light("Lamp", 'POINT', (-2.0, -5.0, 6.0), falloff_type='CONSTANT')
    light("Fill", 'POINT', (4.0, -2.0, 3.0), rgb=(0.4, 0.4, 0.4),
          falloff_type='CONSTANT')
    camera((1.5, -7.5, 3.0), (0.0, 0.5, 1.0))
    return sc


def scene_smooth_mesh():
    sc = reset()
    ground(rgb=(0.55, 0.55, 0.6))
    tor = add(bpy.ops.mesh.primitive_torus_add, "Torus", loc=(-1.3, 0, 0.6),
              rot=(math.radians(60), 0, math.radians(20)),
              major_radius=1.0, minor_radius=0.35, major_segments=24, minor_segments=12)
    mod = tor.modifiers.new("Subsurf", 'SUBSURF')
    mod.levels = 1
    mod.render_levels = 1
    bpy.ops.object.shade_smooth()
    assign(tor, material("OrangeMat", (0.9, 0.4, 0.1), spec=0.7, hard=90))
    ico = add(bpy.ops.mesh.primitive_ico_sphere_add, "Ico", loc=(1.4, 0.3, 0.9),
              radius=0.9, subdivisions=3)
    bpy.ops.object.shade_smooth()
    assign(ico, material("IcoBlue", (0.2, 0.3, 0.9), spec=0.6, hard=80),
           material("IcoWhite", (0.9, 0.9, 0.9), spec=0.6, hard=80))
    # Upper half of the icosphere gets the second material.
    for poly in ico.data.polygons:
        poly.material_index = 1 if poly.center.z > 0.0 else 0
    light("Lamp", 'POINT', (2.0, -4.0, 5.0), falloff_type='CONSTANT')
    light("Fill", 'POINT', (-4.0, -2.0, 2.0), rgb=(0.3, 0.3, 0.35),
          falloff_type='CONSTANT')
    camera((0.0, -6.5, 3.2), (0.0, 0.0, 0.6))
    return sc


def scene_ortho_transforms():
    sc = reset()
    sc.world.pov.horizon_color = (0.35, 0.55, 0.35)
    ground(size=10, rgb=(0.8, 0.8, 0.75))
    assign(add(bpy.ops.mesh.primitive_cube_add, "Slab", loc=(-1.8, 0, 0.5),
               rot=(0, math.radians(20), math.radians(35)), scale=(1.5, 0.4, 0.6),
               size=1.0),
           material("PurpleMat", (0.5, 0.1, 0.7), spec=0.4, hard=40))
    assign(add(bpy.ops.mesh.primitive_uv_sphere_add, "Egg", loc=(0.3, 0.5, 0.8),
               rot=(math.radians(30), math.radians(-15), 0), scale=(0.6, 0.6, 1.2),
               radius=0.7, segments=32, ring_count=16),
           material("CyanMat", (0.1, 0.7, 0.75), spec=0.6, hard=70))
    assign(add(bpy.ops.mesh.primitive_cylinder_add, "Disc", loc=(2.2, -0.3, 0.4),
               rot=(math.radians(70), 0, math.radians(-40)), scale=(1.0, 1.0, 0.3),
               radius=0.8, depth=1.0, vertices=32),
           material("OrangeMat", (0.9, 0.5, 0.1), spec=0.3, hard=30))
    light("Lamp", 'POINT', (3.0, -5.0, 7.0), falloff_type='CONSTANT')
    camera((6.0, -8.0, 7.0), (0.2, 0.0, 0.5), ortho_scale=7.5)
    return sc


SCENES = {
    "blender_primitives": scene_primitives,
    "blender_lights": scene_lights,
    "blender_mirror_glass": scene_mirror_glass,
    "blender_smooth_mesh": scene_smooth_mesh,
    "blender_ortho_transforms": scene_ortho_transforms,
}


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    outdir = os.path.abspath(argv[0] if argv else os.path.dirname(__file__))
    names = argv[1:] or list(SCENES)
    for name in names:
        sc = SCENES[name]()
        bpy.context.view_layer.update()
        path = os.path.join(outdir, name + ".pov")
        render.write_pov(path, sc)
        print("wrote", path)


main()
