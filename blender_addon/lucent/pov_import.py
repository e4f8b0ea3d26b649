"""File > Import > POV-Ray scene (.pov): a POV-Ray scene through Lucent's C ABI.

The file is loaded with lucent_scene_load_file and tessellated with
lucent_scene_export (capi/include/lucent.h); this module turns the export
into Blender data:

* one mesh object per exported object, in a new collection named after the
  file; the arrays go in with foreach_set (no from_pydata), smooth shading
  (the export shares vertices only across smooth surfaces, so flat faces and
  sharp edges stay sharp);
* a Principled BSDF material per distinct exported material;
* the camera (made the scene's camera) and the lights.

Frames: the export is right-handed with y up (the ABI world; a left-handed
POV-Ray scene is already mirrored by the export). Lucent (x, y, z) is
Blender (x, -z, y), the inverse of the addon's Blender -> Lucent axis change.

Light units are Cycles' on both sides (lucent.h), the inverse of the addon's
lights.py: a point or spot light of intensity I W/sr is a Blender light of
power 4 pi I W (Cycles gives a P watt point light the intensity P / (4 pi));
a directional light's irradiance E W/m^2 is a sun of strength E; a rectangle
or disk of radiance L W/(m^2 sr) and area A is an area light of power 4 L A
(Cycles' L = P / (4 A)). Spot cones: spot_size = 2 outer and spot_blend =
(cos inner - cos outer) / (1 - cos outer), lights.py's inner cone inverted.

Every export warning is reported (self.report WARNING and the console); a
file that does not load fails with the library's message (file:line).
"""

import array
import ctypes
import math
import os
import time

import bpy
from bpy.props import BoolProperty, IntProperty, StringProperty
from bpy_extras.io_utils import ImportHelper
from mathutils import Matrix, Vector

from . import capi

# Lucent (x, y, z) -> Blender (x, -z, y): a rotation of +90 degrees about x.
LUCENT_TO_BLENDER = Matrix.Rotation(math.pi / 2.0, 4, 'X')

_last_import = {}


def last_import_info():
    """What the last import did: path, objects, materials, lights, camera,
    warnings (list of str), seconds, status ('OK' or 'ERROR') and error."""
    return dict(_last_import)


def to_blender(v):
    """A Lucent point or direction (3 floats) in Blender's frame."""
    return Vector((v[0], -v[2], v[1]))


def _floats(pointer, count):
    """count floats from a ctypes pointer, copied into an array('f')."""
    out = array.array('f')
    if count:
        out.frombytes(ctypes.string_at(pointer, 4 * count))
    return out


def _ints(pointer, count):
    """count uint32 from a ctypes pointer as an array('i') (indices < 2^31)."""
    out = array.array('i')
    if count:
        out.frombytes(ctypes.string_at(pointer, 4 * count))
    return out


def _build_mesh(name, obj):
    """A Blender mesh from a LucentExportObject (in Blender's frame)."""
    mesh = bpy.data.meshes.new(name)
    nv, nt = int(obj.vertex_count), int(obj.triangle_count)
    mesh.vertices.add(nv)
    mesh.vertices.foreach_set("co", _floats(obj.positions, 3 * nv))
    mesh.loops.add(3 * nt)
    mesh.loops.foreach_set("vertex_index", _ints(obj.indices, 3 * nt))
    mesh.polygons.add(nt)
    mesh.polygons.foreach_set("loop_start", array.array('i', range(0, 3 * nt, 3)))
    mesh.polygons.foreach_set("loop_total", array.array('i', [3]) * nt)
    mesh.polygons.foreach_set("use_smooth", array.array('b', [1]) * nt)
    mesh.update(calc_edges=True)
    mesh.transform(LUCENT_TO_BLENDER)
    return mesh


