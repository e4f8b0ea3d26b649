// glTF scene graph import: TRS and matrix hierarchies, instancing, scene
// selection, cameras (given and default framing), KHR_lights_punctual unit
// conversion and the default environment.
#include <glm/gtc/quaternion.hpp>

#include "tests/gltf/gltf_test_util.h"

namespace lucent::gltf_test {
namespace {

SceneDesc load(const json& doc, GltfOptions o = {}) {
  std::vector<std::string> w;
  o.warnings = &w;
  return load_gltf_scene(write_gltf(doc), o);
}

void expect_near(const Vec3& a, const Vec3& b, double tol = 1e-9) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

// A parent with TRS (translate, rotate 90 degrees about z, scale 2) and a
// child with the same as a column-major matrix; both place the mesh.
TEST(GltfScene, TrsAndMatrixHierarchyAndInstancing) {
  Bin bin;
  json doc = triangle_doc(bin);
  double h = std::sqrt(0.5);
  json parent = {{"mesh", 0},
                 {"translation", {1, 2, 3}},
                 {"rotation", {0, 0, h, h}},
                 {"scale", {2, 2, 2}},
                 {"children", {1}}};
  // The child: translate (10, 0, 0) as a matrix.
  json child = {{"mesh", 0}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, 0, 0, 1}}};
  doc["nodes"] = json::array({parent, child});
  SceneDesc s = load(with_buffer(doc, bin));
  ASSERT_EQ(s.meshes.size(), 1u);  // instanced, not copied
  ASSERT_EQ(s.objects.size(), 2u);
  for (const ObjectDesc& o : s.objects) EXPECT_EQ(std::get<MeshRefDesc>(o.shape).mesh, 0);
  // Parent: (1, 0, 0) -> scale (2, 0, 0) -> rotate (0, 2, 0) -> translate (1, 4, 3).
  expect_near(s.objects[0].transform.point(Vec3(1, 0, 0)), Vec3(1, 4, 3));
  // Child: (0, 0, 0) -> (10, 0, 0) -> parent: (20, 0, 0) -> (0, 20, 0) -> (1, 22, 3).
  expect_near(s.objects[1].transform.point(Vec3(0, 0, 0)), Vec3(1, 22, 3));
}

TEST(GltfScene, NegativeScaleIsPassedThrough) {
  Bin bin;
  json doc = triangle_doc(bin);
  doc["nodes"][0]["scale"] = {-1, 1, 1};
  SceneDesc s = load(with_buffer(doc, bin));
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_LT(glm::determinant(s.objects[0].transform.matrix()), 0.0);
}

TEST(GltfScene, SceneSelection) {
  Bin bin;
  json doc = triangle_doc(bin);
  doc["nodes"] =
      json::array({{{"mesh", 0}}, {{"mesh", 0}, {"translation", {5, 0, 0}}}, {{"mesh", 0}}});
  doc["scenes"] = json::array({{{"nodes", {0}}}, {{"nodes", {1, 2}}}});
  doc["scene"] = 1;
  doc = with_buffer(doc, bin);
  EXPECT_EQ(load(doc).objects.size(), 2u);  // the file's `scene`
  GltfOptions o;
  o.scene = 0;
  EXPECT_EQ(load(doc, o).objects.size(), 1u);
  o.scene = 2;
  EXPECT_THROW(load(doc, o), Error);
  doc.erase("scene");
  EXPECT_EQ(load(doc).objects.size(), 1u);  // no `scene`: scene 0
}

