// Marching tetrahedra over a grid (see polygonize.h). Each tetrahedron with
// corners on both sides of the surface gives one triangle (one corner apart)
// or two (two and two), with vertices interpolated linearly along its edges;
// each triangle is turned to face from the inside corners to the outside ones.
#include "core/mesh/polygonize.h"

#include <cmath>
#include <unordered_map>
#include <vector>

namespace lucent {

namespace {

// Cell corners: bit 0 = +x, bit 1 = +y, bit 2 = +z.
constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                               {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
// The six tetrahedra around the diagonal 0-7: each path 0 -> 7 along the axes.
constexpr int kTets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                             {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};

}  // namespace

void polygonize(const std::function<double(const Vec3&)>& f, const Bounds& box, int n, TriMesh& out) {
  if (n < 1 || !box.finite()) return;
  const size_t m = size_t(n) + 1;
  Vec3 cell = (box.hi - box.lo) / double(n);
  auto point = [&](size_t i, size_t j, size_t k) { return box.lo + cell * Vec3(double(i), double(j), double(k)); };
  auto id = [&](size_t i, size_t j, size_t k) { return (k * m + j) * m + i; };
  std::vector<double> values(m * m * m);
  std::vector<Vec3> points(m * m * m);
  for (size_t k = 0; k < m; ++k)
    for (size_t j = 0; j < m; ++j)
      for (size_t i = 0; i < m; ++i) {
        points[id(i, j, k)] = point(i, j, k);
        double v = f(points[id(i, j, k)]);
        values[id(i, j, k)] = std::isfinite(v) ? (v == 0.0 ? 1e-12 : v) : 1.0;  // no vertex exactly on it
      }
  size_t first_v = out.positions.size();
  std::unordered_map<uint64_t, uint32_t> edge_vertex;
  auto vertex_on = [&](size_t a, size_t b) {
    if (a > b) std::swap(a, b);
    uint64_t key = uint64_t(a) * uint64_t(m * m * m) + uint64_t(b);
    auto it = edge_vertex.find(key);
    if (it != edge_vertex.end()) return it->second;
    double t = values[a] / (values[a] - values[b]);
    uint32_t v = uint32_t(out.positions.size());
    out.positions.push_back(points[a] + (points[b] - points[a]) * t);
    edge_vertex.emplace(key, v);
    return v;
  };
  auto emit = [&](uint32_t a, uint32_t b, uint32_t c, const Vec3& outward) {
    if (a == b || b == c || a == c) return;
    Vec3 nrm = glm::cross(out.positions[b] - out.positions[a], out.positions[c] - out.positions[a]);
    if (glm::dot(nrm, outward) < 0.0) std::swap(b, c);
    out.indices.insert(out.indices.end(), {a, b, c});
  };
  for (size_t k = 0; k < size_t(n); ++k)
    for (size_t j = 0; j < size_t(n); ++j)
      for (size_t i = 0; i < size_t(n); ++i) {
        size_t corner[8];
        int inside_count = 0;
        for (int c = 0; c < 8; ++c) {
          corner[c] = id(i + size_t(kCorner[c][0]), j + size_t(kCorner[c][1]), k + size_t(kCorner[c][2]));
          inside_count += values[corner[c]] < 0.0;
        }
        if (inside_count == 0 || inside_count == 8) continue;
        for (const auto& tet : kTets) {
          size_t in[4], outs[4];
          int ni = 0, no = 0;
          for (int c : tet) (values[corner[c]] < 0.0 ? in[ni++] : outs[no++]) = corner[c];
          if (ni == 0 || no == 0) continue;
          Vec3 ci(0.0), co(0.0);
          for (int a = 0; a < ni; ++a) ci += points[in[a]] / double(ni);
          for (int a = 0; a < no; ++a) co += points[outs[a]] / double(no);
          Vec3 outward = co - ci;
          if (ni == 1 || no == 1) {
            size_t lone = ni == 1 ? in[0] : outs[0];
            const size_t* rest = ni == 1 ? outs : in;
            emit(vertex_on(lone, rest[0]), vertex_on(lone, rest[1]), vertex_on(lone, rest[2]), outward);
          } else {  // two and two: a quad around the tetrahedron
            uint32_t q0 = vertex_on(in[0], outs[0]), q1 = vertex_on(in[0], outs[1]);
            uint32_t q2 = vertex_on(in[1], outs[1]), q3 = vertex_on(in[1], outs[0]);
            emit(q0, q1, q2, outward);
            emit(q0, q2, q3, outward);
          }
        }
      }
  // Normals: the field's gradient (central differences a tenth of a cell apart).
  out.normals.resize(out.positions.size());
  double h = 0.1 * std::max({cell.x, cell.y, cell.z});
  for (size_t v = first_v; v < out.positions.size(); ++v) {
    const Vec3& p = out.positions[v];
    Vec3 g(f(p + Vec3(h, 0, 0)) - f(p - Vec3(h, 0, 0)), f(p + Vec3(0, h, 0)) - f(p - Vec3(0, h, 0)),
           f(p + Vec3(0, 0, h)) - f(p - Vec3(0, 0, h)));
    double len = glm::length(g);
    out.normals[v] = len > 0.0 && std::isfinite(len) ? g / len : Vec3(0.0, 1.0, 0.0);
  }
}

}  // namespace lucent