def _material_key(m):
    return (tuple(round(c, 6) for c in m.base_color), round(m.metallic, 6), round(m.roughness, 6),
            tuple(round(c, 6) for c in m.emission), round(m.emission_strength, 6),
            round(m.transmission, 6), round(m.ior, 6), m.alpha_mode, round(m.specular, 6))


def _set_input(node, names, value):
    """Sets the first of `names` that the node has (inputs differ across versions)."""
    for n in names:
        socket = node.inputs.get(n)
        if socket is not None:
            socket.default_value = value
            return True
    return False


def _build_material(name, m):
    """A Principled BSDF material from a LucentPbrMaterial."""
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    bsdf = next((n for n in mat.node_tree.nodes if n.type == 'BSDF_PRINCIPLED'), None)
    base = tuple(m.base_color)
    mat.diffuse_color = base
    if bsdf is None:
        return mat
    _set_input(bsdf, ["Base Color"], base)
    _set_input(bsdf, ["Metallic"], m.metallic)
    _set_input(bsdf, ["Roughness"], m.roughness)
    _set_input(bsdf, ["IOR"], m.ior)
    _set_input(bsdf, ["Transmission", "Transmission Weight"], m.transmission)
    # Principled's specular 0.5 is F0 = 0.04 at ior 1.5, lucent.h's specular 1.
    _set_input(bsdf, ["Specular", "Specular IOR Level"], 0.5 * m.specular)
    emission = tuple(m.emission)
    _set_input(bsdf, ["Emission", "Emission Color"], emission + (1.0,))
    _set_input(bsdf, ["Emission Strength"], m.emission_strength if any(emission) else 0.0)
    if m.alpha_mode != capi.ALPHA_OPAQUE:
        _set_input(bsdf, ["Alpha"], base[3])
        mat.blend_method = 'BLEND' if m.alpha_mode == capi.ALPHA_BLEND else 'CLIP'
        if m.alpha_mode == capi.ALPHA_MASK:
            mat.alpha_threshold = m.alpha_cutoff
    mat.use_backface_culling = not m.double_sided
    return mat


def _look_matrix(position, forward, up):
    """A Blender object matrix at `position` looking along `forward` (its -Z) with +Y near `up`."""
    f = forward.normalized()
    r = f.cross(up)
    if r.length < 1e-9:
        r = f.orthogonal()
    r.normalize()
    u = r.cross(f)
    m = Matrix((r, u, -f)).transposed().to_4x4()
    m.translation = position
    return m


def _build_camera(c):
    data = bpy.data.cameras.new("POV-Ray camera")
    if c.kind == capi.CAMERA_ORTHOGRAPHIC:
        data.type = 'ORTHO'
        data.ortho_scale = c.ortho_scale
    else:
        data.type = 'PERSP'
        data.sensor_fit = 'VERTICAL'
        data.sensor_height = 24.0
        data.lens = 12.0 / math.tan(0.5 * c.yfov)
    data.shift_x = c.shift_x
    data.shift_y = c.shift_y
    data.clip_start = max(1e-3, c.clip_start)
    data.clip_end = min(max(c.clip_end, data.clip_start * 10.0), 1e6)
    if c.aperture_radius > 0.0 and c.kind != capi.CAMERA_ORTHOGRAPHIC:
        data.dof.use_dof = True
        data.dof.focus_distance = c.focus_distance
        # f-number = focal length / aperture diameter (metres to mm).
        data.dof.aperture_fstop = data.lens / (2000.0 * c.aperture_radius)
    ob = bpy.data.objects.new("POV-Ray camera", data)
    ob.matrix_world = _look_matrix(to_blender(c.position), to_blender(c.forward), to_blender(c.up))
    return ob


