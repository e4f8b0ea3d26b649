// Normal perturbation (POV-Ray's Perturb_Normal) and texture trees: bumps
// against DNoise, slope normals against the tetrahedron sum worked out by
// hand, transforms, normal_map blending, slope_map heights, and TextureNode's
// layer order, opacity, shadow filter and pattern picks.
#include <gtest/gtest.h>

#include <cmath>

#include "core/base/error.h"
#include "core/materials/noise.h"
#include "core/materials/normal.h"
#include "core/materials/texture.h"

namespace lucent {
namespace {

void expect_near(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

NormalDesc normal_of(PatternKind k, double amount) {
  NormalDesc d;
  d.pattern = k;
  d.amount = amount;
  return d;
}

TEST(Normals, BumpsAddBumpSizeTimesVectorNoise) {
  Normal n(normal_of(PatternKind::Bumps, 0.5));
  const Vec3 p(0.3, 1.7, -2.2), up(0, 1, 0);
  expect_near(n.perturb(p, up), glm::normalize(up + 0.5 * vector_noise(p)));
}

TEST(Normals, UniformScaleMovesThePatternOnly) {
  NormalDesc d = normal_of(PatternKind::Dents, 1.0);
  d.transform = Transform::scale(Vec3(2.0));
  const Vec3 p(0.4, 0.9, 1.3), n0 = glm::normalize(Vec3(0.2, 1, -0.1));
  Normal scaled(d), plain(normal_of(PatternKind::Dents, 1.0));
  expect_near(scaled.perturb(p, n0), plain.perturb(p / 2.0, n0));
}

TEST(Normals, SlopeOfARampIsTheTetrahedronSum) {
  // gradient x is the ramp frac(x): sampled at p + a P_k over the four unit
  // tetrahedron vectors, sum v_k P_k = a (4/3) e_x, scaled by -5 * 0.5.
  NormalDesc d = normal_of(PatternKind::Gradient, 0.5);
  Normal n(d);
  const Vec3 up(0, 1, 0);
  Vec3 expected = glm::normalize(up + Vec3(-2.5 * 0.02 * 4.0 / 3.0, 0.0, 0.0));
  expect_near(n.perturb(Vec3(0.3, 0.2, 0.1), up), expected, 1e-8);
  // accuracy scales the samples and divides the amount: same slope.
  d.accuracy = 0.01;
  expect_near(Normal(d).perturb(Vec3(0.3, 0.2, 0.1), up), expected, 1e-8);
}

TEST(Normals, FlatSlopeMapAndSolidLeaveTheNormal) {
  NormalDesc d = normal_of(PatternKind::Gradient, 1.0);
  d.slope_map = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};  // height 0 throughout: no slope
  const Vec3 n0 = glm::normalize(Vec3(0.3, 1, 0.2));
  expect_near(Normal(d).perturb(Vec3(0.4, 0, 0), n0), n0);
  expect_near(Normal(normal_of(PatternKind::Solid, 1.0)).perturb(Vec3(0.4, 0, 0), n0), n0);
}

TEST(Normals, NormalMapBlendsEntryNormals) {
  NormalDesc d = normal_of(PatternKind::Gradient, 0.5);
  auto flat = std::make_shared<NormalDesc>(normal_of(PatternKind::Solid, 0.0));
  auto bumps = std::make_shared<NormalDesc>(normal_of(PatternKind::Bumps, 1.0));
  d.map = {{0.0, flat}, {1.0, bumps}};
  const Vec3 p(0.25, 0.6, 0.3), up(0, 1, 0);
  Vec3 b = glm::normalize(up + vector_noise(p));
  expect_near(Normal(d).perturb(p, up), glm::normalize(0.75 * up + 0.25 * b));
}

TEST(Normals, RipplesSumOverWaveSources) {
  NormalDesc d = normal_of(PatternKind::Ripples, 0.8);
  d.params.frequency = 3.0;
  d.params.number_of_waves = 4;
  WaveSources w(4);
  const Vec3 p(0.2, 0.1, -0.4), up(0, 1, 0);
  Vec3 sum = up;
  for (int i = 0; i < 4; ++i) {
    Vec3 v = p - w.centres[size_t(i)];
    double len = glm::length(v);
    sum += (cycloidal(len * 3.0) * 0.8 / (len * 4.0)) * v;
  }
  expect_near(Normal(d).perturb(p, up), glm::normalize(sum), 1e-12);
}

TextureDesc plain(const Color& rgb, double transmit) {
  TextureDesc t;
  t.pigment = PigmentDesc::solid(rgb, 0.0, transmit);
  return t;
}

TEST(Textures, LayersTopFirstOpacityAndShadowFilter) {
  TextureNode one({plain(Color(1, 0, 0), 0.0), plain(Color(0, 0, 1), 0.5)});
  ASSERT_EQ(one.layers().size(), 2u);
  EXPECT_DOUBLE_EQ(one.layers()[0].pigment.eval(Vec3(0)).rgb.b, 1.0);  // the last written is on top
  EXPECT_TRUE(one.opaque());  // an opaque layer stops all light
  TextureNode two({plain(Color(1, 0.5, 0), 0.5), plain(Color(0, 0, 1), 0.25)});
  EXPECT_FALSE(two.opaque());
  Color f = two.shadow_filter(Vec3(0));
  EXPECT_DOUBLE_EQ(f.r, 0.5 * 0.25);
  EXPECT_DOUBLE_EQ(f.b, 0.5 * 0.25);
}

TEST(Textures, PatternPicksAndBlendsEntries) {
  TextureDesc t;
  t.pattern = PatternKind::Gradient;
  t.transform = Transform::scale(Vec3(2.0));
  t.map = {{0.0, {plain(Color(1, 0, 0), 0.0)}}, {1.0, {plain(Color(0, 0, 1), 1.0)}}};
  TextureNode node({t});
  ASSERT_TRUE(node.patterned());
  TextureNode::Pick k = node.pick(Vec3(0.5, 0, 0));  // pattern space x = 0.25
  EXPECT_NEAR(k.f, 0.25, 1e-12);
  EXPECT_NEAR(k.local.x, 0.25, 1e-12);
  EXPECT_EQ(k.cur->layers()[0].pigment.eval(Vec3(0)).rgb.b, 1.0);
  EXPECT_EQ(k.prev->layers()[0].pigment.eval(Vec3(0)).rgb.r, 1.0);
  EXPECT_FALSE(node.opaque());
  EXPECT_NEAR(node.shadow_filter(Vec3(0.5, 0, 0)).g, 0.25, 1e-12);  // 0.25 * 1 + 0.75 * 0
  EXPECT_THROW(TextureNode({plain(Color(1), 0.0), t}), Error);  // no layering over patterns
}

}  // namespace
}  // namespace lucent
