"""The scenes of the headless-Blender tests, built in bpy from an empty scene
(no .blend files): a Cornell box lit by an area light, spheres with several
Principled settings, a textured mesh, one scene per light type, 1,000
instances of one mesh, a subdivided mesh of over 200k triangles, and a
1M-triangle grid for the export-speed test. Runs inside Blender 3.4.

SCENES maps a name to its builder and the figures the comparison with Cycles
uses (samples of the Cycles reference and of Lucent, and the tolerance on the
relative L1 error of 4x4-pixel blocks, see README.md for how each was set).
"""

import math
import os
import sys

import bpy

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "reference"))
from bpy_scene_util import camera, canonical_face_order, principled  # noqa: E402
import harness  # noqa: E402

WIDTH, HEIGHT = 160, 120
TEXTURE = os.path.join(HERE, "data", "checker.png")


# ------------------------------------------------------------------ building blocks


def add(op, name, material=None, loc=(0, 0, 0), rot=(0, 0, 0), scale=(1, 1, 1),
        smooth=False, **kw):
    """Adds a primitive with `op`, names it, gives it one material; faces in a
    canonical order so the scene is the same every run."""
    op(location=loc, rotation=rot, **kw)
    ob = bpy.context.active_object
    ob.name = name
    ob.data.name = name + "_mesh"
    canonical_face_order(ob.data)
    ob.scale = scale
    if smooth:
        for poly in ob.data.polygons:
            poly.use_smooth = True
    if material is not None:
        ob.data.materials.append(material)
    return ob


def light(name, kind, loc, power, rot=(0, 0, 0), color=(1, 1, 1), **attrs):
    """A light object; `power` is Watts (point, spot, area) or W/m^2 (sun)."""
    data = bpy.data.lights.new(name, kind)
    data.color = color
    data.energy = power
    for k, v in attrs.items():
        setattr(data, k, v)
    ob = bpy.data.objects.new(name, data)
    ob.location = loc
    ob.rotation_euler = rot
    bpy.context.scene.collection.objects.link(ob)
    return ob


def world(color, strength=1.0):
    w = bpy.context.scene.world
    w.use_nodes = True
    bg = w.node_tree.nodes["Background"]
    bg.inputs["Color"].default_value = (color[0], color[1], color[2], 1.0)
    bg.inputs["Strength"].default_value = strength


def start():
    sc = harness.clear_scene()
    sc.render.resolution_x = WIDTH
    sc.render.resolution_y = HEIGHT
    world((0.0, 0.0, 0.0), 0.0)
    return sc


def stage(ground_rgb=(0.6, 0.6, 0.6)):
    """Ground plane, a sphere and a cube under a dim grey world: the set the
    light scenes share."""
    world((0.03, 0.03, 0.035), 1.0)
    add(bpy.ops.mesh.primitive_plane_add, "Ground", principled("Ground", ground_rgb, roughness=0.6),
        size=12)
    add(bpy.ops.mesh.primitive_uv_sphere_add, "Ball",
        principled("Ball", (0.7, 0.25, 0.15), roughness=0.4), loc=(-0.8, 0.2, 0.7),
        radius=0.7, segments=32, ring_count=16, smooth=True)
    add(bpy.ops.mesh.primitive_cube_add, "Box", principled("Box", (0.2, 0.4, 0.75), roughness=0.5),
        loc=(1.0, -0.2, 0.5), rot=(0, 0, math.radians(25)), size=1.0)
    camera((0.0, -6.0, 3.0), (0.0, 0.0, 0.6), lens=40)


# ------------------------------------------------------------------ the scenes

def scene_cornell():
    start()
    white = principled("White", (0.73, 0.73, 0.73), roughness=1.0)
    red = principled("Red", (0.63, 0.065, 0.05), roughness=1.0)
    green = principled("Green", (0.14, 0.45, 0.09), roughness=1.0)
    plane = bpy.ops.mesh.primitive_plane_add
    add(plane, "Floor", white, loc=(0, 0, 0), size=2)
    add(plane, "Ceiling", white, loc=(0, 0, 2), rot=(math.pi, 0, 0), size=2)
    add(plane, "Back", white, loc=(0, 1, 1), rot=(math.pi / 2, 0, 0), size=2)
    add(plane, "Left", red, loc=(-1, 0, 1), rot=(0, math.pi / 2, 0), size=2)
    add(plane, "Right", green, loc=(1, 0, 1), rot=(0, -math.pi / 2, 0), size=2)
    add(bpy.ops.mesh.primitive_cube_add, "Tall", white, loc=(-0.35, 0.3, 0.6),
        rot=(0, 0, math.radians(18)), scale=(0.6, 0.6, 1.2), size=1.0)
    add(bpy.ops.mesh.primitive_cube_add, "Short", white, loc=(0.4, -0.3, 0.3),
        rot=(0, 0, math.radians(-17)), scale=(0.6, 0.6, 0.6), size=1.0)
    # Blender 3.4 creates light objects with visible_camera False, and Cycles
    # then hides the lamp from camera rays; so must Lucent (the addon passes
    # the flag on as LucentLight.camera_invisible).
    panel = light("Panel", 'AREA', (0, 0, 1.98), 40.0, shape='SQUARE', size=0.5)
    assert not panel.visible_camera
    camera((0.0, -2.7, 1.0), (0.0, 0.0, 1.0), lens=32)


