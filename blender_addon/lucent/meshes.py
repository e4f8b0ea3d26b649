"""A Blender mesh's triangles as flat arrays for LucentMeshData (foreach_get, no loops).

MeshArrays holds array.array buffers (kept alive while C copies them):
positions 'f' (vertex "co"), indices 'I' (loop_triangles "vertices"),
materials 'i' (loop_triangles "material_index", mapped later to scene ids),
loop_indices 'I' (loop_triangles "loops") with uvs 'f' (active UV map "uv",
LOOP domain), and normals:
- every face smooth and no custom split normals: vertex normals
  (mesh.vertex_normals "vector", VERTEX domain; cheapest, exact then);
- every face flat and no custom normals: none (the library's geometric
  normals are exactly Blender's flat shading);
- otherwise: loop_triangles "split_normals" (CORNER domain, 9 floats per
  triangle) after calc_normals_split(), which honours auto smooth and
  custom normals.
"""

from array import array

from . import capi


def _zeros(code, n):
    return array(code, [0]) * n


class MeshArrays:
    __slots__ = ("positions", "indices", "materials", "loop_indices", "uvs", "normals",
                 "normals_domain", "vertex_count", "triangle_count", "loop_count")

    def mesh_data(self, material_ids=None):
        """A LucentMeshData over these arrays (materials replaced by `material_ids`)."""
        d = capi.LucentMeshData()
        d.struct_size = capi.ctypes.sizeof(capi.LucentMeshData)
        d.positions = capi.buffer_address(self.positions)
        d.vertex_count = self.vertex_count
        d.indices = capi.buffer_address(self.indices)
        d.triangle_count = self.triangle_count
        mats = material_ids if material_ids is not None else self.materials
        d.materials = capi.buffer_address(mats) if mats is not None else None
        d.loop_indices = capi.buffer_address(self.loop_indices) if self.uvs is not None else None
        d.loop_count = self.loop_count if self.uvs is not None else 0
        d.normals = capi.buffer_address(self.normals) if self.normals is not None else None
        d.normals_domain = self.normals_domain
        d.uvs = capi.buffer_address(self.uvs) if self.uvs is not None else None
        d.uvs_domain = capi.DOMAIN_LOOP
        d.tangents = None
        d.colors = None
        return d


def extract(mesh, want_uvs=True):
    """MeshArrays of an evaluated mesh; None when it has no triangles.

    UVs are read only when `want_uvs` (a material of the object uses an
    image), as Cycles syncs only the attributes its shaders ask for."""
    mesh.calc_loop_triangles()
    tris = mesh.loop_triangles
    nt = len(tris)
    if nt == 0:
        return None
    a = MeshArrays()
    nv = len(mesh.vertices)
    a.vertex_count, a.triangle_count, a.loop_count = nv, nt, len(mesh.loops)
    a.positions = _zeros("f", 3 * nv)
    mesh.vertices.foreach_get("co", a.positions)
    a.indices = _zeros("I", 3 * nt)
    tris.foreach_get("vertices", a.indices)
    a.materials = None
    if len(mesh.materials) > 1:
        a.materials = _zeros("i", nt)
        tris.foreach_get("material_index", a.materials)
    uv_layer = mesh.uv_layers.active if want_uvs else None
    a.uvs = None
    a.loop_indices = None
    if uv_layer is not None and a.loop_count > 0:
        a.loop_indices = _zeros("I", 3 * nt)
        tris.foreach_get("loops", a.loop_indices)
        a.uvs = _zeros("f", 2 * a.loop_count)
        uv_layer.data.foreach_get("uv", a.uvs)
    a.normals, a.normals_domain = _normals(mesh, tris, nt, nv)
    return a


def _normals(mesh, tris, nt, nv):
    polys = mesh.polygons
    smooth = _zeros("b", len(polys))
    polys.foreach_get("use_smooth", smooth)
    n_smooth = sum(smooth) if len(smooth) < 4096 else smooth.tobytes().count(1)
    custom = mesh.has_custom_normals
    auto = getattr(mesh, "use_auto_smooth", False)
    if not custom and n_smooth == 0:
        return None, capi.DOMAIN_VERTEX
    if not custom and not auto and n_smooth == len(polys):
        n = _zeros("f", 3 * nv)
        vn = getattr(mesh, "vertex_normals", None)
        if vn is not None:
            vn.foreach_get("vector", n)
        else:
            mesh.vertices.foreach_get("normal", n)
        return n, capi.DOMAIN_VERTEX
    mesh.calc_normals_split()
    mesh.calc_loop_triangles()
    n = _zeros("f", 9 * nt)
    tris.foreach_get("split_normals", n)
    return n, capi.DOMAIN_CORNER
