// C++ twin of reference/scenes/triangle_mesh.pov: an octahedron mesh (upper
// faces smooth, lower faces flat) placed twice, a standalone triangle and a
// standalone smooth triangle, on a checker floor.
#include "reference/scenes/reference_scenes.h"
#include "reference/scenes/twin_helpers.h"

namespace lucent {

using namespace twin;

namespace {

Vec3 unit(const Vec3& v) {
  return glm::normalize(v);
}

// Appends one triangle with its own three vertices. MeshDesc keeps one normal
// per vertex, so a flat triangle gets its face normal at all three corners
// (POV-Ray treats a smooth triangle with equal normals as flat, too).
void add_triangle(MeshDesc& m, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& na,
                  const Vec3& nb, const Vec3& nc) {
  uint32_t base = static_cast<uint32_t>(m.positions.size());
  m.positions.insert(m.positions.end(), {a, b, c});
  m.normals.insert(m.normals.end(), {unit(na), unit(nb), unit(nc)});
  m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
}

void add_flat_triangle(MeshDesc& m, const Vec3& a, const Vec3& b, const Vec3& c) {
  Vec3 n = glm::cross(b - a, c - a);
  if (glm::dot(n, a + b + c) < 0.0) n = -n;  // outward, for a shape around the origin
  add_triangle(m, a, b, c, n, n, n);
}

// The `#declare Octahedron = mesh { ... }` of the .pov file.
MeshDesc octahedron() {
  MeshDesc m;
  m.name = "Octahedron";
  const Vec3 top{0, 1.3, 0}, bottom{0, -1.3, 0};
  const Vec3 px{1, 0, 0}, nx{-1, 0, 0}, pz{0, 0, 1}, nz{0, 0, -1};
  const Vec3 up{0, 1, 0};
  // Upper half: smooth, the vertex normals along the vertex directions.
  add_triangle(m, top, px, pz, up, px, pz);
  add_triangle(m, top, pz, nx, up, pz, nx);
  add_triangle(m, top, nx, nz, up, nx, nz);
  add_triangle(m, top, nz, px, up, nz, px);
  // Lower half: flat.
  add_flat_triangle(m, bottom, pz, px);
  add_flat_triangle(m, bottom, nx, pz);
  add_flat_triangle(m, bottom, nz, nx);
  add_flat_triangle(m, bottom, px, nz);
  return m;
}

}  // namespace

SceneDesc make_triangle_mesh_scene() {
  SceneDesc s = begin_scene("reference/scenes/triangle_mesh.pov",
                            camera({0, 3, -7.5}, {0, 1, 0.5}, 56.0), {0.4, 0.5, 0.65}, 5);

  s.lights.push_back(point_light({-5, 9, -6}, {1, 1, 1}));
  s.lights.push_back(point_light({6, 4, -6}, {0.35, 0.35, 0.35}));

  int floor = add_material(s, "checker floor",
                           checker({0.85, 0.85, 0.8}, {0.25, 0.3, 0.35},
                                   chain({translate({0.5, 0.5, 0.5}), scale(1.2)})),
                           Finish().ambient(0.12).diffuse(0.7));
  s.objects.push_back(object("floor", pov_plane({0, 1, 0}, 0), floor));

  s.meshes.push_back(octahedron());
  const int mesh = static_cast<int>(s.meshes.size()) - 1;

  int red = add_material(s, "red", rgb({0.9, 0.3, 0.2}),
                         Finish().ambient(0.1).diffuse(0.7).phong(0.7).phong_size(50));
  s.objects.push_back(object("red octahedron", MeshRefDesc{mesh}, red,
                             chain({rotate({0, 25, 0}), translate({-1.4, 1.3, 0})})));

  int blue = add_material(s, "blue", rgb({0.25, 0.55, 0.9}),
                          Finish().ambient(0.1).diffuse(0.7).specular(0.6).roughness(0.02));
  s.objects.push_back(
      object("blue octahedron", MeshRefDesc{mesh}, blue,
             chain({scale({0.8, 0.7, 0.8}), rotate({20, -30, 15}), translate({1.6, 1.1, -0.4})})));

  // A standalone flat triangle standing at the back left.
  int yellow = add_material(s, "yellow", rgb({0.95, 0.8, 0.3}), Finish().ambient(0.1).diffuse(0.7));
  s.objects.push_back(
      object("triangle", TriangleDesc{{{-4, 0, 2.5}, {-1.2, 0, 3.6}, {-2.8, 2.8, 3.2}}}, yellow));

  // A standalone smooth triangle at the back right; POV-Ray normalises its normals.
  int green = add_material(s, "green", rgb({0.4, 0.85, 0.45}),
                           Finish().ambient(0.1).diffuse(0.7).phong(0.5).phong_size(20));
  SmoothTriangleDesc fan{{{0.8, 0, 3}, {4, 0, 2.4}, {2.6, 2.8, 3.3}},
                         {unit({-0.6, 0.2, -1}), unit({0.6, 0.2, -1}), unit({0, 1, -0.7})}};
  s.objects.push_back(object("smooth triangle", fan, green));
  return s;
}

}  // namespace lucent
