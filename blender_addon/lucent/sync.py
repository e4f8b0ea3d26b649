"""Depsgraph -> LucentScene: meshes, instances, lights, world (and re-sync of changes).

One ABI mesh per distinct evaluated mesh, keyed by (object name, mesh name):
an object, every collection instance of it, geometry-node instances and
particles of it share that mesh and become instances (lucent_scene_add_instance
with the instance's matrix_world through the axis change), never copies.
The key maps (Blender names -> ABI ids) stay in the SceneSync object so that
a later sync (the viewport) only re-exports meshes whose geometry changed,
moves instances whose matrix changed, and adds / removes what appeared or
went away.

Mesh objects are read from their evaluated data (modifiers applied, no copy);
other geometry (curves, text, metaballs, ...) through evaluated to_mesh().
The arrays come from meshes.extract (foreach_get into array.array).
"""

import ctypes
import math
import time
from array import array

import bpy

from . import axes, capi, lights, meshes
from .materials import MaterialConverter
from .textures import TextureCache
from .world import sync_world

_GEOMETRY = {"MESH", "CURVE", "SURFACE", "FONT", "META", "CURVES"}


def _mesh_key(obj):
    """Which ABI mesh an object's geometry goes to. Linked duplicates (objects
    sharing mesh data, with no modifiers and the same materials) share one
    ABI mesh, placed once per object; anything with modifiers has its own."""
    data = obj.data
    if obj.type == "MESH" and data is not None and len(obj.modifiers) == 0:
        slots = tuple(s.material.name if s.material is not None else "" for s in obj.material_slots)
        return ("data", data.name, slots)
    return (obj.name, data.name if data is not None else "")


def _instance_key(inst):
    obj = inst.object
    if inst.is_instance:
        parent = inst.parent.name if inst.parent is not None else ""
        return (parent, obj.name, tuple(inst.persistent_id))
    return ("", obj.name, ())


def _uses_images(materials):
    for mat in materials:
        if mat is not None and mat.use_nodes and mat.node_tree is not None:
            for node in mat.node_tree.nodes:
                if node.type == "TEX_IMAGE" and node.image is not None:
                    return True
    return False


def _invertible(m):
    """Whether a column-major 4x4 (an affine transform) has an inverse, as the
    library decides it (determinant finite and not within 1e-300 of 0)."""
    if not all(math.isfinite(x) for x in m):
        return False
    a, b, c = m[0:3], m[4:7], m[8:11]
    det = (a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1])
           + c[0] * (a[1] * b[2] - a[2] * b[1]))
    return math.isfinite(det) and abs(det) >= 1e-300


def _drop_attribute(arrays, message):
    """Removes the UVs a library error names (Blender lets a UV be NaN; its
    normals it keeps finite itself); what the render then lacks, or None when
    the error is about something else."""
    if message.startswith("uvs[") and arrays.uvs is not None:
        arrays.uvs = None
        return "without its UV map"
    return None


class _Mesh:
    __slots__ = ("abi", "material_ids", "seen")

    def __init__(self, abi, material_ids):
        self.abi = abi
        self.material_ids = material_ids
        self.seen = True


