// Stability suite, degenerate geometry (issue 6, "where methods fail"):
// meshes with zero-area triangles (collinear and coincident corners),
// repeated vertex indices, and zero, infinite and NaN normals, from SDL
// (mesh2 and mesh with smooth_triangle) and from glTF (a NORMAL accessor
// holding zeros and NaN). Each is either rejected with a clear message or
// repaired; this test states which. Figures: NaN or infinite pixels in the
// film (before any quantisation), and crashes (the test process survives, so
// 0 is asserted by reaching the end). Also: a ray with a NaN direction or a
// huge origin, given to the Scene, hits nothing (Embree would assert).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/render/renderer.h"
#include "core/scene/scene.h"
#include "tests/gltf/gltf_test_util.h"
#include "tests/stability/sdl_cases.h"

namespace lucent {
namespace {

constexpr int kWidth = 96, kHeight = 72;

long non_finite_pixels(const Film& film) {
  long n = 0;
  for (const auto& p : film.pixels())
    if (!std::isfinite(p.r) || !std::isfinite(p.g) || !std::isfinite(p.b) || !std::isfinite(p.a)) ++n;
  return n;
}

// Zero-area triangles, a repeated index, coincident vertices; normals zero,
// infinite (1/0) and NaN (0 * (1/0); POV-Ray refuses sqrt(-1)) at some corners. Reflective, so that
// rays are spawned from every hit along its normal.
const char* kSdlMeshes = R"(
camera { location <0, 1, -4> look_at <0, 0.5, 0> }
light_source { <3, 5, -4> color rgb 1 }
background { color rgb <0.1, 0.2, 0.3> }
plane { y, -0.5 pigment { checker color rgb 1 color rgb 0.2 } }
mesh2 {
  vertex_vectors { 7, <-1,0,0>, <1,0,0>, <0,1.5,0>, <0,1.5,0>, <2,0,0>, <-2,1,0>, <-1.5,2,0> }
  normal_vectors { 7, <0,0,-1>, <0,0,0>, <0,0,-1>, <0,1/0,-1>, <0,-1/0,-1>, <0*(1/0),0,-1>, <0,0,-1> }
  face_indices { 6, <0,1,2>, <2,3,1>, <0,1,4>, <1,1,2>, <0,5,6>, <1,4,3> }
  pigment { color rgb 1 } finish { reflection 0.4 phong 0.5 }
}
mesh {
  smooth_triangle { <-1,0,1>, <0,0,0>, <1,0,1>, <0,0,-1>, <0,1.5,1>, <0,0,-1> }
  smooth_triangle { <1,0,1>, <0,0,-1>, <2,0,1>, <0,0,-1>, <3,0,1>, <0,0,-1> }
  triangle { <0,0,1>, <0,0,1>, <1,1,1> }
  pigment { color rgb <1,0,0> } finish { reflection 0.4 }
}
)";

TEST(StabilityDegenerate, SdlMeshesWithDegenerateTrianglesAndNormalsRenderWithoutNaN) {
  SceneDesc desc = stability::load_sdl(kSdlMeshes, "degenerate_sdl", kWidth, kHeight);
  RenderSettings s;
  s.width = kWidth;
  s.height = kHeight;
  Film film = render_scene(desc, s);
  long bad = non_finite_pixels(film);
  std::printf("FIGURE degenerate sdl: %ld NaN/inf pixels of %d\n", bad, kWidth * kHeight);
  EXPECT_EQ(bad, 0);
  stability::record_figure({"degenerate_sdl_meshes", "degenerate geometry",
                            "SDL mesh2 / mesh: zero-area triangles, repeated indices, zero / inf / NaN normals",
                            "NaN or infinite pixels (and crashes)", "pixels", double(bad), std::nullopt, 0.0,
                            double(kWidth * kHeight),
                            "repaired: a corner normal that is zero or not finite gives the triangle's own normal; "
                            "zero-area triangles are never hit"});
}

// A glTF triangle list with the same defects, NaN and infinity written into
// the NORMAL accessor itself.
std::string degenerate_gltf() {
  using gltf_test::json;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::vector<float> pos = {-1, 0, 0, 1, 0, 0, 0, 1.5f, 0, 0, 1.5f, 0, 2, 0, 0, -2, 1, 0};
  std::vector<float> nrm = {0, 0, 1, 0, 0, 0, 0, 0, 1, nan, nan, nan, 0, 0, 1, inf, 0, 1};
  std::vector<uint16_t> idx = {0, 1, 2, 2, 3, 1, 0, 1, 4, 1, 1, 2, 0, 5, 3, 0, 0, 0};
  gltf_test::Bin bin;
  size_t po = bin.add(pos), no = bin.add(nrm), io = bin.add(idx);
  json doc = gltf_test::base_doc();
  doc["bufferViews"] = json::array({{{"buffer", 0}, {"byteOffset", po}, {"byteLength", pos.size() * 4}},
                                    {{"buffer", 0}, {"byteOffset", no}, {"byteLength", nrm.size() * 4}},
                                    {{"buffer", 0}, {"byteOffset", io}, {"byteLength", idx.size() * 2}}});
  doc["accessors"] = json::array(
      {{{"bufferView", 0}, {"componentType", 5126}, {"count", 6}, {"type", "VEC3"}, {"min", {-2, 0, 0}},
        {"max", {2, 1.5, 0}}},
       {{"bufferView", 1}, {"componentType", 5126}, {"count", 6}, {"type", "VEC3"}},
       {{"bufferView", 2}, {"componentType", 5123}, {"count", idx.size()}, {"type", "SCALAR"}}});
  doc["meshes"] = json::array(
      {{{"primitives", json::array({{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}}})}}});
  doc["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.9}, {"znear", 0.01}}}}});
  doc["nodes"] = json::array({{{"mesh", 0}}, {{"camera", 0}, {"translation", {0, 0.7, 4}}}});
  doc["scenes"] = json::array({{{"nodes", {0, 1}}}});
  doc["scene"] = 0;
  return gltf_test::write_gltf(gltf_test::with_buffer(doc, bin));
}

TEST(StabilityDegenerate, GltfMeshWithDegenerateTrianglesAndNaNNormalsRendersWithoutNaN) {
  std::vector<std::string> warnings;
  std::string path = degenerate_gltf();
  SceneDesc desc;
  try {
    desc = load_gltf_scene(path, gltf_test::quiet_options(&warnings));
  } catch (const Error& e) {
    // Rejected: the message must say what is wrong.
    std::printf("FIGURE degenerate gltf: rejected: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("NORMAL"), std::string::npos) << e.what();
    stability::record_figure({"degenerate_gltf_mesh", "degenerate geometry",
                              "glTF mesh: zero-area triangles, repeated indices, zero / NaN normals",
                              "NaN or infinite pixels (and crashes)", "pixels", 0.0, std::nullopt, 0.0, 0.0,
                              std::string("rejected: ") + e.what()});
    return;
  }
  for (const std::string& w : warnings) std::printf("  warning: %s\n", w.c_str());
  RenderSettings s;
  s.width = kWidth;
  s.height = kHeight;
  s.spp = 4;
  Film film = render_scene(desc, s);
  long bad = non_finite_pixels(film);
  std::printf("FIGURE degenerate gltf: %ld NaN/inf pixels of %d\n", bad, kWidth * kHeight);
  EXPECT_EQ(bad, 0);
  stability::record_figure({"degenerate_gltf_mesh", "degenerate geometry",
                            "glTF mesh: zero-area triangles, repeated indices, zero / NaN normals",
                            "NaN or infinite pixels (and crashes)", "pixels", double(bad), std::nullopt, 0.0,
                            double(kWidth * kHeight),
                            "repaired: a zero or NaN normal gives the triangle's own normal (path tracer, 4 spp)"});
}

TEST(StabilityDegenerate, NonFiniteRaysHitNothing) {
  SceneDesc d;
  d.materials.push_back(MaterialDesc{});
  ObjectDesc o;
  o.shape = SphereDesc{Vec3(0.0), 1.0};
  o.material = 0;
  d.objects.push_back(o);
  ObjectDesc p;
  p.shape = PlaneDesc{};
  p.material = 0;
  d.objects.push_back(p);
  auto scene = Scene::build(d);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Ray rays[] = {{Vec3(0, 0, -5), Vec3(nan, 0, 1)},
                      {Vec3(nan, 0, -5), Vec3(0, 0, 1)},
                      {Vec3(0, 0, -5), Vec3(0, kInfinity, 1)},
                      {Vec3(1e300, 0, -5), Vec3(-1, 0, 0)}};
  for (const Ray& r : rays) {
    AccelHit hit;
    EXPECT_FALSE(scene->intersect(r, kInfinity, RayKind::Camera, hit));
    EXPECT_FALSE(scene->occluded(r, kInfinity, RayKind::Shadow));
  }
  AccelHit hit;
  EXPECT_TRUE(scene->intersect(Ray{Vec3(0, 0, -5), Vec3(0, 0, 1)}, kInfinity, RayKind::Camera, hit));
  EXPECT_TRUE(scene->intersect(Ray{Vec3(0, 0, -5), Vec3(0, 0, 1)}, nan, RayKind::Camera, hit) == false);
}

}  // namespace
}  // namespace lucent
