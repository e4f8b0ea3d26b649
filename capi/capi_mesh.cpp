// LucentMeshData -> MeshDesc: every array checked (nulls, counts, indices,
// NaN and infinities; the message names the array and the index), uvs
// flipped to Lucent's v = 0 at the top, normals and tangents normalised
// (zero-length normals repaired with the face normal, degenerate tangents
// dropped so that they are generated). When every attribute is per vertex
// the mesh is copied as it is; otherwise corners are welded into one vertex
// per distinct (position index, attribute values).
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

#include "capi/capi_internal.h"

namespace lucent::capi {

namespace {

[[noreturn]] void bad(const std::string& message) { throw BadArgument(message); }

std::string at(const char* array, size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

void check_finite(const float* v, size_t n, const char* array) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) bad(at(array, i) + " is not finite");
}

// One optional attribute: its data, components and domain.
struct Attribute {
  const float* data;
  int components;
  int32_t domain;
  const char* name;
  const char* domain_field;
};

// Runs f(i) for i in [0, n) on all cores (big meshes are memory-bound copies).
template <class F>
void parallel(size_t n, F&& f) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 1 << 14), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) f(i);
  });
}

}  // namespace

MeshDesc mesh_desc(const LucentMeshData* given, int material_count) {
  LucentMeshData copy;  // the caller's struct, as this library's
  if (std::string why = copy_in(given, copy, "mesh data"); !why.empty()) bad(why);
  const LucentMeshData* m = &copy;
  if (!m->positions) bad("positions is null");
  if (!m->indices) bad("indices is null");
  const size_t nv = m->vertex_count, nt = m->triangle_count;
  if (nv == 0 || nt == 0) bad("a mesh needs vertices and triangles (vertex_count " + std::to_string(nv) +
                              ", triangle_count " + std::to_string(nt) + ")");
  constexpr size_t kMax = size_t(1) << 30;
  if (nv > kMax || nt > kMax || m->loop_count > kMax) bad("a mesh may have at most 2^30 vertices, loops and triangles");
  const size_t nc = nt * 3;
  // Before copying: positions, indices and every attribute given (at most one per corner).
  {
    uint64_t per_vertex = sizeof(Vec3) + (m->normals ? sizeof(Vec3) : 0) + (m->uvs ? sizeof(Vec2) : 0) +
                          (m->tangents ? sizeof(Vec4) : 0) + (m->colors ? sizeof(Vec4) : 0);
    check_memory(1, uint64_t(nv) * per_vertex + uint64_t(nc) * sizeof(uint32_t),
                 "a mesh of " + std::to_string(nv) + " vertices and " + std::to_string(nt) + " triangles");
  }
  check_finite(m->positions, nv * 3, "positions");
  for (size_t i = 0; i < nc; ++i)
    if (m->indices[i] >= nv)
      bad(at("indices", i) + " is " + std::to_string(m->indices[i]) + ", but the mesh has " + std::to_string(nv) +
          " vertices");
  if (m->materials)
    for (size_t t = 0; t < nt; ++t)
      if (m->materials[t] < 0 || m->materials[t] >= material_count)
        bad(at("materials", t) + " is " + std::to_string(m->materials[t]) + ", but the scene has " +
            std::to_string(material_count) + " materials");

  Attribute attrs[] = {{m->normals, 3, m->normals_domain, "normals", "normals_domain"},
                       {m->uvs, 2, m->uvs_domain, "uvs", "uvs_domain"},
                       {m->tangents, 4, m->tangents_domain, "tangents", "tangents_domain"},
                       {m->colors, 4, m->colors_domain, "colors", "colors_domain"}};
  bool any_loop = false, any_corner = false;
  for (const Attribute& a : attrs) {
    if (!a.data) continue;
    if (!in(a.domain, 0, 2)) bad(std::string(a.domain_field) + " must be 0 (vertex), 1 (corner) or 2 (loop)");
    any_loop = any_loop || a.domain == LUCENT_DOMAIN_LOOP;
    any_corner = any_corner || a.domain == LUCENT_DOMAIN_CORNER;
  }
  if (any_loop) {
    if (!m->loop_indices) bad("loop_indices is null, but some data is per loop");
    if (m->loop_count == 0) bad("loop_count is 0, but some data is per loop");
    for (size_t i = 0; i < nc; ++i)
      if (m->loop_indices[i] >= m->loop_count)
        bad(at("loop_indices", i) + " is " + std::to_string(m->loop_indices[i]) + ", but loop_count is " +
            std::to_string(m->loop_count));
  }
  for (const Attribute& a : attrs) {
    if (!a.data) continue;
    size_t n = a.domain == LUCENT_DOMAIN_VERTEX ? nv : a.domain == LUCENT_DOMAIN_CORNER ? nc : m->loop_count;
    check_finite(a.data, n * size_t(a.components), a.name);
  }
  // Attribute entry of corner c.
  auto entry = [&](const Attribute& a, size_t c) -> size_t {
    switch (a.domain) {
      case LUCENT_DOMAIN_VERTEX: return m->indices[c];
      case LUCENT_DOMAIN_CORNER: return c;
      default: return m->loop_indices[c];
    }
  };
  MeshDesc d;
  // Output vertex o takes its data from corner corner_of[o] (or is vertex o
  // when every attribute is per vertex). Otherwise corners are welded: one
  // output vertex per distinct (vertex, attribute values), so a smooth mesh
  // given per loop or per corner comes out with its vertex count, and seams
  // split only where the values differ.
  std::vector<uint32_t> corner_of;
  const bool welded = any_loop || any_corner;
  if (welded) {
    constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
    std::vector<uint32_t> head(nv, kNone), next;
    corner_of.reserve(nv + nv / 4);
    next.reserve(nv + nv / 4);
    d.indices.resize(nc);
    auto same = [&](size_t c0, size_t c1) {
      for (const Attribute& a : attrs) {
        if (!a.data || a.domain == LUCENT_DOMAIN_VERTEX) continue;
        size_t e0 = entry(a, c0), e1 = entry(a, c1);
        if (e0 != e1 && std::memcmp(a.data + e0 * size_t(a.components), a.data + e1 * size_t(a.components),
                                    sizeof(float) * size_t(a.components)) != 0)
          return false;
      }
      return true;
    };
    for (size_t c = 0; c < nc; ++c) {
      const uint32_t v = m->indices[c];
      uint32_t o = head[v];
      // A vertex with very many distinct variants (a flat-shaded fan) stops
      // welding after a few tries rather than getting quadratic.
      for (int tries = 0; o != kNone && !same(corner_of[o], c); ++tries) o = tries < 32 ? next[o] : kNone;
      if (o == kNone) {
        o = uint32_t(corner_of.size());
        corner_of.push_back(uint32_t(c));
        next.push_back(head[v]);
        head[v] = o;
      }
      d.indices[c] = o;
    }
  } else {
    d.indices.assign(m->indices, m->indices + nc);
  }
  const size_t out_n = welded ? corner_of.size() : nv;
  auto position_of = [&](size_t o) -> size_t { return welded ? m->indices[corner_of[o]] : o; };
  auto source = [&](const Attribute& a, size_t o) -> size_t { return welded ? entry(a, corner_of[o]) : o; };

  d.positions.resize(out_n);
  parallel(out_n, [&](size_t o) {
    const float* p = m->positions + 3 * position_of(o);
    d.positions[o] = Vec3(p[0], p[1], p[2]);
  });
  if (m->materials) d.triangle_materials.assign(m->materials, m->materials + nt);

  if (const Attribute& a = attrs[0]; a.data) {
    d.normals.resize(out_n);
    std::atomic<bool> degenerate{false};
    parallel(out_n, [&](size_t o) {
      const float* n = a.data + 3 * source(a, o);
      Vec3 v(n[0], n[1], n[2]);
      double len = glm::length(v);
      if (len > 1e-20) d.normals[o] = v / len;
      else {
        d.normals[o] = Vec3(0.0);
        degenerate.store(true, std::memory_order_relaxed);
      }
    });
    if (degenerate) {
      // Repair: a zero normal takes the normal of a triangle using it.
      for (size_t t = 0; t < nt; ++t) {
        const uint32_t* tri = &d.indices[3 * t];
        Vec3 g = glm::cross(d.positions[tri[1]] - d.positions[tri[0]], d.positions[tri[2]] - d.positions[tri[0]]);
        double len = glm::length(g);
        g = len > 0.0 ? g / len : Vec3(0.0, 1.0, 0.0);
        for (int k = 0; k < 3; ++k)
          if (d.normals[tri[k]] == Vec3(0.0)) d.normals[tri[k]] = g;
      }
      for (Vec3& v : d.normals)
        if (v == Vec3(0.0)) v = Vec3(0.0, 1.0, 0.0);  // a vertex no triangle uses
    }
  }
  if (const Attribute& a = attrs[1]; a.data) {
    d.uvs.resize(out_n);
    parallel(out_n, [&](size_t o) {
      const float* uv = a.data + 2 * source(a, o);
      d.uvs[o] = Vec2(uv[0], 1.0 - double(uv[1]));  // Blender's v = 0 is the bottom
    });
  }
  if (const Attribute& a = attrs[2]; a.data) {
    d.tangents.resize(out_n);
    std::atomic<bool> degenerate{false};
    parallel(out_n, [&](size_t o) {
      const float* t = a.data + 4 * source(a, o);
      Vec3 v(t[0], t[1], t[2]);
      double len = glm::length(v);
      if (!(len > 1e-20)) degenerate.store(true, std::memory_order_relaxed);
      else d.tangents[o] = Vec4(v / len, t[3] < 0.0f ? -1.0 : 1.0);
    });
    if (degenerate) d.tangents.clear();  // let the scene builder generate them
  }
  if (const Attribute& a = attrs[3]; a.data) {
    d.colors.resize(out_n);
    parallel(out_n, [&](size_t o) {
      const float* c = a.data + 4 * source(a, o);
      d.colors[o] = Vec4(c[0], c[1], c[2], c[3]);
    });
  }
  return d;
}

}  // namespace lucent::capi