class SceneSync:
    """Builds and keeps one ABI scene in step with a depsgraph."""

    def __init__(self, lib, scene_handle, warnings):
        self.lib = lib
        self.scene = scene_handle
        self.warnings = warnings
        self.textures = TextureCache(lib, scene_handle, warnings)
        self.materials = MaterialConverter(lib, scene_handle, self.textures, warnings)
        self.meshes = {}     # mesh key -> _Mesh
        self.instances = {}  # instance key -> [abi instance id, mesh key, matrix tuple]
        self.lights = {}     # instance key -> [abi light id, struct bytes]
        self.counters = {"mesh_exports": 0, "mesh_updates": 0, "instance_adds": 0,
                         "instance_moves": 0, "instance_removes": 0, "light_updates": 0,
                         "material_updates": 0, "walks": 0}
        self.triangles = 0
        self.last_seconds = 0.0

    # --- the whole depsgraph -------------------------------------------------
    def sync(self, depsgraph, dirty_objects=None):
        """Walks depsgraph.object_instances; meshes are exported when new or when
        their object's name is in `dirty_objects` (geometry changed)."""
        t0 = time.perf_counter()
        dirty = dirty_objects or set()
        self.counters["walks"] += 1
        for m in self.meshes.values():
            m.seen = False
        seen_instances = set()
        seen_lights = set()
        exported = set()
        for inst in depsgraph.object_instances:
            obj = inst.object
            if obj is None:
                continue
            if obj.type == "LIGHT":
                key = _instance_key(inst)
                seen_lights.add(key)
                try:
                    self._light(key, obj, inst.matrix_world)
                except capi.LucentError as e:
                    self.warnings.add("Light %s: not rendered: %s" % (obj.name, e.message))
                continue
            if obj.type not in _GEOMETRY:
                continue
            mkey = _mesh_key(obj)
            entry = self.meshes.get(mkey)
            if entry is None or (obj.name in dirty and mkey not in exported):
                entry = self._export_mesh(obj, mkey, entry)
                exported.add(mkey)
            if entry is None:
                continue
            entry.seen = True
            key = _instance_key(inst)
            seen_instances.add(key)
            self._instance(key, mkey, entry, inst.matrix_world, obj.name)
        self._remove_unseen(seen_instances, seen_lights)
        sync_world(self.lib, self.scene, depsgraph.scene.world, self.textures, self.warnings)
        self.last_seconds = time.perf_counter() - t0
        return self.last_seconds

    def _remove_unseen(self, seen_instances, seen_lights):
        for key in [k for k in self.instances if k not in seen_instances]:
            abi, mkey, _ = self.instances.pop(key)
            if mkey in self.meshes:
                self.lib.check(self.lib.lucent_scene_remove_instance(self.scene, abi))
            self.counters["instance_removes"] += 1
        for mkey in [k for k, m in self.meshes.items() if not m.seen]:
            self.lib.check(self.lib.lucent_scene_remove_mesh(self.scene, self.meshes.pop(mkey).abi))
        for key in [k for k in self.lights if k not in seen_lights]:
            self.lib.check(self.lib.lucent_scene_remove_light(self.scene, self.lights.pop(key)[0]))

    # --- meshes --------------------------------------------------------------
    def _export_mesh(self, obj, mkey, entry):
        mats = [slot.material for slot in obj.material_slots]
        temp = obj.type != "MESH"
        mesh = None
        try:
            mesh = obj.to_mesh() if temp else obj.data
        except RuntimeError as e:
            self.warnings.add("Object %s could not be converted to a mesh: %s" % (obj.name, e))
        if mesh is None:
            return None
        try:
            arrays = meshes.extract(mesh, want_uvs=_uses_images(mats))
            if arrays is None:
                self._drop_mesh(mkey, entry)
                return None
            ids = [self.materials.material_id(m) for m in mats] or [self.materials.default_id()]
            mat_ids = self._material_array(arrays, ids)
            for attempt in range(2):
                try:
                    return self._upload_mesh(mkey, entry, arrays, ids, mat_ids)
                except capi.LucentError as e:
                    # NaN in the UVs: the object renders without them.
                    dropped = _drop_attribute(arrays, e.message) if attempt == 0 else None
                    if dropped is None:
                        # A mesh the library refuses (NaN or infinite
                        # coordinates, ...) is left out; the rest renders.
                        self.warnings.add("Object %s: not rendered: %s" % (obj.name, e.message))
                        self._drop_mesh(mkey, entry)
                        return None
                    self.warnings.add("Object %s: %s, rendered %s" % (obj.name, e.message, dropped))
        finally:
            if temp:
                obj.to_mesh_clear()

    def _drop_mesh(self, mkey, entry):
        if entry is not None:
            self.lib.check(self.lib.lucent_scene_remove_mesh(self.scene, entry.abi))
            del self.meshes[mkey]

    def _upload_mesh(self, mkey, entry, arrays, ids, mat_ids):
        data = arrays.mesh_data(mat_ids)
        if entry is None:
            out = ctypes.c_int32(-1)
            self.lib.check(self.lib.lucent_scene_add_mesh(self.scene, ctypes.byref(data),
                                                          ctypes.byref(out)))
            entry = _Mesh(out.value, ids)
            self.meshes[mkey] = entry
            self.counters["mesh_exports"] += 1
        else:
            self.lib.check(self.lib.lucent_scene_update_mesh(self.scene, entry.abi,
                                                             ctypes.byref(data)))
            entry.material_ids = ids
            self.counters["mesh_updates"] += 1
        self.triangles += arrays.triangle_count
        return entry

    @staticmethod
    def _material_array(arrays, ids):
        n = arrays.triangle_count
        if len(ids) == 1 or arrays.materials is None:
            return array("i", [ids[0]]) * n
        # Blender lets a face's material_index be anything (negative, past the
        # last slot); Cycles clamps it into the slots, and so does this.
        last = len(ids) - 1
        return array("i", [ids[0 if i < 0 else (i if i <= last else last)]
                           for i in arrays.materials])

    def _instance(self, key, mkey, entry, matrix, name):
        m = axes.matrix(matrix)
        mt = tuple(m)
        old = self.instances.get(key)
        if not _invertible(m):
            # Cycles draws nothing of an object scaled to zero; the library
            # cannot place it at all (it inverts every instance's matrix).
            self.warnings.add("Object %s: not rendered, its scale is zero along an axis (or its "
                              "matrix is not invertible)" % name)
            if old is not None:
                self.lib.check(self.lib.lucent_scene_remove_instance(self.scene, old[0]))
                del self.instances[key]
            return
        if old is not None and old[1] == mkey:
            if old[2] != mt:
                self.lib.check(self.lib.lucent_scene_set_instance_matrix(
                    self.scene, old[0], (ctypes.c_float * 16)(*m)))
                old[2] = mt
                self.counters["instance_moves"] += 1
            return
        if old is not None:
            self.lib.check(self.lib.lucent_scene_remove_instance(self.scene, old[0]))
            del self.instances[key]
        out = ctypes.c_int32(-1)
        try:
            self.lib.check(self.lib.lucent_scene_add_instance(self.scene, entry.abi,
                                                              (ctypes.c_float * 16)(*m),
                                                              ctypes.byref(out)))
        except capi.LucentError as e:
            self.warnings.add("Object %s: not rendered: %s" % (name, e.message))
            return
        self.instances[key] = [out.value, mkey, mt]
        self.counters["instance_adds"] += 1

    # --- lights and materials -----------------------------------------------
    def _light(self, key, obj, matrix):
        light = lights.convert(obj, matrix, self.warnings)
        old = self.lights.get(key)
        if light is None:
            if old is not None:
                self.lib.check(self.lib.lucent_scene_remove_light(self.scene, old[0]))
                del self.lights[key]
            return
        raw = bytes(light)
        if old is None:
            out = ctypes.c_int32(-1)
            self.lib.check(self.lib.lucent_scene_add_light(self.scene, ctypes.byref(light),
                                                           ctypes.byref(out)))
            self.lights[key] = [out.value, raw]
        elif old[1] != raw:
            self.lib.check(self.lib.lucent_scene_update_light(self.scene, old[0], ctypes.byref(light)))
            old[1] = raw
            self.counters["light_updates"] += 1

    def update_material(self, material):
        """Re-converts an edited material (only if the scene uses it)."""
        if material.name in self.materials.ids:
            self.materials.update(material)
            self.counters["material_updates"] += 1


def dirty_from_updates(depsgraph):
    """(dirty object names, changed materials, anything else changed) from depsgraph.updates."""
    dirty = set()
    mats = []
    other = False
    for update in depsgraph.updates:
        idb = update.id
        if isinstance(idb, bpy.types.Object):
            if update.is_updated_geometry:
                dirty.add(idb.name)
            other = other or update.is_updated_transform
        elif isinstance(idb, bpy.types.Material):
            mats.append(idb)
        elif isinstance(idb, bpy.types.Mesh):
            other = True
        else:
            other = True
    return dirty, mats, other
