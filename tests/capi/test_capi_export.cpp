// lucent_scene_export and the lucent_export_* calls (capi/capi_export.cpp)
// over scenes built in code or loaded from POV-Ray files: tessellation
// accuracy against detail, triangle counts, bounds and orientation,
// transforms, CSG culling and its warning, material and light mapping, the
// camera, the mirror of left-handed scenes and bad arguments.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "capi/capi_internal.h"
#include "core/export/export_mapping.h"
#include "importers/gltf/gltf_importer.h"
#include "importers/pov/pov_importer.h"

// This test links capi_export.cpp without the rest of the library, so it
// provides the one other entry point it calls (as lucent_capi.cpp does).
extern "C" const char* lucent_last_error(void) { return lucent::capi::last_error().c_str(); }

namespace {

using lucent::Vec3;

constexpr double kPi = 3.14159265358979323846;

// A LucentScene over a description (what lucent_scene_load_file makes).
struct Scene {
  std::unique_ptr<LucentScene> scene = std::make_unique<LucentScene>();
  LucentExport* exp = nullptr;
  ~Scene() { lucent_export_release(exp); }
};

std::unique_ptr<Scene> from_desc(const lucent::SceneDesc& d, int detail = 1) {
  auto s = std::make_unique<Scene>();
  lucent::capi::adopt(*s->scene, lucent::SceneDesc(d));
  EXPECT_EQ(lucent_scene_export(s->scene.get(), detail, &s->exp), LUCENT_OK) << lucent_last_error();
  return s;
}

std::unique_ptr<Scene> from_pov(const std::string& text, int detail = 1) {
  lucent::PovOptions o;
  o.warning_sink = [](const lucent::PovWarning&) {};
  return from_desc(lucent::load_pov_string(text, "test.pov", o), detail);
}

int32_t object_count(const Scene& s) {
  int32_t n = -1;
  EXPECT_EQ(lucent_export_object_count(s.exp, &n), LUCENT_OK);
  return n;
}

LucentExportObject object(const Scene& s, int32_t i) {
  LucentExportObject o{};
  EXPECT_EQ(lucent_export_object(s.exp, i, &o), LUCENT_OK) << lucent_last_error();
  return o;
}

std::vector<std::string> warnings(const Scene& s) {
  int32_t n = 0;
  EXPECT_EQ(lucent_export_warning_count(s.exp, &n), LUCENT_OK);
  std::vector<std::string> w;
  for (int32_t i = 0; i < n; ++i) w.push_back(lucent_export_warning(s.exp, i));
  return w;
}

bool any_contains(const std::vector<std::string>& w, const std::string& what) {
  for (const std::string& s : w)
    if (s.find(what) != std::string::npos) return true;
  return false;
}

Vec3 vertex(const LucentExportObject& o, size_t i) {
  return Vec3(o.positions[3 * i], o.positions[3 * i + 1], o.positions[3 * i + 2]);
}

Vec3 normal(const LucentExportObject& o, size_t i) {
  return Vec3(o.normals[3 * i], o.normals[3 * i + 1], o.normals[3 * i + 2]);
}

Vec3 tri_point(const LucentExportObject& o, size_t t, int k) { return vertex(o, o.indices[3 * t + size_t(k)]); }

Vec3 centroid(const LucentExportObject& o, size_t t) {
  return (tri_point(o, t, 0) + tri_point(o, t, 1) + tri_point(o, t, 2)) / 3.0;
}

double signed_volume(const LucentExportObject& o) {
  double v = 0.0;
  for (size_t t = 0; t < o.triangle_count; ++t)
    v += glm::dot(tri_point(o, t, 0), glm::cross(tri_point(o, t, 1), tri_point(o, t, 2)));
  return v / 6.0;
}

void bounds(const LucentExportObject& o, Vec3& lo, Vec3& hi) {
  lo = Vec3(1e30), hi = Vec3(-1e30);
  for (size_t i = 0; i < o.vertex_count; ++i) {
    lo = glm::min(lo, vertex(o, i));
    hi = glm::max(hi, vertex(o, i));
  }
}

void expect_near(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

// The sphere's largest distance error of its faces' centres (the chord error).
double sphere_error(int detail) {
  auto s = from_pov("sphere { <1, 2, 3>, 2 pigment { rgb 1 } }", detail);
  EXPECT_EQ(object_count(*s), 1);
  LucentExportObject o = object(*s, 0);
  Vec3 c(1.0, 2.0, -3.0);  // POV-Ray's left-handed z, mirrored
  for (size_t i = 0; i < o.vertex_count; ++i) {
    EXPECT_NEAR(glm::length(vertex(o, i) - c), 2.0, 1e-5);
    EXPECT_GT(glm::dot(normal(o, i), glm::normalize(vertex(o, i) - c)), 0.99);
  }
  EXPECT_GT(signed_volume(o), 0.0);  // outward-facing after the mirror
  double err = 0.0;
  for (size_t t = 0; t < o.triangle_count; ++t) err = std::max(err, 2.0 - glm::length(centroid(o, t) - c));
  return err;
}

TEST(CApiExport, SphereVerticesOnTheRadiusAndErrorFallsWithDetail) {
  double e1 = sphere_error(1), e2 = sphere_error(2), e4 = sphere_error(4);
  // Measured: a chord error of about 0.9% of the radius at detail 1, falling as 1 / detail^2.
  EXPECT_LT(e1, 0.01 * 2.0);
  EXPECT_LT(e2, 0.3 * e1);
  EXPECT_LT(e4, 0.3 * e2);
}

TEST(CApiExport, BoxHasTwelveTrianglesAndItsBounds) {
  auto s = from_pov("box { <-1, 0, 2>, <3, 1, 5> pigment { rgb 1 } }");
  ASSERT_EQ(object_count(*s), 1);
  LucentExportObject o = object(*s, 0);
  EXPECT_EQ(o.triangle_count, 12u);
  Vec3 lo, hi;
  bounds(o, lo, hi);
  expect_near(lo, Vec3(-1.0, 0.0, -5.0), 1e-6);
  expect_near(hi, Vec3(3.0, 1.0, -2.0), 1e-6);
  EXPECT_NEAR(signed_volume(o), 4.0 * 1.0 * 3.0, 1e-5);
}

TEST(CApiExport, TransformsApply) {
  auto s = from_pov(
      "box { <0, 0, 0>, <2, 1, 1> scale <1, 2, 1> rotate y * 90 translate <10, 0, 0> pigment { rgb 1 } }\n"
      "union { sphere { 0, 1 translate x * 2 } sphere { 0, 1 translate -x * 2 } translate y * 5 "
      "pigment { rgb 1 } }");
  ASSERT_EQ(object_count(*s), 2);
  Vec3 lo, hi;
  bounds(object(*s, 0), lo, hi);
  // POV-Ray's rotate y*90 takes x to -z; scale doubles y; then the mirror negates z.
  expect_near(lo, Vec3(10.0, 0.0, 0.0), 1e-6);
  expect_near(hi, Vec3(11.0, 2.0, 2.0), 1e-6);
  EXPECT_GT(signed_volume(object(*s, 0)), 0.0);
  bounds(object(*s, 1), lo, hi);  // the parent's translate reaches both children
  expect_near(lo, Vec3(-3.0, 4.0, -1.0), 1e-3);
  expect_near(hi, Vec3(3.0, 6.0, 1.0), 1e-3);
  EXPECT_EQ(object(*s, 1).exact, 1);
}

TEST(CApiExport, CsgDifferenceCullsAndWarns) {
  auto s = from_pov(
      "difference { box { -1, 1 } sphere { <1, 1, -1>, 1 } pigment { rgb 1 } }");
  ASSERT_EQ(object_count(*s), 1);
  LucentExportObject o = object(*s, 0);
  EXPECT_EQ(o.exact, 0);
  EXPECT_TRUE(any_contains(warnings(*s), "difference approximated")) << warnings(*s).size();
  Vec3 corner(1.0, 1.0, 1.0);  // the sphere's centre after the mirror
  size_t cavity = 0;
  for (size_t t = 0; t < o.triangle_count; ++t) {
    Vec3 c = centroid(o, t);
    double r = glm::length(c - corner);
    // Box faces inside the sphere are gone; the sphere's faces left lie inside the box.
    if (std::abs(r - 1.0) > 0.05) {
      EXPECT_GT(r, 1.0) << "a box face inside the subtracted sphere";
    }
    if (std::abs(r - 1.0) < 0.02) {
      ++cavity;
      EXPECT_LE(std::max({std::abs(c.x), std::abs(c.y), std::abs(c.z)}), 1.0 + 1e-9);
    }
  }
  EXPECT_GT(cavity, 50u);  // an eighth of the sphere remains as the cavity
  // Cut along the sphere, the surface is closed: measured 7.4810 at detail 1 (exact 7.4764).
  EXPECT_NEAR(signed_volume(o), 8.0 - 4.0 / 3.0 * kPi / 8.0, 0.01);
}

TEST(CApiExport, MaterialsMapToTheNearestPbr) {
  auto s = from_pov(
      "sphere { 0, 1 pigment { rgb <1, 0, 0> } finish { phong 0.8 phong_size 60 } }\n"
      "sphere { 0, 1 pigment { rgb <0, 0, 1> } }\n"
      "sphere { 0, 1 pigment { rgbf <1, 1, 1, 0.9> } interior { ior 1.5 } }\n"
      "sphere { 0, 1 pigment { rgb <0.8, 0.6, 0.2> } finish { reflection 1 metallic } }\n"
      "sphere { 0, 1 pigment { rgb 1 } finish { ambient 1 diffuse 0 } }\n");
  ASSERT_EQ(object_count(*s), 5);
  LucentPbrMaterial red = object(*s, 0).material;
  EXPECT_EQ(red.struct_size, sizeof(LucentPbrMaterial));
  EXPECT_FLOAT_EQ(red.base_color[0], 1.0f);
  EXPECT_FLOAT_EQ(red.base_color[1], 0.0f);
  EXPECT_FLOAT_EQ(red.base_color[2], 0.0f);
  EXPECT_NEAR(red.roughness, std::pow(2.0 / 62.0, 0.25), 1e-6);
  EXPECT_EQ(red.metallic, 0.0f);
  EXPECT_EQ(red.base_color_texture, -1);
  EXPECT_EQ(object(*s, 0).exact, 0);
  EXPECT_TRUE(any_contains(warnings(*s), "highlight"));

  LucentExportObject matte = object(*s, 1);
  EXPECT_EQ(matte.exact, 1);
  EXPECT_FLOAT_EQ(matte.material.base_color[2], 1.0f);
  EXPECT_EQ(matte.material.roughness, 1.0f);

  LucentPbrMaterial glass = object(*s, 2).material;
  EXPECT_NEAR(glass.transmission, 0.9, 1e-6);
  EXPECT_NEAR(glass.ior, 1.5, 1e-6);

  LucentPbrMaterial gold = object(*s, 3).material;
  EXPECT_EQ(gold.metallic, 1.0f);
  EXPECT_EQ(gold.roughness, 0.0f);
  EXPECT_NEAR(gold.base_color[1], 0.6, 1e-6);

  LucentPbrMaterial glow = object(*s, 4).material;
  EXPECT_NEAR(glow.emission[0], 1.0, 1e-6);
  EXPECT_TRUE(any_contains(warnings(*s), "read as emission"));
}

TEST(CApiExport, CameraRoundTrip) {
  auto s = from_pov("camera { location <0, 1, -5> look_at <0, 1, 0> angle 60 }\nsphere { 0, 1 }");
  LucentCamera c{};
  ASSERT_EQ(lucent_export_camera(s->exp, &c), LUCENT_OK);
  EXPECT_EQ(c.struct_size, sizeof(LucentCamera));
  EXPECT_EQ(c.kind, LUCENT_CAMERA_PERSPECTIVE);
  expect_near(Vec3(c.position[0], c.position[1], c.position[2]), Vec3(0.0, 1.0, 5.0), 1e-5);
  Vec3 f = glm::normalize(Vec3(c.forward[0], c.forward[1], c.forward[2]));
  expect_near(f, Vec3(0.0, 0.0, -1.0), 1e-6);
  Vec3 up(c.up[0], c.up[1], c.up[2]);
  EXPECT_GT(up.y, 0.99 * glm::length(up));
  // angle 60 is the horizontal field of view across POV-Ray's default right <1.33, 0, 0>.
  EXPECT_NEAR(c.aspect, 1.33, 1e-6);
  EXPECT_NEAR(c.yfov, 2.0 * std::atan(std::tan(kPi / 6.0) / 1.33), 1e-6);
  // Right-handed after the mirror: forward x up points to the image's right (+x).
  EXPECT_GT(glm::cross(f, up).x, 0.0);

  auto o = from_pov("camera { orthographic location <0, 0, -5> look_at 0 right x * 8 up y * 6 }\nsphere { 0, 1 }");
  ASSERT_EQ(lucent_export_camera(o->exp, &c), LUCENT_OK);
  EXPECT_EQ(c.kind, LUCENT_CAMERA_ORTHOGRAPHIC);
  EXPECT_NEAR(c.ortho_scale, 8.0, 1e-4);
  EXPECT_NEAR(c.aspect, 8.0 / 6.0, 1e-4);
}

TEST(CApiExport, RightHandedCameraIsNotMirrored) {
  auto s = from_pov("camera { location <0, 0, -5> look_at 0 right -x * 4/3 }\nsphere { <0, 0, 3>, 1 }");
  LucentExportObject o = object(*s, 0);
  Vec3 lo, hi;
  bounds(o, lo, hi);
  EXPECT_NEAR(lo.z, 2.0, 1e-6);
  EXPECT_NEAR(hi.z, 4.0, 1e-6);
  LucentCamera c{};
  ASSERT_EQ(lucent_export_camera(s->exp, &c), LUCENT_OK);
  EXPECT_NEAR(c.position[2], -5.0, 1e-6);
}

TEST(CApiExport, LightsConvert) {
  auto s = from_pov(
      "light_source { <0, 10, 0> color rgb <1, 0.5, 0.25> }\n"
      "light_source { <0, 5, 0> color rgb 1 spotlight point_at <0, 0, 0> radius 10 falloff 20 }\n"
      "light_source { <0, 10, 10> color rgb 2 parallel point_at <0, 0, 0> }\n"
      "light_source { <0, 4, 0> color rgb 1 area_light <2, 0, 0>, <0, 0, 1>, 3, 3 }\n"
      "sphere { 0, 1 }");
  int32_t n = 0;
  ASSERT_EQ(lucent_export_light_count(s->exp, &n), LUCENT_OK);
  ASSERT_EQ(n, 4);
  LucentLight l{};
  ASSERT_EQ(lucent_export_light(s->exp, 0, &l), LUCENT_OK);
  EXPECT_EQ(l.kind, LUCENT_LIGHT_POINT);
  // At the reference distance d = 10 (to the sphere's centre): I = colour * 0.6 * pi * d^2.
  EXPECT_NEAR(l.intensity[0], 0.6 * kPi * 100.0, 1e-2);
  EXPECT_NEAR(l.intensity[1], 0.5 * 0.6 * kPi * 100.0, 1e-2);
  EXPECT_NEAR(l.position[1], 10.0, 1e-6);
  // So a white light's irradiance I / d^2 on a surface of albedo rho gives POV-Ray's rho * 0.6.
  ASSERT_EQ(lucent_export_light(s->exp, 1, &l), LUCENT_OK);
  EXPECT_EQ(l.kind, LUCENT_LIGHT_SPOT);
  EXPECT_NEAR(l.inner_cone, 10.0 * kPi / 180.0, 1e-6);
  EXPECT_NEAR(l.outer_cone, 20.0 * kPi / 180.0, 1e-6);
  EXPECT_NEAR(l.direction[1], -1.0, 1e-6);
  ASSERT_EQ(lucent_export_light(s->exp, 2, &l), LUCENT_OK);
  EXPECT_EQ(l.kind, LUCENT_LIGHT_DIRECTIONAL);
  EXPECT_NEAR(l.intensity[0], 2.0 * 0.6 * kPi, 1e-4);
  // Travels from <0, 10, 10> to the origin; z mirrored.
  EXPECT_NEAR(l.direction[1], -std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(l.direction[2], std::sqrt(0.5), 1e-6);
  ASSERT_EQ(lucent_export_light(s->exp, 3, &l), LUCENT_OK);
  EXPECT_NEAR(l.radius, 1.0, 1e-6);
  EXPECT_TRUE(any_contains(warnings(*s), "area light"));
}

TEST(CApiExport, BadArgumentsGiveErrors) {
  LucentExport* exp = reinterpret_cast<LucentExport*>(1);
  EXPECT_EQ(lucent_scene_export(nullptr, 1, &exp), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(exp, nullptr);
  EXPECT_NE(std::string(lucent_last_error()), "");
  auto s = from_pov("sphere { 0, 1 }");
  EXPECT_EQ(lucent_scene_export(s->scene.get(), 0, &exp), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_scene_export(s->scene.get(), 1, nullptr), LUCENT_ERROR_INVALID_ARGUMENT);
  int32_t n = 0;
  EXPECT_EQ(lucent_export_object_count(nullptr, &n), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_export_object_count(s->exp, nullptr), LUCENT_ERROR_INVALID_ARGUMENT);
  LucentExportObject o;
  EXPECT_EQ(lucent_export_object(s->exp, 1, &o), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(lucent_last_error()).find("out of range"), std::string::npos);
  EXPECT_EQ(lucent_export_object(s->exp, -1, &o), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_export_object(s->exp, 0, nullptr), LUCENT_ERROR_INVALID_ARGUMENT);
  LucentLight l;
  EXPECT_EQ(lucent_export_light(s->exp, 0, &l), LUCENT_ERROR_INVALID_ARGUMENT);  // no lights
  EXPECT_EQ(lucent_export_light_count(nullptr, &n), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lucent_export_camera(nullptr, nullptr), LUCENT_ERROR_INVALID_ARGUMENT);
  EXPECT_STREQ(lucent_export_warning(s->exp, 99), "");
  EXPECT_STREQ(lucent_export_warning(nullptr, 0), "");
  EXPECT_EQ(lucent_export_warning_count(nullptr, &n), LUCENT_ERROR_INVALID_ARGUMENT);
  lucent_export_release(nullptr);

  // A malformed shape is a scene error with its location.
  lucent::SceneDesc d;
  lucent::ObjectDesc bad;
  bad.shape = lucent::SphereDesc{Vec3(0.0), -1.0};
  bad.loc = {"x.pov", 7, 3};
  d.objects.push_back(bad);
  Scene b;
  lucent::capi::adopt(*b.scene, lucent::SceneDesc(d));
  EXPECT_EQ(lucent_scene_export(b.scene.get(), 1, &b.exp), LUCENT_ERROR_SCENE);
  EXPECT_NE(std::string(lucent_last_error()).find("x.pov:7"), std::string::npos) << lucent_last_error();
}

TEST(CApiExport, EveryShapeTessellatesOutwards) {
  auto s = from_pov(
      "cylinder { <0, 0, 0>, <0, 2, 0>, 1 }\n"
      "cone { <0, 0, 0>, 1, <0, 2, 0>, 0.5 }\n"
      "torus { 2, 0.5 }\n"
      "prism { linear_sweep linear_spline 0, 2, 5, <0, 0>, <1, 0>, <1, 1>, <0, 1>, <0, 0> }\n"
      "prism { cubic_spline 0, 1, 7, <0, -1>, <1, 0>, <0, 1>, <-1, 0>, <0, -1>, <1, 0>, <0, 1> }\n"
      "sor { 5, <1, -1>, <1, 0>, <1, 1>, <1, 2>, <1, 3> }\n"
      "lathe { linear_spline 4, <0, 0>, <1, 0>, <1, 1>, <0, 1> }\n"
      "superellipsoid { <0.5, 0.5> }\n"
      "disc { <0, 0, 0>, <0, 1, 0>, 2, 1 }\n"
      "polygon { 5, <0, 0>, <2, 0>, <2, 1>, <0, 1>, <0, 0> }\n");
  ASSERT_EQ(object_count(*s), 10);
  // Closed shapes: volume against the exact one.
  EXPECT_NEAR(signed_volume(object(*s, 0)), kPi * 2.0, 0.03 * kPi * 2.0);
  EXPECT_NEAR(signed_volume(object(*s, 1)), kPi * 2.0 / 3.0 * (1.0 + 0.5 + 0.25), 0.05);
  EXPECT_NEAR(signed_volume(object(*s, 2)), 2.0 * kPi * kPi * 2.0 * 0.25, 0.05 * 12.3);
  EXPECT_NEAR(signed_volume(object(*s, 3)), 2.0, 1e-6);
  EXPECT_GT(signed_volume(object(*s, 4)), 1.0);
  EXPECT_NEAR(signed_volume(object(*s, 5)), 2.0 * kPi, 0.03 * 2.0 * kPi);  // r = 1 from y = 0 to 2
  EXPECT_NEAR(signed_volume(object(*s, 6)), kPi, 0.05);
  EXPECT_GT(signed_volume(object(*s, 7)), 4.0);  // between the octahedron (1.33) and the cube (8)
  EXPECT_LT(signed_volume(object(*s, 7)), 8.0);
  // The torus' vertices lie on its tube.
  LucentExportObject t = object(*s, 2);
  for (size_t i = 0; i < t.vertex_count; ++i) {
    Vec3 p = vertex(t, i);
    double ring = std::hypot(p.x, p.z) - 2.0;
    EXPECT_NEAR(std::hypot(ring, p.y), 0.5, 1e-5);
  }
  // The annulus: area pi (4 - 1) facing +y.
  LucentExportObject d = object(*s, 8);
  double area = 0.0;
  for (size_t i = 0; i < d.triangle_count; ++i)
    area += glm::cross(tri_point(d, i, 1) - tri_point(d, i, 0), tri_point(d, i, 2) - tri_point(d, i, 0)).y / 2;
  EXPECT_NEAR(area, 3.0 * kPi, 0.05 * 3.0 * kPi);
  EXPECT_EQ(object(*s, 9).triangle_count, 2u);
}

TEST(CApiExport, PrismHolesStayOpenInTheCaps) {
  // A 4 x 4 square with a 2 x 2 square hole, 1 high: volume 12, cap area 12 each.
  auto s = from_pov(
      "prism { linear_sweep linear_spline 0, 1, 10, <-2, -2>, <2, -2>, <2, 2>, <-2, 2>, <-2, -2>, "
      "<-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1> }");
  LucentExportObject o = object(*s, 0);
  EXPECT_NEAR(signed_volume(o), 12.0, 1e-6);
  double top = 0.0;
  for (size_t t = 0; t < o.triangle_count; ++t) {
    Vec3 n = glm::cross(tri_point(o, t, 1) - tri_point(o, t, 0), tri_point(o, t, 2) - tri_point(o, t, 0));
    if (n.y > 0.0 && centroid(o, t).y > 0.99) top += 0.5 * n.y;
    if (std::abs(centroid(o, t).y - 1.0) < 1e-9) {
      EXPECT_FALSE(std::abs(centroid(o, t).x) < 1.0 && std::abs(centroid(o, t).z) < 1.0) << "a cap over the hole";
    }
  }
  EXPECT_NEAR(top, 12.0, 1e-6);

  // The same outline as a polygon: area 12, nothing over the hole.
  auto p = from_pov(
      "polygon { 10, <-2, -2>, <2, -2>, <2, 2>, <-2, 2>, <-2, -2>, <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1> }");
  LucentExportObject g = object(*p, 0);
  double area = 0.0;
  for (size_t t = 0; t < g.triangle_count; ++t) {
    area += 0.5 * glm::length(glm::cross(tri_point(g, t, 1) - tri_point(g, t, 0), tri_point(g, t, 2) - tri_point(g, t, 0)));
    EXPECT_FALSE(std::abs(centroid(g, t).x) < 1.0 && std::abs(centroid(g, t).y) < 1.0) << "a face over the hole";
  }
  EXPECT_NEAR(area, 12.0, 1e-6);
}

TEST(CApiExport, SelfCrossingPolygonFillsEvenOdd) {
  // A pentagram (points 0, 2, 4, 1, 3 of a pentagon): its centre pentagon is outside.
  std::string pts;
  for (int k : {0, 2, 4, 1, 3, 0}) {
    double a = kPi / 2.0 + 2.0 * kPi * k / 5.0;
    pts += ", <" + std::to_string(std::cos(a)) + ", " + std::to_string(std::sin(a)) + ">";
  }
  auto s = from_pov("polygon { 6" + pts + " }");
  LucentExportObject o = object(*s, 0);
  ASSERT_GT(o.triangle_count, 100u);
  double area = 0.0;
  for (size_t t = 0; t < o.triangle_count; ++t) {
    Vec3 c = centroid(o, t);
    EXPECT_GT(std::hypot(c.x, c.y), 0.3) << "a face over the centre pentagon";
    area += 0.5 * glm::length(glm::cross(tri_point(o, t, 1) - tri_point(o, t, 0), tri_point(o, t, 2) - tri_point(o, t, 0)));
  }
  // Five tips of the unit pentagram: 1.1226 - 0.3469 (the centre pentagon) = 0.7757.
  EXPECT_NEAR(area, 0.7757, 0.01);
  EXPECT_TRUE(any_contains(warnings(*s), "self-crossing"));
}

TEST(CApiExport, PlanesAreFiniteSquaresWithAWarning) {
  auto s = from_pov("plane { y, -1 pigment { rgb 1 } }\nsphere { 0, 1 }");
  ASSERT_EQ(object_count(*s), 2);
  LucentExportObject p = object(*s, 0);
  for (size_t i = 0; i < p.vertex_count; ++i) EXPECT_NEAR(vertex(p, i).y, -1.0, 1e-6);
  Vec3 lo, hi;
  bounds(p, lo, hi);
  EXPECT_GE(hi.x - lo.x, 20.0);
  EXPECT_TRUE(any_contains(warnings(*s), "plane: a finite square"));
  EXPECT_EQ(p.exact, 0);
}

TEST(CApiExport, IntersectionKeepsTheLens) {
  auto s = from_pov("intersection { sphere { <-0.5, 0, 0>, 1 } sphere { <0.5, 0, 0>, 1 } }");
  LucentExportObject o = object(*s, 0);
  for (size_t t = 0; t < o.triangle_count; ++t) EXPECT_LT(std::abs(centroid(o, t).x), 0.5 + 1e-9);
  // The lens of two unit spheres 1 apart: 2 * pi * (2 - 0.5)^2 * (4 + 0.5) / 12 ~ 5 pi / 12.
  // Measured 1.285 at detail 1, 1.3075 at detail 4 (the spheres' chords).
  EXPECT_NEAR(signed_volume(o), 5.0 * kPi / 12.0, 0.03);
}

TEST(CApiExport, BlobsAndQuadricsArePolygonized) {
  // One spherical component: the field 2 (1 - (d / 2)^2)^2 equals 0.5 at d = 2 sqrt(1 - sqrt(1/4)).
  auto s = from_pov(
      "blob { threshold 0.5 sphere { <0, 0, 0>, 2, 2 } }\n"
      "quadric { <1, 1, 1>, <0, 0, 0>, <0, 0, 0>, -1 translate <0, 0, 4> }\n"
      "sphere { <0, 0, 9>, 1 }");
  ASSERT_EQ(object_count(*s), 3);
  LucentExportObject b = object(*s, 0);
  ASSERT_GT(b.triangle_count, 100u);
  double r = 2.0 * std::sqrt(0.5);
  for (size_t i = 0; i < b.vertex_count; ++i) {
    EXPECT_NEAR(glm::length(vertex(b, i)), r, 0.02 * r);
    EXPECT_GT(glm::dot(normal(b, i), glm::normalize(vertex(b, i))), 0.99);
  }
  EXPECT_NEAR(signed_volume(b), 4.0 / 3.0 * kPi * r * r * r, 0.05 * 4.0 / 3.0 * kPi * r * r * r);
  EXPECT_EQ(b.exact, 0);
  EXPECT_TRUE(any_contains(warnings(*s), "blob polygonized"));
  LucentExportObject q = object(*s, 1);  // the unit sphere quadric, within the scene's bounds
  ASSERT_GT(q.triangle_count, 100u);
  for (size_t i = 0; i < q.vertex_count; ++i) EXPECT_NEAR(glm::length(vertex(q, i) - Vec3(0, 0, -4)), 1.0, 0.03);
  EXPECT_GT(signed_volume(q), 0.9 * 4.0 / 3.0 * kPi);
}

TEST(CApiExport, GltfMaterialsMapDirectly) {
  std::string path = LUCENT_SOURCE_DIR "/reference/cycles/scenes/spheres.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  lucent::SceneDesc d = lucent::load_gltf_scene(path);
  auto s = from_desc(d);
  ASSERT_GT(object_count(*s), 0);
  LucentCamera c{};
  ASSERT_EQ(lucent_export_camera(s->exp, &c), LUCENT_OK);
  EXPECT_NEAR(c.position[0], float(d.camera.location.x), 1e-5);  // right-handed: not mirrored
  EXPECT_NEAR(c.position[2], float(d.camera.location.z), 1e-5);
  for (int32_t i = 0; i < object_count(*s); ++i) EXPECT_EQ(object(*s, i).exact, 1);
}

TEST(CApiExport, ReferenceScenesExport) {
  int done = 0;
  for (const char* name : {"whitted_classic.pov", "quadric_shapes.pov", "lathe_sor_vase.pov", "prism_splines.pov",
                           "polygon_star.pov", "superellipsoid_row.pov", "clipped_by_sphere.pov",
                           "blob_components.pov", "mesh2_texture_list.pov", "layered_textures.pov",
                           "shapes_inc_transforms.pov", "radiosity_cornell_box.pov"}) {
    std::string path = std::string(LUCENT_SOURCE_DIR) + "/reference/pov/scenes/" + name;
    if (!std::filesystem::exists(path)) continue;
    lucent::PovOptions o;
    o.warning_sink = [](const lucent::PovWarning&) {};
    lucent::SceneDesc d;
    try {
      d = lucent::load_pov_scene(path, o);
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << ": " << e.what();
      continue;
    }
    auto s = from_desc(d);
    ASSERT_NE(s->exp, nullptr) << name;
    EXPECT_GT(object_count(*s), 0) << name;
    for (int32_t i = 0; i < object_count(*s); ++i) {
      LucentExportObject obj = object(*s, i);
      for (size_t k = 0; k < obj.vertex_count * 3; ++k) ASSERT_TRUE(std::isfinite(obj.positions[k])) << name;
      for (size_t k = 0; k < obj.triangle_count * 3; ++k) ASSERT_LT(obj.indices[k], obj.vertex_count) << name;
    }
    ++done;
  }
  EXPECT_GE(done, 8);
}

}  // namespace
