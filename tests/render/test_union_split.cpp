// Unions in the scene's acceleration structure (POV-Ray's split_union): a
// split union answers every query exactly as the same union kept whole
// (split_union off): nearest hits, materials, normals, shadows and inside
// tests; members keep their own no_shadow / no_image; coincident members go
// to the one declared first; nested unions flatten; and a union with a plane
// among its members still finds the plane.
#include <gtest/gtest.h>

#include <random>

#include "core/scene/scene.h"

namespace lucent {
namespace {

ObjectDesc sphere(const Vec3& c, double r, int material = -1) {
  ObjectDesc o;
  o.shape = SphereDesc{c, r};
  o.material = material;
  return o;
}

ObjectDesc box(const Vec3& a, const Vec3& b, int material = -1) {
  ObjectDesc o;
  o.shape = BoxDesc{a, b};
  o.material = material;
  return o;
}

ObjectDesc csg(CsgDesc::Op op, std::vector<ObjectDesc> children, bool split = true) {
  ObjectDesc o;
  CsgDesc c;
  c.op = op;
  c.children = std::move(children);
  c.split_union = split;
  o.shape = std::move(c);
  return o;
}

// Which of the scene's materials a surface point shows.
long material_index(const Scene& scene, const SurfacePoint& p) {
  return p.material - scene.materials().data();
}

SceneDesc with_materials(int n) {
  SceneDesc s;
  for (int i = 0; i < n; ++i) {
    s.materials.push_back(MaterialDesc{});
    s.materials.back().name = "m" + std::to_string(i);
  }
  return s;
}

// A union of `n` spheres and boxes (each with its own material), one nested
// union of eight, and one merge member, scattered over [-10, 10]^3.
ObjectDesc many_members(int n, bool split) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-10.0, 10.0), r(0.2, 0.9);
  std::vector<ObjectDesc> members;
  for (int i = 0; i < n; ++i) {
    Vec3 c(u(rng), u(rng), u(rng));
    double s = r(rng);
    members.push_back(i % 3 ? sphere(c, s, i % 4) : box(c - s, c + s, i % 4));
  }
  std::vector<ObjectDesc> inner;
  for (int i = 0; i < 8; ++i) inner.push_back(sphere({-12.0 + i, 11.0, 0.0}, 0.6, 1));
  members.push_back(csg(CsgDesc::Op::Union, std::move(inner), split));
  members.push_back(csg(CsgDesc::Op::Merge, {sphere({12, 0, 0}, 1.0), sphere({12.8, 0, 0}, 1.0)}));
  ObjectDesc u_obj = csg(CsgDesc::Op::Union, std::move(members), split);
  u_obj.material = 2;
  return u_obj;
}

TEST(UnionSplit, SplitUnionAnswersAsTheWholeUnion) {
  SceneDesc a = with_materials(4), b = with_materials(4);
  a.objects.push_back(many_members(400, true));
  b.objects.push_back(many_members(400, false));
  a.objects.push_back(sphere({0, 0, 30}, 2.0));  // a second object after the union
  b.objects.push_back(sphere({0, 0, 30}, 2.0));
  auto split = Scene::build(a), whole = Scene::build(b);
  EXPECT_GT(split->accelerator_entries(), 400u);
  EXPECT_EQ(whole->accelerator_entries(), 2u);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-14.0, 14.0);
  int hits = 0;
  for (int k = 0; k < 4000; ++k) {
    Ray ray{{u(rng), u(rng), -25.0}, glm::normalize(Vec3(u(rng) * 0.02, u(rng) * 0.02, 1.0))};
    if (k % 2) ray = Ray{{u(rng), u(rng), u(rng)}, glm::normalize(Vec3(u(rng), u(rng), u(rng)))};
    AccelHit ha, hb;
    bool fa = split->intersect(ray, kInfinity, RayKind::Camera, ha);
    bool fb = whole->intersect(ray, kInfinity, RayKind::Camera, hb);
    ASSERT_EQ(fa, fb) << k;
    ASSERT_EQ(split->occluded(ray, 40.0, RayKind::Shadow), whole->occluded(ray, 40.0, RayKind::Shadow))
        << k;
    if (!fa) continue;
    ++hits;
    ASSERT_EQ(ha.t, hb.t) << k;
    ASSERT_EQ(ha.object, hb.object) << k;
    SurfacePoint pa = split->surface(ray, ha), pb = whole->surface(ray, hb);
    ASSERT_EQ(material_index(*split, pa), material_index(*whole, pb)) << k;
    ASSERT_EQ(pa.normal, pb.normal) << k;
    Vec3 p(u(rng), u(rng), u(rng));
    ASSERT_EQ(split->inside_object(0, p), whole->inside_object(0, p)) << k;
  }
  EXPECT_GT(hits, 1000);
}