TEST(GltfScene, PerspectiveAndOrthographicCameras) {
  Bin bin;
  json doc = triangle_doc(bin);
  doc["cameras"] =
      json::array({{{"type", "perspective"},
                    {"perspective", {{"yfov", 0.5}, {"znear", 0.1}, {"aspectRatio", 2.0}}}},
                   {{"type", "orthographic"},
                    {"orthographic", {{"xmag", 3}, {"ymag", 2}, {"znear", 0}, {"zfar", 10}}}},
                   {{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 0.1}}}}});
  // Camera 0 at (0, 0, 5) turned 90 degrees about y: looks down -x.
  double h = std::sqrt(0.5);
  doc["nodes"] =
      json::array({{{"mesh", 0}},
                   {{"camera", 0}, {"translation", {0, 0, 5}}, {"rotation", {0, h, 0, h}}},
                   {{"camera", 1}},
                   {{"camera", 2}}});
  doc["scenes"] = json::array({{{"nodes", {0, 1, 2, 3}}}});
  doc = with_buffer(doc, bin);
  SceneDesc s = load(doc);
  const CameraDesc& c = s.camera;
  EXPECT_EQ(c.kind, CameraDesc::Kind::Perspective);
  expect_near(c.location, Vec3(0, 0, 5));
  expect_near(c.direction, Vec3(-1, 0, 0));
  expect_near(c.up, Vec3(0, 2 * std::tan(0.25), 0));
  expect_near(c.right,
              Vec3(0, 0, -2 * 2 * std::tan(0.25)));  // aspect 2, +x of the camera is world -z
  GltfOptions o;
  o.camera = 1;
  CameraDesc ortho = load(doc, o).camera;
  EXPECT_EQ(ortho.kind, CameraDesc::Kind::Orthographic);
  expect_near(ortho.up, Vec3(0, 4, 0));
  expect_near(ortho.right, Vec3(6, 0, 0));
  expect_near(ortho.direction, Vec3(0, 0, -1));
  o.camera = 2;  // no aspectRatio: the render's (320 x 240)
  o.image_width = 400;
  o.image_height = 100;
  CameraDesc p2 = load(doc, o).camera;
  expect_near(p2.right, Vec3(4 * 2 * std::tan(0.5), 0, 0));
  o.camera = 7;
  EXPECT_THROW(load(doc, o), Error);
}

// Without a camera: look down -Z at the bounds, every corner inside the view.
TEST(GltfScene, DefaultCameraFramesTheBounds) {
  Bin bin;
  json doc = triangle_doc(bin);
  doc["nodes"] = json::array({{{"mesh", 0}, {"translation", {10, 20, -30}}, {"scale", {4, 4, 4}}}});
  for (int w : {320, 100}) {
    GltfOptions o;
    o.image_width = w;
    o.image_height = 240;
    SceneDesc s = load(with_buffer(doc, bin), o);
    const CameraDesc& c = s.camera;
    expect_near(glm::normalize(c.direction), Vec3(0, 0, -1));
    for (Vec3 local : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}) {
      Vec3 p = s.objects[0].transform.point(local) - c.location;
      double depth = glm::dot(p, glm::normalize(c.direction));
      ASSERT_GT(depth, 0.0);
      double x = glm::dot(p, glm::normalize(c.right)) / depth / glm::length(c.right);
      double y = glm::dot(p, glm::normalize(c.up)) / depth / glm::length(c.up);
      EXPECT_LE(std::abs(x), 0.5) << w;
      EXPECT_LE(std::abs(y), 0.5) << w;
    }
    EXPECT_NEAR(glm::length(c.right) / glm::length(c.up), w / 240.0, 1e-12);
  }
}

