// TriMesh's operations and the mesh utilities of tri_mesh.h: appending,
// moving, flipping, smoothing, signed volume and ear-clipping triangulation.
#include "core/mesh/tri_mesh.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/mesh_builders.h"
#include "core/mesh/outline2d.h"

namespace lucent {

void TriMesh::append(const TriMesh& o) {
  uint32_t base = uint32_t(positions.size());
  positions.insert(positions.end(), o.positions.begin(), o.positions.end());
  normals.insert(normals.end(), o.normals.begin(), o.normals.end());
  normals.resize(positions.size(), Vec3(0.0, 1.0, 0.0));
  for (uint32_t i : o.indices) indices.push_back(base + i);
}

void TriMesh::append(TriMesh&& o) {
  if (positions.empty() && indices.empty()) {
    *this = std::move(o);
    normals.resize(positions.size(), Vec3(0.0, 1.0, 0.0));
  } else {
    append(static_cast<const TriMesh&>(o));
  }
}

void TriMesh::transform(const Transform& t) {
  for (Vec3& p : positions) p = t.point(p);
  for (Vec3& n : normals) {
    Vec3 v = t.normal(n);
    double len = glm::length(v);
    n = len > 0.0 ? v / len : n;
  }
  if (glm::determinant(glm::dmat3(t.matrix())) < 0.0)
    for (size_t i = 0; i + 2 < indices.size(); i += 3) std::swap(indices[i + 1], indices[i + 2]);
}

void TriMesh::flip() {
  for (size_t i = 0; i + 2 < indices.size(); i += 3) std::swap(indices[i + 1], indices[i + 2]);
  for (Vec3& n : normals) n = -n;
}

void smooth_normals(TriMesh& m) { compute_normals(m, 0, 0); }

int circle_segments(int detail) { return std::clamp(32 * detail, 8, 4096); }

double signed_volume(const TriMesh& m) {
  double v = 0.0;
  for (size_t i = 0; i + 2 < m.indices.size(); i += 3)
    v += glm::dot(m.positions[m.indices[i]],
                  glm::cross(m.positions[m.indices[i + 1]], m.positions[m.indices[i + 2]]));
  return v / 6.0;
}

void triangulate_polygon(const std::vector<Vec3>& pts, const Vec3& normal, std::vector<uint32_t>& out) {
  size_t n = pts.size();
  if (n < 3) return;
  Vec3 nz = glm::normalize(normal);
  Vec3 helper = std::abs(nz.x) < 0.9 ? Vec3(1.0, 0.0, 0.0) : Vec3(0.0, 1.0, 0.0);
  Vec3 u = glm::normalize(glm::cross(helper, nz)), v = glm::cross(nz, u);  // u x v = nz
  std::vector<Vec2> q(n);
  for (size_t i = 0; i < n; ++i) q[i] = Vec2(glm::dot(pts[i], u), glm::dot(pts[i], v));
  std::vector<uint32_t> ring(n);
  for (size_t i = 0; i < n; ++i) ring[i] = uint32_t(i);
  if (loop_area(q) < 0.0) std::reverse(ring.begin(), ring.end());
  auto cross2 = [&](uint32_t a, uint32_t b, uint32_t c) {
    return (q[b].x - q[a].x) * (q[c].y - q[a].y) - (q[b].y - q[a].y) * (q[c].x - q[a].x);
  };
  if (n > 4096) {  // too big for ear clipping's quadratic cost: a fan
    for (size_t i = 1; i + 1 < n; ++i) out.insert(out.end(), {ring[0], ring[i], ring[i + 1]});
    return;
  }
  while (ring.size() > 3) {
    bool clipped = false;
    for (size_t i = 0; i < ring.size(); ++i) {
      uint32_t a = ring[(i + ring.size() - 1) % ring.size()], b = ring[i], c = ring[(i + 1) % ring.size()];
      if (cross2(a, b, c) <= 0.0) continue;  // reflex or flat corner
      bool empty = true;
      for (uint32_t o : ring) {
        if (o == a || o == b || o == c || q[o] == q[a] || q[o] == q[b] || q[o] == q[c]) continue;
        if (cross2(a, b, o) >= 0.0 && cross2(b, c, o) >= 0.0 && cross2(c, a, o) >= 0.0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.insert(out.end(), {a, b, c});
      ring.erase(ring.begin() + long(i));
      clipped = true;
      break;
    }
    if (!clipped) {  // degenerate (self-touching) outline: drop a corner
      uint32_t a = ring[ring.size() - 1], b = ring[0], c = ring[1];
      out.insert(out.end(), {a, b, c});
      ring.erase(ring.begin());
    }
  }
  out.insert(out.end(), {ring[0], ring[1], ring[2]});
}

}  // namespace lucent