def scene_spheres():
    start()
    world((0.25, 0.3, 0.4), 1.0)
    add(bpy.ops.mesh.primitive_plane_add, "Ground",
        principled("Ground", (0.5, 0.5, 0.5), roughness=0.8), size=14)
    specs = [
        ("Gold", dict(base=(1.0, 0.77, 0.34), metallic=1.0, roughness=0.25)),
        ("Plastic", dict(base=(0.1, 0.6, 0.2), roughness=0.6)),
        ("Glass", dict(base=(1.0, 1.0, 1.0), roughness=0.0, transmission=1.0, ior=1.45)),
        ("Glow", dict(base=(0.0, 0.0, 0.0), emission=(1.0, 0.5, 0.2), strength=4.0)),
    ]
    for i, (name, kw) in enumerate(specs):
        add(bpy.ops.mesh.primitive_uv_sphere_add, name, principled(name, **kw),
            loc=(-2.4 + 1.6 * i, 0.0, 0.65), radius=0.65, segments=48, ring_count=24,
            smooth=True)
    light("Sun", 'SUN', (0, 0, 5), 3.0, rot=(math.radians(35), 0, math.radians(30)),
          angle=math.radians(2.0))
    camera((0.0, -7.0, 2.6), (0.0, 0.0, 0.6), lens=40)


def scene_textured():
    start()
    world((0.1, 0.1, 0.12), 1.0)
    image = bpy.data.images.load(TEXTURE, check_existing=False)
    checker = principled("Checker", roughness=0.5, image=image)
    add(bpy.ops.mesh.primitive_plane_add, "Ground",
        principled("Ground", (0.5, 0.5, 0.5), roughness=0.7), size=10)
    add(bpy.ops.mesh.primitive_cube_add, "TexCube", checker, loc=(-0.9, 0, 0.7),
        rot=(0, 0, math.radians(30)), size=1.4)
    add(bpy.ops.mesh.primitive_plane_add, "TexPanel", checker, loc=(1.1, 0.4, 1.0),
        rot=(math.radians(80), 0, math.radians(-20)), size=1.8)
    light("Sun", 'SUN', (0, 0, 5), 3.0, rot=(math.radians(40), 0, math.radians(-35)),
          angle=math.radians(1.0))
    camera((0.0, -5.5, 2.5), (0.0, 0.0, 0.8), lens=40)


def scene_light_point():
    start()
    stage()
    light("Point", 'POINT', (1.5, -1.5, 3.0), 400.0, shadow_soft_size=0.2)


def scene_light_sun():
    start()
    stage()
    light("Sun", 'SUN', (0, 0, 5), 2.5, rot=(math.radians(45), 0, math.radians(40)),
          angle=math.radians(5.0))


def scene_light_spot():
    start()
    stage()
    spot = light("Spot", 'SPOT', (0.0, -2.5, 4.0), 1500.0, shadow_soft_size=0.1,
                 spot_size=math.radians(45), spot_blend=0.3)
    d = (bpy.data.objects["Ball"].location + bpy.data.objects["Box"].location) / 2 - spot.location
    spot.rotation_euler = d.to_track_quat('-Z', 'Y').to_euler()


def _area(shape, size, size_y=None):
    start()
    stage()
    kw = dict(shape=shape, size=size)
    if size_y is not None:
        kw["size_y"] = size_y
    light("Area", 'AREA', (0.5, -1.5, 3.0), 300.0, rot=(math.radians(25), math.radians(10), 0),
          **kw)


def scene_light_area_square():
    _area('SQUARE', 1.0)


def scene_light_area_rectangle():
    _area('RECTANGLE', 1.6, 0.5)


def scene_light_area_disk():
    _area('DISK', 1.0)


def scene_light_area_ellipse():
    _area('ELLIPSE', 1.6, 0.5)


