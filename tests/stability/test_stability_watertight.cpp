// Stability suite, watertightness (issue 6, "where methods fail"): rays aimed
// exactly at the shared edges and vertices of a closed triangle mesh must hit
// it. A ray that slips between two triangles sharing an edge is a leak: it
// shows as a speck of background in a closed object, or as light leaking into
// a closed room. The mesh is a subdivided icosahedron (every edge shared by
// exactly two triangles), placed as is and through an instance transform;
// rays come from outside towards points on every edge and at every vertex,
// and from the centre outwards. The figure is the number of rays that got
// through, of about 2 x 10^6.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

#include "core/scene/scene.h"
#include "tests/stability/stability_support.h"

namespace lucent {
namespace {

// A closed icosphere of radius 1 with `levels` subdivisions (shared vertices).
MeshDesc icosphere(int levels) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  MeshDesc m;
  m.positions = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                 {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (Vec3& p : m.positions) p = glm::normalize(p);
  m.indices = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2,
               10, 7, 6, 7, 1, 8, 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5,
               2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      m.positions.push_back(glm::normalize(m.positions[a] + m.positions[b]));
      uint32_t i = uint32_t(m.positions.size() - 1);
      mid.emplace(key, i);
      return i;
    };
    std::vector<uint32_t> next;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
      uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
      uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    m.indices = std::move(next);
  }
  return m;
}

struct Leaks {  // rays shot, and rays that hit nothing
  long rays = 0;
  long through = 0;
};

// The points p_k on every edge (a + f (b - a), f in `fractions`), or every vertex.
std::vector<Vec3> targets(const MeshDesc& m, bool vertices) {
  if (vertices) return m.positions;
  std::vector<Vec3> out;
  const double fractions[] = {0.5, 0.25, 0.125, 1.0 / 3.0, 0.01, 0.999};
  for (size_t t = 0; t < m.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      uint32_t a = m.indices[t + size_t(e)], b = m.indices[t + size_t((e + 1) % 3)];
      if (a > b) continue;  // each shared edge once
      for (double f : fractions) out.push_back(m.positions[a] + f * (m.positions[b] - m.positions[a]));
    }
  return out;
}

// Shoots a ray from each origin at each target and counts the rays that miss.
void shoot(const Scene& scene, const std::vector<Vec3>& local_targets, const Transform& to_world,
           const std::vector<Vec3>& origins, Leaks& leaks) {
  for (const Vec3& o : origins)
    for (const Vec3& local : local_targets) {
      Vec3 p = to_world.point(local);
      Vec3 d = glm::normalize(p - o);
      // Rays that only graze the surface at the target (tangent to it) may
      // touch it or not; watertightness is about rays that cross it. (The
      // unit sphere's normal at a target is along the target.)
      Vec3 n = glm::normalize(to_world.normal(local));
      if (std::fabs(glm::dot(n, d)) < 0.2) continue;
      AccelHit hit;
      ++leaks.rays;
      if (!scene.intersect(Ray{o, d}, kInfinity, RayKind::Camera, hit)) ++leaks.through;
    }
}

SceneDesc sphere_scene(const MeshDesc& mesh, const Transform& t) {
  SceneDesc s;
  s.materials.push_back(MaterialDesc{});
  s.meshes.push_back(mesh);
  ObjectDesc o;
  o.shape = MeshRefDesc{0};
  o.transform = t;
  o.material = 0;
  s.objects.push_back(o);
  return s;
}

std::vector<Vec3> outside_origins(const Transform& t, double distance) {
  std::vector<Vec3> o;
  for (Vec3 d : {Vec3(1, 0.2, 0.1), Vec3(-0.3, 1, 0.2), Vec3(0.1, -0.4, 1), Vec3(-1, -1, -1), Vec3(0.7, -1, 0.3)})
    o.push_back(t.point(glm::normalize(d) * distance));
  return o;
}

// Embree 3.13's robust mode (the scenes' RTC_SCENE_FLAG_ROBUST) is
// watertight across edges but lets a few rays through exactly at vertices
// when they come from the centre: measured 70 of 20484 (identity) and 8 of
// 20484 (instanced), the same rate as a bare Embree program (32 of 10242);
// without robust mode 1670 of 10242. Recorded in
// reference/stability_known_differences.md; the bound is that measurement.
constexpr long kVertexLeaksFromCentre = 70;

TEST(StabilityWatertight, RaysAtSharedEdgesAndVerticesNeverSlipThrough) {
  MeshDesc mesh = icosphere(5);  // 20480 triangles, 30720 edges, 10242 vertices
  std::vector<std::pair<const char*, Transform>> placements = {
      {"identity", Transform()},
      {"instanced", Transform::scale(Vec3(3.0, 0.5, 2.0)).then(Transform::translate({10.0, -4.0, 7.0}))}};
  const std::vector<Vec3> edges = targets(mesh, false), vertices = targets(mesh, true);
  long rays = 0;
  for (const auto& [name, t] : placements) {
    auto scene = Scene::build(sphere_scene(mesh, t));
    std::vector<Vec3> outside = outside_origins(t, 4.0);
    std::vector<Vec3> inside = {t.point(Vec3(0.0)), t.point(Vec3(0.01, -0.02, 0.015))};
    Leaks edge_out, edge_in, vertex_out, vertex_in;
    shoot(*scene, edges, t, outside, edge_out);
    shoot(*scene, edges, t, inside, edge_in);
    shoot(*scene, vertices, t, outside, vertex_out);
    shoot(*scene, vertices, t, inside, vertex_in);
    std::printf("FIGURE watertight.%s: edges %ld of %ld from outside, %ld of %ld from inside; "
                "vertices %ld of %ld from outside, %ld of %ld from inside got through\n",
                name, edge_out.through, edge_out.rays, edge_in.through, edge_in.rays, vertex_out.through,
                vertex_out.rays, vertex_in.through, vertex_in.rays);
    EXPECT_EQ(edge_out.through, 0) << name;
    EXPECT_EQ(edge_in.through, 0) << name;
    EXPECT_EQ(vertex_out.through, 0) << name;
    EXPECT_LE(vertex_in.through, kVertexLeaksFromCentre) << name << " (Embree robust mode's measured rate)";
    rays += edge_out.rays + edge_in.rays + vertex_out.rays + vertex_in.rays;
    std::string id = std::string("watertight_") + name;
    stability::record_figure({id + "_edges", "watertight",
                              std::string("Rays at the shared edges of a closed icosphere (20480 triangles, ") + name + ")",
                              "rays through", "rays", double(edge_out.through + edge_in.through), std::nullopt, 0.0,
                              double(edge_out.rays + edge_in.rays), "triangle meshes are not SDL here: Lucent only"});
    stability::record_figure({id + "_vertices", "watertight",
                              std::string("Rays at the shared vertices of a closed icosphere (") + name + ")",
                              "rays through", "rays", double(vertex_out.through + vertex_in.through), std::nullopt,
                              double(kVertexLeaksFromCentre), double(vertex_out.rays + vertex_in.rays),
                              "all from the centre outwards: Embree 3.13 robust mode's own rate "
                              "(reference/stability_known_differences.md)"});
  }
  EXPECT_GE(rays, 1000000);
}

}  // namespace
}  // namespace lucent
