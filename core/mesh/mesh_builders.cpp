// The building blocks that shape modules tessellate with (mesh_builders.h).
// Surfaces of revolution (sphere, cylinder, cone, disc, torus, lathe, sor)
// share one helper that revolves an (r, y) profile about the y axis; a
// profile traversed counter-clockwise in the (r, y) plane gives outward
// normals. Smooth parts share vertices (normals averaged over the faces
// around, weighted by area); flat parts get their own vertices.
#include "core/mesh/mesh_builders.h"

#include <algorithm>
#include <cmath>

namespace lucent {

void add_triangle(TriMesh& m, uint32_t a, uint32_t b, uint32_t c) {
  if (a == b || b == c || a == c) return;  // collapsed at a pole
  m.indices.insert(m.indices.end(), {a, b, c});
}

void compute_normals(TriMesh& m, size_t first_vertex, size_t first_index) {
  m.normals.resize(m.positions.size());
  for (size_t v = first_vertex; v < m.positions.size(); ++v) m.normals[v] = Vec3(0.0);
  for (size_t i = first_index; i + 2 < m.indices.size(); i += 3) {
    uint32_t a = m.indices[i], b = m.indices[i + 1], c = m.indices[i + 2];
    Vec3 n = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
    for (uint32_t v : {a, b, c})
      if (v >= first_vertex) m.normals[v] += n;
  }
  for (size_t v = first_vertex; v < m.positions.size(); ++v) {
    double len = glm::length(m.normals[v]);
    m.normals[v] = len > 0.0 ? m.normals[v] / len : Vec3(0.0, 1.0, 0.0);
  }
}

void add_surface(TriMesh& m, int cols, int rows, bool wrap_rows, const std::function<Vec3(int, int)>& f,
                 const std::function<bool(int)>& pole) {
  size_t first_v = m.positions.size(), first_i = m.indices.size();
  m.positions.reserve(m.positions.size() + size_t(cols) * size_t(rows));
  m.indices.reserve(m.indices.size() + 6 * size_t(cols) * size_t(rows));
  std::vector<uint32_t> start(static_cast<size_t>(rows));
  std::vector<bool> is_pole(static_cast<size_t>(rows));
  for (int j = 0; j < rows; ++j) {
    start[size_t(j)] = uint32_t(m.positions.size());
    is_pole[size_t(j)] = pole(j);
    if (is_pole[size_t(j)]) {
      m.positions.push_back(f(0, j));
    } else {
      for (int i = 0; i < cols; ++i) m.positions.push_back(f(i, j));
    }
  }
  auto idx = [&](int i, int j) {
    j %= rows;
    return is_pole[size_t(j)] ? start[size_t(j)] : start[size_t(j)] + uint32_t(i % cols);
  };
  int last = wrap_rows ? rows : rows - 1;
  for (int j = 0; j < last; ++j)
    for (int i = 0; i < cols; ++i) {
      uint32_t a = idx(i, j), b = idx(i + 1, j), c = idx(i + 1, j + 1), d = idx(i, j + 1);
      add_triangle(m, a, c, b);
      add_triangle(m, a, d, c);
    }
  compute_normals(m, first_v, first_i);
}

void revolve(TriMesh& m, const Profile& p, int segments, bool closed) {
  if (p.size() < 2) return;
  auto f = [&](int i, int j) {
    double phi = 2.0 * kPi * double(i) / double(segments);
    const Vec2& q = p[size_t(j)];
    if (q.x == 0.0) return Vec3(0.0, q.y, 0.0);
    return Vec3(q.x * std::cos(phi), q.y, q.x * std::sin(phi));
  };
  add_surface(m, segments, int(p.size()), closed, f, [&](int j) { return p[size_t(j)].x == 0.0; });
}

Transform frame_to(const Vec3& origin, const Vec3& axis) {
  Vec3 a = glm::normalize(axis);
  Vec3 helper = std::abs(a.x) < 0.9 ? Vec3(1.0, 0.0, 0.0) : Vec3(0.0, 0.0, 1.0);
  Vec3 u = glm::normalize(glm::cross(a, helper));
  Vec3 w = glm::cross(u, a);
  Mat4 mat(Vec4(u, 0.0), Vec4(a, 0.0), Vec4(w, 0.0), Vec4(origin, 1.0));
  return Transform::from_matrix(mat);
}

void append_moved(TriMesh& out, TriMesh part, const Transform& t) {
  part.transform(t);
  out.append(std::move(part));
}

void orient_outward(TriMesh& m) {
  if (signed_volume(m) < 0.0) m.flip();
}

void add_flat(TriMesh& m, const std::vector<Vec3>& pts, const Vec3& n) {
  uint32_t base = uint32_t(m.positions.size());
  std::vector<uint32_t> tri;
  triangulate_polygon(pts, n, tri);
  m.positions.insert(m.positions.end(), pts.begin(), pts.end());
  m.normals.resize(m.positions.size(), glm::normalize(n));
  for (uint32_t i : tri) m.indices.push_back(base + i);
}

void add_grid_face(TriMesh& m, const Vec3& origin, const Vec3& du, const Vec3& dv, int n) {
  uint32_t base = uint32_t(m.positions.size());
  Vec3 normal = glm::normalize(glm::cross(du, dv));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.positions.push_back(origin + du * (double(i) / n) + dv * (double(j) / n));
  m.normals.resize(m.positions.size(), normal);
  auto id = [&](int i, int j) { return base + uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      add_triangle(m, id(i, j), id(i + 1, j), id(i + 1, j + 1));
      add_triangle(m, id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
}

Profile refine(const Profile& p, int n) {
  if (n <= 1 || p.size() < 2) return p;
  Profile out{p.front()};
  for (size_t k = 0; k + 1 < p.size(); ++k)
    for (int i = 1; i <= n; ++i) {
      Vec2 q = p[k] + (p[k + 1] - p[k]) * (double(i) / n);
      if (i == n) q = p[k + 1];  // exact ends keep poles at r = 0
      out.push_back(q);
    }
  return out;
}

void add_cone_frustum(const Vec3& base, double r0, const Vec3& cap, double r1, bool open, int segs, int n,
                     TriMesh& m) {
  double len = glm::length(cap - base);
  TriMesh part;
  revolve(part, refine({{r0, 0.0}, {r1, len}}, n), segs);
  if (!open && r0 > 0.0) revolve(part, refine({{0.0, 0.0}, {r0, 0.0}}, n), segs);
  if (!open && r1 > 0.0) revolve(part, refine({{r1, len}, {0.0, len}}, n), segs);
  append_moved(m, std::move(part), frame_to(base, cap - base));
}

}  // namespace lucent