TEST(UnionSplit, MembersKeepTheirOwnFlags) {
  SceneDesc s = with_materials(1);
  ObjectDesc hidden = sphere({0, 0, 5}, 1.0);
  hidden.flags.no_shadow = true;
  ObjectDesc unseen = sphere({3, 0, 5}, 1.0);
  unseen.flags.no_image = true;
  s.objects.push_back(csg(CsgDesc::Op::Union, {hidden, unseen, sphere({6, 0, 5}, 1.0)}));
  auto scene = Scene::build(s);
  Ray through_hidden{{0, 0, 0}, {0, 0, 1}}, through_unseen{{3, 0, 0}, {0, 0, 1}},
      through_plain{{6, 0, 0}, {0, 0, 1}};
  EXPECT_FALSE(scene->occluded(through_hidden, 10.0, RayKind::Shadow));
  EXPECT_TRUE(scene->occluded(through_unseen, 10.0, RayKind::Shadow));
  EXPECT_TRUE(scene->occluded(through_plain, 10.0, RayKind::Shadow));
  AccelHit hit;
  EXPECT_TRUE(scene->intersect(through_hidden, kInfinity, RayKind::Camera, hit));
  EXPECT_FALSE(scene->intersect(through_unseen, kInfinity, RayKind::Camera, hit));
  EXPECT_TRUE(scene->intersect(through_unseen, kInfinity, RayKind::Reflected, hit));
  // The union's own flag hides every member.
  s.objects[0].flags.no_shadow = true;
  scene = Scene::build(s);
  EXPECT_FALSE(scene->occluded(through_plain, 10.0, RayKind::Shadow));
}

TEST(UnionSplit, CoincidentMembersGoToTheFirstDeclared) {
  for (bool split : {true, false}) {
    for (int first : {0, 1}) {
      SceneDesc s = with_materials(2);
      std::vector<ObjectDesc> members;
      for (int i = 0; i < 12; ++i) members.push_back(sphere({10.0 + 3 * i, 0, 0}, 1.0));
      members.push_back(box({-1, -1, -1}, {1, 1, 1}, first));
      members.push_back(box({-1, -1, -1}, {1, 1, 1}, 1 - first));
      s.objects.push_back(csg(CsgDesc::Op::Union, std::move(members), split));
      auto scene = Scene::build(s);
      for (int k = 0; k < 50; ++k) {
        Ray ray{{-0.9 + 0.035 * k, 0.3, -5.0}, {0, 0, 1}};
        AccelHit hit;
        ASSERT_TRUE(scene->intersect(ray, kInfinity, RayKind::Camera, hit));
        EXPECT_EQ(material_index(*scene, scene->surface(ray, hit)), first)
            << "split " << split << " ray " << k;
      }
    }
  }
}

TEST(UnionSplit, NestedUnionsFlattenAndPlanesStayUnbounded) {
  SceneDesc s = with_materials(2);
  ObjectDesc deep = sphere({0, 0, 5}, 1.0, 1);
  for (int level = 0; level < 6; ++level)
    deep = csg(CsgDesc::Op::Union, {deep, sphere({3.0 + level * 3, 0, 5}, 1.0)});
  ObjectDesc floor;
  floor.shape = PlaneDesc{{0, 1, 0}, -2.0};  // y = -2
  deep = csg(CsgDesc::Op::Union, {deep, floor});
  s.objects.push_back(deep);
  auto scene = Scene::build(s);
  EXPECT_EQ(scene->accelerator_entries(), 8u);  // seven spheres and the plane
  AccelHit hit;
  Ray at_deepest{{0, 0, 0}, {0, 0, 1}};
  ASSERT_TRUE(scene->intersect(at_deepest, kInfinity, RayKind::Camera, hit));
  EXPECT_EQ(material_index(*scene, scene->surface(at_deepest, hit)), 1);
  EXPECT_EQ(hit.object, 0);
  Ray down{{100, 0, 0}, {0, -1, 0}};
  ASSERT_TRUE(scene->intersect(down, kInfinity, RayKind::Camera, hit));
  EXPECT_DOUBLE_EQ(hit.t, 2.0);
  EXPECT_TRUE(scene->inside_object(0, {100, -3, 0}));  // below the plane: inside the union
}

}  // namespace
}  // namespace lucent
