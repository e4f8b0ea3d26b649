// The built Scene's query interface: nearest hits over analytic solids,
// unbounded solids and instanced meshes; full surface data for the winner;
// visibility flags per ray kind; and builder errors that carry the source
// location of the offending input.
#include <gtest/gtest.h>

#include "core/base/error.h"
#include "core/scene/scene.h"

namespace lucent {
namespace {

MeshDesc unit_quad() {  // the square [-1,1]^2 at z = 0, facing -z
  MeshDesc m;
  m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  m.indices = {0, 2, 1, 0, 3, 2};
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  return m;
}

SceneDesc base_scene() {
  SceneDesc s;
  s.materials.push_back(MaterialDesc{});
  s.materials.back().name = "grey";
  return s;
}

TEST(SceneQueries, OneMeshPlacedManyTimesIsHitEverywhere) {
  SceneDesc s = base_scene();
  s.meshes.push_back(unit_quad());
  for (int i = 0; i < 100; ++i) {
    ObjectDesc o;
    o.shape = MeshRefDesc{0};
    o.transform = Transform::scale(Vec3(0.25)).then(Transform::translate({double(i % 10), double(i / 10), 5.0 + i}));
    o.material = 0;
    s.objects.push_back(o);
  }
  auto scene = Scene::build(s);
  for (int i = 0; i < 100; ++i) {
    Ray r{{double(i % 10), double(i / 10), 0.0}, {0.0, 0.0, 1.0}};
    AccelHit hit;
    ASSERT_TRUE(scene->intersect(r, kInfinity, RayKind::Camera, hit)) << i;
    EXPECT_EQ(hit.object, i);
    EXPECT_TRUE(hit.is_mesh());
    EXPECT_NEAR(hit.t, 5.0 + i, 1e-5);
    SurfacePoint sp = scene->surface(r, hit);
    EXPECT_NEAR(sp.point.z, 5.0 + i, 1e-9);  // recomputed in double from barycentrics
    EXPECT_NEAR(std::fabs(sp.geometric_normal.z), 1.0, 1e-12);
    EXPECT_NEAR(sp.uv.x, 0.5, 1e-6);
    EXPECT_EQ(sp.material->single()->finish.diffuse, 0.6);
  }
}

TEST(SceneQueries, NearestAmongSolidsPlanesAndMeshes) {
  SceneDesc s = base_scene();
  ObjectDesc plane;  // unbounded: tested outside the BVH
  plane.shape = PlaneDesc{{0, 0, -1}, -10.0};  // z = 10
  s.objects.push_back(plane);
  ObjectDesc sphere;
  sphere.shape = SphereDesc{{0, 0, 6}, 1.0};
  s.objects.push_back(sphere);
  s.meshes.push_back(unit_quad());
  ObjectDesc quad;
  quad.shape = MeshRefDesc{0};
  quad.transform = Transform::translate({0, 0, 3});
  s.objects.push_back(quad);
  auto scene = Scene::build(s);
  AccelHit hit;
  ASSERT_TRUE(scene->intersect({{0, 0, 0}, {0, 0, 1}}, kInfinity, RayKind::Camera, hit));
  EXPECT_EQ(hit.object, 2);  // the quad at z = 3
  ASSERT_TRUE(scene->intersect({{0, 0, 4}, {0, 0, 1}}, kInfinity, RayKind::Camera, hit));
  EXPECT_EQ(hit.object, 1);
  EXPECT_NEAR(hit.t, 1.0, 1e-12);  // double precision for the sphere
  ASSERT_TRUE(scene->intersect({{0, 0, 7.5}, {0, 0, 1}}, kInfinity, RayKind::Camera, hit));
  EXPECT_EQ(hit.object, 0);
  EXPECT_NEAR(hit.t, 2.5, 1e-12);
  EXPECT_FALSE(scene->intersect({{0, 0, 7.5}, {0, 0, 1}}, 2.0, RayKind::Camera, hit));  // tmax
  // Inside tests for the camera's interiors.
  EXPECT_TRUE(scene->inside_object(1, {0, 0, 6}));
  EXPECT_FALSE(scene->inside_object(2, {0, 0, 3}));  // meshes have no inside
}

TEST(SceneQueries, VisibilityFlagsHideObjectsFromRayKinds) {
  SceneDesc s = base_scene();
  s.meshes.push_back(unit_quad());
  ObjectDesc ghost;
  ghost.shape = SphereDesc{{0, 0, 5}, 1.0};
  ghost.flags.no_image = true;
  ghost.flags.no_shadow = true;
  s.objects.push_back(ghost);
  ObjectDesc quad;
  quad.shape = MeshRefDesc{0};
  quad.transform = Transform::translate({0, 0, 10});
  quad.flags.no_reflection = true;
  s.objects.push_back(quad);
  auto scene = Scene::build(s);
  Ray r{{0, 0, 0}, {0, 0, 1}};
  AccelHit hit;
  ASSERT_TRUE(scene->intersect(r, kInfinity, RayKind::Camera, hit));
  EXPECT_EQ(hit.object, 1);  // the sphere is invisible to camera rays
  ASSERT_TRUE(scene->intersect(r, kInfinity, RayKind::Reflected, hit));
  EXPECT_EQ(hit.object, 0);  // but seen in reflections
  ASSERT_TRUE(scene->intersect(r, kInfinity, RayKind::Shadow, hit));
  EXPECT_EQ(hit.object, 1);  // casts no shadow; the quad does
  ASSERT_TRUE(scene->intersect({{0, 0, 7}, {0, 0, 1}}, kInfinity, RayKind::Refracted, hit));
  EXPECT_EQ(hit.object, 1);
  EXPECT_FALSE(scene->intersect({{0, 0, 7}, {0, 0, 1}}, kInfinity, RayKind::Reflected, hit));
}

TEST(SceneQueries, CsgChildrenInheritTheParentMaterial) {
  SceneDesc s = base_scene();
  MaterialDesc red;
  red.pigment = PigmentDesc::solid({1, 0, 0});
  int mred = s.add_material(red);
  ObjectDesc a, b;
  a.shape = SphereDesc{{0, 0, 5}, 1.0};
  b.shape = SphereDesc{{0, 0, 6}, 1.0};
  b.material = 0;  // own material
  ObjectDesc u;
  u.shape = CsgDesc{CsgDesc::Op::Merge, {a, b}};
  u.material = mred;
  s.objects.push_back(u);
  auto scene = Scene::build(s);
  AccelHit hit;
  ASSERT_TRUE(scene->intersect({{0, 0, 0}, {0, 0, 1}}, kInfinity, RayKind::Camera, hit));
  EXPECT_NEAR(hit.t, 4.0, 1e-12);
  EXPECT_EQ(scene->surface({{0, 0, 0}, {0, 0, 1}}, hit).material->single()->pigment.eval({0, 0, 4}).rgb.r, 1.0);
  ASSERT_TRUE(scene->intersect({{0, 0, 10}, {0, 0, -1}}, kInfinity, RayKind::Camera, hit));
  EXPECT_NEAR(hit.t, 3.0, 1e-12);  // b's far side, at z = 7
  EXPECT_EQ(scene->surface({{0, 0, 10}, {0, 0, -1}}, hit).material->single()->pigment.eval({0, 0, 7}).rgb.r, 0.0);
}

// Builder errors name the input's location and what is wrong.
void expect_build_error(const SceneDesc& s, const std::string& where, const std::string& what) {
  try {
    Scene::build(s);
    FAIL() << "expected an error mentioning " << what;
  } catch (const Error& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find(where), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

TEST(SceneQueries, BadInputGivesLocatedErrors) {
  SourceLoc loc{"scene.pov", 12, 5};
  {
    SceneDesc s = base_scene();
    MeshDesc m = unit_quad();
    m.indices.push_back(7);
    m.indices.push_back(0);
    m.indices.push_back(1);
    m.loc = loc;
    s.meshes.push_back(m);
    expect_build_error(s, "scene.pov:12:5", "out of range");
  }
  {
    SceneDesc s = base_scene();
    ObjectDesc o;
    o.shape = SphereDesc{{0, 0, 0}, -1.0};
    o.loc = loc;
    s.objects.push_back(o);
    expect_build_error(s, "scene.pov:12:5", "radius must be positive");
  }
  {
    SceneDesc s = base_scene();
    ObjectDesc o;
    o.shape = MeshRefDesc{3};
    o.loc = loc;
    s.objects.push_back(o);
    expect_build_error(s, "scene.pov:12:5", "mesh 3");
  }
  {
    SceneDesc s = base_scene();
    ObjectDesc o;
    o.shape = SphereDesc{};
    o.material = 9;
    o.loc = loc;
    s.objects.push_back(o);
    expect_build_error(s, "scene.pov:12:5", "material index 9");
  }
  {
    SceneDesc s = base_scene();
    s.camera.direction = Vec3(0.0);
    s.camera.loc = loc;
    expect_build_error(s, "scene.pov:12:5", "camera");
  }
  {
    SceneDesc s = base_scene();
    LightDesc l;
    l.kind = LightDesc::Kind::Spot;
    l.point_at = l.position;
    l.loc = loc;
    s.lights.push_back(l);
    expect_build_error(s, "scene.pov:12:5", "point_at");
  }
  {
    SceneDesc s = base_scene();
    LightDesc l;
    l.position.x = std::nan("");
    l.loc = loc;
    s.lights.push_back(l);
    expect_build_error(s, "scene.pov:12:5", "finite");
  }
  {
    SceneDesc s = base_scene();
    ObjectDesc o;
    o.shape = SphereDesc{{0, 0, 0}, std::nan("")};
    o.loc = loc;
    s.objects.push_back(o);
    expect_build_error(s, "scene.pov:12:5", "radius");
  }
  {
    SceneDesc s = base_scene();
    ObjectDesc o;
    o.shape = BoxDesc{{0, std::nan(""), 0}, {1, 1, 1}};
    o.loc = loc;
    s.objects.push_back(o);
    expect_build_error(s, "scene.pov:12:5", "finite");
  }
}

}  // namespace
}  // namespace lucent