// KHR_lights_punctual: candela / 683 = W/sr (Blender's exporter writes
// P / (4 pi) * 683 cd for a P-watt point light), lux / 683 = W/m^2.
TEST(GltfScene, PunctualLightsInCyclesUnits) {
  Bin bin;
  json doc = triangle_doc(bin);
  double watts = 1000.0;
  double cd = watts / (4.0 * kPi) * 683.0;
  doc["extensionsUsed"] = {"KHR_lights_punctual"};
  doc["extensions"] = {
      {"KHR_lights_punctual",
       {{"lights", json::array({{{"type", "point"}, {"intensity", cd}, {"color", {1, 0.5, 0.25}}},
                                {{"type", "spot"},
                                 {"intensity", 683.0},
                                 {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}},
                                {{"type", "directional"}, {"intensity", 3.0 * 683.0}}})}}}};
  double h = std::sqrt(0.5);
  doc["nodes"] = json::array(
      {{{"mesh", 0}},
       {{"translation", {1, 2, 3}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}},
       {{"rotation", {-h, 0, 0, h}}, {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}},
       {{"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}}});
  doc["scenes"] = json::array({{{"nodes", {0, 1, 2, 3}}}});
  SceneDesc s = load(with_buffer(doc, bin));
  ASSERT_EQ(s.physical_lights.size(), 3u);
  const PhysicalLightDesc& p = s.physical_lights[0];
  EXPECT_EQ(p.kind, PhysicalLightDesc::Kind::Point);
  expect_near(p.position, Vec3(1, 2, 3));
  expect_near(p.intensity, Vec3(1, 0.5, 0.25) * (watts / (4.0 * kPi)));
  EXPECT_EQ(p.radius, 0.0);
  const PhysicalLightDesc& sp = s.physical_lights[1];
  EXPECT_EQ(sp.kind, PhysicalLightDesc::Kind::Spot);
  expect_near(sp.intensity, Vec3(1.0));
  expect_near(sp.direction, Vec3(0, -1, 0));  // -z turned -90 degrees about x: down
  EXPECT_DOUBLE_EQ(sp.inner_cone, 0.2);
  EXPECT_DOUBLE_EQ(sp.outer_cone, 0.6);
  EXPECT_EQ(s.physical_lights[2].kind, PhysicalLightDesc::Kind::Directional);
  expect_near(s.physical_lights[2].intensity, Vec3(3.0));
  EXPECT_TRUE(s.environment.empty());  // lights and no --env: no environment
}

// A light's radius may travel in its extras (Blender's exporter writes a
// custom property `blender_radius` there with export_extras); a bad one is an
// error with its JSON path.
TEST(GltfScene, LightRadiusFromExtras) {
  Bin bin;
  json doc = triangle_doc(bin);
  doc["extensionsUsed"] = {"KHR_lights_punctual"};
  doc["extensions"] = {
      {"KHR_lights_punctual",
       {{"lights", json::array({{{"type", "point"}, {"intensity", 1.0}, {"extras", {{"blender_radius", 0.3}}}},
                                {{"type", "point"}, {"intensity", 1.0}, {"extras", {{"radius", -1}}}}})}}}};
  doc["nodes"] = json::array({{{"mesh", 0}}, {{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}}});
  doc["scenes"] = json::array({{{"nodes", {0, 1}}}});
  SceneDesc s = load(with_buffer(doc, bin));
  ASSERT_EQ(s.physical_lights.size(), 1u);
  EXPECT_DOUBLE_EQ(s.physical_lights[0].radius, 0.3);
  doc["nodes"][1]["extensions"]["KHR_lights_punctual"]["light"] = 1;
  try {
    load(with_buffer(doc, bin));
    FAIL() << "a negative radius loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("lights[1].extras.radius"), std::string::npos) << e.what();
  }
}

TEST(GltfScene, EnvironmentDefaultsAndOptions) {
  Bin bin;
  json doc = with_buffer(triangle_doc(bin), bin);
  SceneDesc s = load(doc);
  ASSERT_EQ(s.environment.size(), 1u);  // no lights: white
  EXPECT_EQ(s.environment[0].color, Color(1.0));
  EXPECT_EQ(s.environment[0].image, -1);
  GltfOptions o;
  o.env_color = Color(0.5, 0.25, 0.125);
  o.env_strength = 3.0;
  SceneDesc s2 = load(doc, o);
  ASSERT_EQ(s2.environment.size(), 1u);
  EXPECT_EQ(s2.environment[0].color, Color(0.5, 0.25, 0.125));
  EXPECT_EQ(s2.environment[0].strength, 3.0);
  o.env_file = "/nonexistent/sky.hdr";
  EXPECT_THROW(load(doc, o), Error);
}

}  // namespace
}  // namespace lucent::gltf_test