def scene_instances():
    """1,000 instances of one icosphere: vertex instancing of a 40 x 25 grid's
    vertices (depsgraph.object_instances, never copies)."""
    start()
    world((0.2, 0.22, 0.25), 1.0)
    add(bpy.ops.mesh.primitive_plane_add, "Ground",
        principled("Ground", (0.55, 0.55, 0.55), roughness=0.8), size=30)
    bpy.ops.mesh.primitive_grid_add(x_subdivisions=39, y_subdivisions=24, size=1.0,
                                    location=(0, 0, 0.14))
    grid = bpy.context.active_object
    grid.name = "Emitter"
    grid.scale = (12.0, 7.5, 1.0)
    grid.instance_type = 'VERTS'
    grid.show_instancer_for_render = False  # only the instances, not the grid
    grid.show_instancer_for_viewport = False
    ico = add(bpy.ops.mesh.primitive_ico_sphere_add, "Pebble",
              principled("Pebble", (0.75, 0.3, 0.1), roughness=0.4), radius=0.14,
              subdivisions=2, smooth=True)
    ico.parent = grid
    ico.matrix_parent_inverse = grid.matrix_world.inverted()
    check = len(grid.data.vertices)
    harness.check(check == 1000, f"the instance grid has {check} vertices, not 1000")
    light("Sun", 'SUN', (0, 0, 5), 3.0, rot=(math.radians(40), 0, math.radians(20)),
          angle=math.radians(3.0))
    camera((0.0, -8.0, 8.0), (0.0, -0.3, 0.0), lens=35)


def scene_subdivided():
    """Suzanne with a level-4 Catmull-Clark subdivision: 251,904 triangles at
    render time."""
    start()
    world((0.15, 0.15, 0.18), 1.0)
    add(bpy.ops.mesh.primitive_plane_add, "Ground",
        principled("Ground", (0.5, 0.5, 0.5), roughness=0.7), size=10)
    m = add(bpy.ops.mesh.primitive_monkey_add, "Suzanne",
            principled("Suzanne", (0.8, 0.55, 0.35), roughness=0.35), loc=(0, 0, 1.0),
            rot=(math.radians(-15), 0, 0), size=1.6, smooth=True)
    mod = m.modifiers.new("Subsurf", 'SUBSURF')
    mod.levels = 4
    mod.render_levels = 4
    light("Key", 'AREA', (2.0, -2.5, 3.5), 500.0, shape='DISK', size=1.5,
          rot=(math.radians(45), 0, math.radians(40)))
    camera((0.0, -5.0, 1.8), (0.0, 0.0, 1.0), lens=45)


def evaluated_triangles(ob):
    """Loop triangles of an object's evaluated mesh (modifiers applied)."""
    deps = bpy.context.evaluated_depsgraph_get()
    ev = ob.evaluated_get(deps)
    me = ev.to_mesh()
    me.calc_loop_triangles()
    n = len(me.loop_triangles)
    ev.to_mesh_clear()
    return n


def scene_million():
    """A flat grid of 1000 x 500 quads, 1,000,000 triangles, for the
    export-speed test."""
    start()
    world((0.2, 0.2, 0.2), 1.0)
    bpy.ops.mesh.primitive_grid_add(x_subdivisions=1000, y_subdivisions=500, size=4.0)
    grid = bpy.context.active_object
    grid.name = "Million"
    grid.data.materials.append(principled("Grid", (0.6, 0.6, 0.6)))
    light("Sun", 'SUN', (0, 0, 5), 3.0, rot=(math.radians(30), 0, 0))
    camera((0.0, -5.0, 4.0), (0.0, 0.0, 0.0), lens=35)
    return grid


# ------------------------------------------------------------------ POV-Ray scenes
# Scenes both Lucent's Whitted integrator and Blender's render_povray exporter
# render the same way by construction: diffuse-only materials whose
# Principled base colour equals the exporter's pigment (material.diffuse_color
# at pov.diffuse_intensity 1, no phong; Principled Specular 0 so Lucent has
# no specular lobe) and one sun of strength pi, colour white: POV-Ray's
# parallel light of colour 1 gives radiance pigment * cos, Lucent's Lambert
# base / pi * E * cos is the same. Black world, no ambient, no radiosity.

def pov_material(name, rgb):
    m = principled(name, rgb, roughness=1.0)
    m.node_tree.nodes["Principled BSDF"].inputs["Specular"].default_value = 0.0
    m.diffuse_color = (rgb[0], rgb[1], rgb[2], 1.0)
    m.specular_intensity = 0.0
    if hasattr(m, "pov"):
        m.pov.diffuse_color = rgb
        m.pov.diffuse_intensity = 1.0
        m.pov.specular_intensity = 0.0
        m.pov.ambient = 0.0
        m.pov.emit = 0.0
        m.pov.caustics_enable = False
        m.pov.refraction_caustics = False
        m.pov.photons_reflection = False
    return m


