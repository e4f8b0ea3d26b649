"""Helpers shared by the bpy scripts that build and render reference scenes
(reference/pov/blender, reference/cycles and tests/blender): repeatable
exports, the camera, Cycles as a plain path tracer and render_povray's
plain settings. Runs inside Blender (bpy, bmesh)."""

import bmesh
import bpy
import mathutils


def camera(loc, target, lens=35, ortho_scale=None):
    """The scene's camera at `loc` looking at `target` (perspective with focal
    length `lens` mm, or orthographic with `ortho_scale`)."""
    data = bpy.data.cameras.new("Camera")
    data.lens = lens
    if ortho_scale is not None:
        data.type = 'ORTHO'
        data.ortho_scale = ortho_scale
    ob = bpy.data.objects.new("Camera", data)
    bpy.context.scene.collection.objects.link(ob)
    ob.location = loc
    d = mathutils.Vector(target) - mathutils.Vector(loc)
    ob.rotation_euler = d.to_track_quat('-Z', 'Y').to_euler()
    bpy.context.scene.camera = ob
    return ob


def canonical_face_order(me):
    """Sort a mesh's faces by their sorted vertex indices.

    Blender 3.4 builds some primitives (e.g. the UV sphere) with threaded
    code whose face order varies between runs, and exporters write faces in
    mesh order, so sorting them makes the exported files byte-identical.
    """
    bm = bmesh.new()
    bm.from_mesh(me)
    bm.verts.index_update()
    bm.faces.index_update()
    order = sorted(bm.faces, key=lambda f: tuple(sorted(v.index for v in f.verts)))
    rank = {f.index: i for i, f in enumerate(order)}
    bm.faces.sort(key=lambda f: rank[f.index])
    bm.to_mesh(me)
    bm.free()
    me.update()


def principled(name, base=(0.8, 0.8, 0.8), metallic=0.0, roughness=0.5, transmission=0.0,
               ior=1.45, emission=None, strength=1.0, image=None):
    """A node material whose surface is one Principled BSDF (Blender's default
    graph), with an optional Image Texture node linked into Base Color. The
    defaults are Blender's (IOR matters only with transmission)."""
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    p = m.node_tree.nodes["Principled BSDF"]
    p.inputs["Base Color"].default_value = (base[0], base[1], base[2], 1.0)
    p.inputs["Metallic"].default_value = metallic
    p.inputs["Roughness"].default_value = roughness
    p.inputs["Transmission"].default_value = transmission
    p.inputs["IOR"].default_value = ior
    if emission is not None:
        p.inputs["Emission"].default_value = (emission[0], emission[1], emission[2], 1.0)
        p.inputs["Emission Strength"].default_value = strength
    if image is not None:
        tex = m.node_tree.nodes.new("ShaderNodeTexImage")
        tex.image = image
        tex.interpolation = 'Linear'
        m.node_tree.links.new(tex.outputs["Color"], p.inputs["Base Color"])
    return m


def plain_cycles(sc, samples, seed=0):
    """Cycles on the CPU as a plain unbiased path tracer: no denoising, a box
    pixel filter, no clamping, no glossy filter, caustics on, fixed seed and
    the light-path depths Lucent's references use (16/8/8/16/8)."""
    sc.render.engine = 'CYCLES'
    c = sc.cycles
    c.device = 'CPU'
    c.samples = samples
    c.use_adaptive_sampling = False
    c.seed = seed
    c.use_animated_seed = False
    c.use_denoising = False
    c.use_preview_denoising = False
    c.pixel_filter_type = 'BOX'
    c.filter_width = 1.0
    c.sample_clamp_direct = 0.0
    c.sample_clamp_indirect = 0.0
    c.blur_glossy = 0.0
    c.caustics_reflective = True
    c.caustics_refractive = True
    c.max_bounces = 16
    c.diffuse_bounces = 8
    c.glossy_bounces = 8
    c.transmission_bounces = 16
    c.transparent_max_bounces = 8
    c.volume_bounces = 0
    c.light_sampling_threshold = 0.0
    c.sampling_pattern = 'SOBOL'


def plain_povray(sc):
    """Blender's render_povray exporter without radiosity, photons, media,
    comments or baking, and POV-Ray's max_trace_level 5."""
    sc.render.engine = 'POVRAY_RENDER'
    p = sc.pov
    p.radio_enable = False
    p.photon_enable = False
    p.media_enable = False
    p.comments_enable = False
    p.tempfiles_enable = False
    p.baking_enable = False
    p.global_settings_advanced = False
    p.max_trace_level = 5