def _build_light(index, l):
    peak = max(l.intensity[0], l.intensity[1], l.intensity[2], 0.0)
    color = tuple(c / peak for c in l.intensity) if peak > 0.0 else (1.0, 1.0, 1.0)
    direction = to_blender(l.direction)
    if l.kind == capi.LIGHT_DIRECTIONAL:
        data = bpy.data.lights.new("POV-Ray light %d" % index, 'SUN')
        data.energy = peak
        data.angle = l.angle
    elif l.kind in (capi.LIGHT_RECTANGLE, capi.LIGHT_DISK):
        data = bpy.data.lights.new("POV-Ray light %d" % index, 'AREA')
        rect = l.kind == capi.LIGHT_RECTANGLE
        data.shape = ('RECTANGLE' if rect else 'ELLIPSE') if l.size[0] != l.size[1] else (
            'SQUARE' if rect else 'DISK')
        data.size, data.size_y = l.size[0], l.size[1]
        area = l.size[0] * l.size[1] * (1.0 if rect else math.pi / 4.0)
        data.energy = 4.0 * peak * area
    else:
        spot = l.kind == capi.LIGHT_SPOT
        data = bpy.data.lights.new("POV-Ray light %d" % index, 'SPOT' if spot else 'POINT')
        data.energy = 4.0 * math.pi * peak
        data.shadow_soft_size = l.radius
        if spot:
            outer = max(l.outer_cone, 1e-4)
            data.spot_size = min(math.pi, 2.0 * outer)
            cos_outer = math.cos(data.spot_size / 2.0)
            blend = (math.cos(min(l.inner_cone, outer)) - cos_outer) / max(1e-9, 1.0 - cos_outer)
            data.spot_blend = min(1.0, max(0.0, blend))
    data.color = color
    ob = bpy.data.objects.new(data.name, data)
    if l.kind == capi.LIGHT_POINT:
        ob.location = to_blender(l.position)
        return ob
    # Blender lights shine along their -Z; an area light's X is axis_u (size[0]).
    if l.kind in (capi.LIGHT_RECTANGLE, capi.LIGHT_DISK):
        up = to_blender(l.axis_u).cross(direction)
    else:
        up = Vector((0.0, 0.0, 1.0))
    ob.matrix_world = _look_matrix(to_blender(l.position), direction, up)
    return ob


class PovImportError(RuntimeError):
    """A load or export failure, with the library's message."""


def import_pov(context, path, detail=1, set_camera=True, lib=None):
    """Imports `path` into a new collection of context.scene; returns last_import_info().

    Raises capi.LucentLoadError (no library) or PovImportError (the file)."""
    global _last_import
    t0 = time.perf_counter()
    _last_import = {"path": path, "status": "ERROR", "error": "", "objects": [], "materials": [],
                    "lights": [], "camera": None, "warnings": [], "seconds": 0.0}
    lib = lib or capi.load()
    render = context.scene.render
    scene_h = ctypes.c_void_p()
    status = lib.lucent_scene_load_file(None, os.fsencode(path), max(1, render.resolution_x),
                                        max(1, render.resolution_y), ctypes.byref(scene_h))
    if status != capi.OK:
        _last_import["error"] = lib.last_error() or "cannot load %s" % path
        raise PovImportError(_last_import["error"])
    exp = ctypes.c_void_p()
    try:
        status = lib.lucent_scene_export(scene_h, int(detail), ctypes.byref(exp))
        if status != capi.OK:
            _last_import["error"] = lib.last_error() or "cannot export %s" % path
            raise PovImportError(_last_import["error"])
        _build_all(context, lib, exp, path, set_camera)
    finally:
        lib.lucent_export_release(exp)
        lib.lucent_scene_release(scene_h)
    _last_import["status"] = "OK"
    _last_import["seconds"] = time.perf_counter() - t0
    return last_import_info()