def pov_sun(rot):
    sun = light("Sun", 'SUN', (0, 0, 6), math.pi, rot=rot, angle=0.0)
    if hasattr(sun.data, "pov"):
        sun.data.pov.shadow_method = 'RAY_SHADOW'
    return sun


def scene_pov_diffuse():
    start()
    add(bpy.ops.mesh.primitive_plane_add, "Ground", pov_material("Ground", (0.6, 0.6, 0.6)),
        size=12)
    add(bpy.ops.mesh.primitive_uv_sphere_add, "Ball", pov_material("Ball", (0.7, 0.25, 0.15)),
        loc=(-0.9, 0.3, 0.7), radius=0.7, segments=32, ring_count=16, smooth=True)
    add(bpy.ops.mesh.primitive_cube_add, "Box", pov_material("Box", (0.2, 0.4, 0.75)),
        loc=(1.0, -0.2, 0.5), rot=(0, 0, math.radians(25)), size=1.0)
    add(bpy.ops.mesh.primitive_cylinder_add, "Post", pov_material("Post", (0.2, 0.7, 0.25)),
        loc=(0.1, 1.4, 0.75), radius=0.3, depth=1.5, vertices=32)
    pov_sun((math.radians(40), 0, math.radians(35)))
    camera((0.5, -6.0, 3.2), (0.0, 0.2, 0.6), lens=38)


def scene_pov_ortho():
    start()
    add(bpy.ops.mesh.primitive_plane_add, "Ground", pov_material("Ground", (0.8, 0.8, 0.75)),
        size=10)
    add(bpy.ops.mesh.primitive_cube_add, "Slab", pov_material("Slab", (0.5, 0.1, 0.7)),
        loc=(-1.8, 0, 0.5), rot=(0, math.radians(20), math.radians(35)), scale=(1.5, 0.4, 0.6),
        size=1.0)
    add(bpy.ops.mesh.primitive_uv_sphere_add, "Egg", pov_material("Egg", (0.1, 0.7, 0.75)),
        loc=(0.3, 0.5, 0.8), rot=(math.radians(30), math.radians(-15), 0), scale=(0.6, 0.6, 1.2),
        radius=0.7, segments=32, ring_count=16, smooth=True)
    add(bpy.ops.mesh.primitive_cylinder_add, "Disc", pov_material("Disc", (0.9, 0.5, 0.1)),
        loc=(2.2, -0.3, 0.4), rot=(math.radians(70), 0, math.radians(-40)),
        scale=(1.0, 1.0, 0.3), radius=0.8, depth=1.0, vertices=32)
    pov_sun((math.radians(30), 0, math.radians(-50)))
    camera((6.0, -8.0, 7.0), (0.2, 0.0, 0.5), ortho_scale=7.5)


POV_SCENES = {
    # name: (builder, bar on the relative L1 error of 4x4 blocks)
    "pov_diffuse": (scene_pov_diffuse, 0.02),
    "pov_ortho": (scene_pov_ortho, 0.02),
}


class Spec:
    """A scene of the Cycles comparison: its builder, Cycles' samples for the
    reference, Lucent's samples, and the bar on the relative L1 error (4x4
    blocks) against the reference."""

    def __init__(self, build, cycles_spp, lucent_spp, fail_relative, whitted=False):
        self.build = build
        self.cycles_spp = cycles_spp
        self.lucent_spp = lucent_spp
        self.fail_relative = fail_relative
        self.whitted = whitted


SCENES = {
    "cornell": Spec(scene_cornell, 256, 256, 0.024),
    "spheres": Spec(scene_spheres, 256, 256, 0.045),
    "textured": Spec(scene_textured, 128, 128, 0.04),
    "light_point": Spec(scene_light_point, 128, 128, 0.024),
    "light_sun": Spec(scene_light_sun, 128, 128, 0.024),
    "light_spot": Spec(scene_light_spot, 128, 128, 0.04),
    "light_area_square": Spec(scene_light_area_square, 128, 128, 0.025),
    "light_area_rectangle": Spec(scene_light_area_rectangle, 128, 128, 0.025),
    "light_area_disk": Spec(scene_light_area_disk, 128, 128, 0.025),
    "light_area_ellipse": Spec(scene_light_area_ellipse, 128, 128, 0.025),
    "instances": Spec(scene_instances, 128, 128, 0.028),
    "subdivided": Spec(scene_subdivided, 128, 128, 0.026),
}


def build(name):
    if name not in SCENES:
        harness.fail(f"unknown scene {name!r} (known: {', '.join(SCENES)})")
    SCENES[name].build()
    bpy.context.view_layer.update()
    return bpy.context.scene
