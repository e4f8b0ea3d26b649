"""Helpers that make Blender scene exports repeatable, shared by the bpy
scripts that build reference scenes (reference/pov/blender/make_scenes.py and
reference/cycles/make_scenes.py). Runs inside Blender (needs bmesh)."""

import bmesh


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