def _build_all(context, lib, exp, path, set_camera):
    info = _last_import
    count = ctypes.c_int32()
    lib.check(lib.lucent_export_warning_count(exp, ctypes.byref(count)))
    for i in range(count.value):
        w = lib.lucent_export_warning(exp, i)
        info["warnings"].append(w.decode("utf-8", "replace") if w else "")
    stem = os.path.splitext(os.path.basename(path))[0]
    coll = bpy.data.collections.new(stem)
    context.scene.collection.children.link(coll)
    materials = {}
    lib.check(lib.lucent_export_object_count(exp, ctypes.byref(count)))
    for i in range(count.value):
        obj = capi.LucentExportObject()
        lib.check(lib.lucent_export_object(exp, i, ctypes.byref(obj)))
        name = (obj.name or b"").decode("utf-8", "replace") or "%s.%03d" % (stem, i)
        mesh = _build_mesh(name, obj)
        key = _material_key(obj.material)
        if key not in materials:
            materials[key] = _build_material("%s material %d" % (stem, len(materials)), obj.material)
        mesh.materials.append(materials[key])
        ob = bpy.data.objects.new(name, mesh)
        ob["lucent_exact"] = int(obj.exact)
        coll.objects.link(ob)
        info["objects"].append(ob.name)
    info["materials"] = [m.name for m in materials.values()]
    lib.check(lib.lucent_export_light_count(exp, ctypes.byref(count)))
    for i in range(count.value):
        light = capi.LucentLight()
        lib.check(lib.lucent_export_light(exp, i, ctypes.byref(light)))
        ob = _build_light(i, light)
        coll.objects.link(ob)
        info["lights"].append(ob.name)
    cam = capi.LucentCamera()
    lib.check(lib.lucent_export_camera(exp, ctypes.byref(cam)))
    ob = _build_camera(cam)
    coll.objects.link(ob)
    info["camera"] = ob.name
    if set_camera:
        context.scene.camera = ob
        # Keep the height; the width follows the POV-Ray camera's aspect.
        render = context.scene.render
        render.resolution_x = max(1, round(render.resolution_y * cam.aspect * render.pixel_aspect_y
                                           / render.pixel_aspect_x))


class IMPORT_SCENE_OT_lucent_pov(bpy.types.Operator, ImportHelper):
    """Import a POV-Ray scene, tessellated by Lucent"""
    bl_idname = "import_scene.lucent_pov"
    bl_label = "Import POV-Ray scene"
    bl_options = {'REGISTER', 'UNDO'}

    filename_ext = ".pov"
    filter_glob: StringProperty(default="*.pov", options={'HIDDEN'})
    detail: IntProperty(name="Detail", description="Tessellation detail (segment count multiplier)",
                        default=1, min=1, max=64, soft_max=8)
    set_camera: BoolProperty(name="Use its camera",
                             description="Make the imported camera the scene's camera and match "
                             "the render width to its aspect", default=True)

    def execute(self, context):
        try:
            info = import_pov(context, self.filepath, self.detail, self.set_camera)
        except capi.LucentLoadError as e:
            print("Lucent:", e)
            self.report({'ERROR'}, str(e))
            return {'CANCELLED'}
        except (PovImportError, capi.LucentError) as e:
            print("Lucent: POV-Ray import failed:", e)
            self.report({'ERROR'}, "POV-Ray import failed: %s" % e)
            return {'CANCELLED'}
        for w in info["warnings"]:
            print("Lucent: POV-Ray import:", w)
            self.report({'WARNING'}, w)
        self.report({'INFO'}, "Imported %d objects, %d lights from %s in %.2f s" % (
            len(info["objects"]), len(info["lights"]), os.path.basename(self.filepath), info["seconds"]))
        return {'FINISHED'}


def menu_func_import(self, context):
    self.layout.operator(IMPORT_SCENE_OT_lucent_pov.bl_idname, text="POV-Ray scene (.pov)")


def register():
    bpy.utils.register_class(IMPORT_SCENE_OT_lucent_pov)
    bpy.types.TOPBAR_MT_file_import.append(menu_func_import)


def unregister():
    bpy.types.TOPBAR_MT_file_import.remove(menu_func_import)
    bpy.utils.unregister_class(IMPORT_SCENE_OT_lucent_pov)
