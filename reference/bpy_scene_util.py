"""Helpers shared by the bpy scripts that build reference scenes
(reference/pov/blender/make_scenes.py and reference/cycles/make_scenes.py):
repeatable exports and the camera. Runs inside Blender (bpy, bmesh)."""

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
