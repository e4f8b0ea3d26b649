// Pattern, noise and colour-map behaviour that needs no POV-Ray install:
// 16-bit values read off POV-Ray 3.7 renders (the same scenes
// test_patterns_povray.cpp renders live), the map lookup's handling of
// repeated entries and out-of-range values, default maps, frequency, phase
// and wave types, gradient normalisation and the turbulence warp.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/materials/noise.h"
#include "core/materials/pigment.h"

namespace lucent {
namespace {

std::shared_ptr<PigmentDesc> solid(const Color& c) {
  return std::make_shared<PigmentDesc>(PigmentDesc::solid(c));
}

PigmentDesc grey_ramp(PatternKind kind, std::function<void(PatternParams&)> params = {}) {
  PigmentDesc d;
  d.pattern = kind;
  if (params) params(d.params);
  d.map = {{0.0, solid(Color(0.0))}, {1.0, solid(Color(1.0))}};
  return d;
}

// A pixel centre of the 32 x 32 orthographic views in test_patterns_povray.
Vec3 pixel_point(int px, int py, double cx, double cy, double w, double h) {
  double x0 = (px + 0.5) / 32 - 0.5;
  double y0 = (31 - (py - 0.5)) / 32 - 0.5;
  return {cx + x0 * w, cy + y0 * h, 0.0};
}

struct Sample {
  int px, py, code;  // POV-Ray's 16-bit output at that pixel
};

void expect_codes(const char* name, const PigmentDesc& d, std::initializer_list<Sample> samples,
                  double cx = 0.3, double cy = 0.2, double w = 4.0, double h = 4.0) {
  Pigment p(d);
  for (const Sample& s : samples) {
    double v = p.eval(pixel_point(s.px, s.py, cx, cy, w, h)).rgb.x * 65535.0;
    EXPECT_NEAR(v, s.code, 0.55) << name << " at pixel " << s.px << ", " << s.py;
  }
}

TEST(Patterns, MatchPovrayRenderedValues) {
  expect_codes("bozo", grey_ramp(PatternKind::Bozo),
               {{3, 5, 33650}, {17, 9, 28891}, {28, 26, 36398}});
  expect_codes("bozo far from the origin", grey_ramp(PatternKind::Bozo),
               {{3, 5, 19963}, {17, 9, 34378}, {28, 26, 27456}}, -37.3, 55.1, 9.0, 7.0);
  expect_codes("marble turbulence 0.8",
               grey_ramp(PatternKind::Marble, [](PatternParams& q) { q.turbulence = Vec3(0.8); }),
               {{3, 5, 53973}, {17, 9, 28827}, {28, 26, 23059}});
  expect_codes("wood turbulence <0.1, 0.2, 0>",
               grey_ramp(PatternKind::Wood,
                         [](PatternParams& q) {
                           q.turbulence = {0.1, 0.2, 0.0};
                         }),
               {{3, 5, 22503}, {17, 9, 28907}, {28, 26, 57129}});
  expect_codes("granite", grey_ramp(PatternKind::Granite),
               {{3, 5, 12699}, {17, 9, 33474}, {28, 26, 23128}});
  expect_codes("agate", grey_ramp(PatternKind::Agate),
               {{3, 5, 57129}, {17, 9, 63769}, {28, 26, 26491}});
  expect_codes("wrinkles", grey_ramp(PatternKind::Wrinkles),
               {{3, 5, 35197}, {17, 9, 30355}, {28, 26, 39953}});
  expect_codes("waves", grey_ramp(PatternKind::Waves),
               {{3, 5, 28850}, {17, 9, 36008}, {28, 26, 41047}});
  expect_codes("ripples", grey_ramp(PatternKind::Ripples),
               {{3, 5, 37726}, {17, 9, 28074}, {28, 26, 27192}});
}

TEST(Patterns, NoiseStaysInRangeAndIsContinuous) {
  double lo = 1.0, hi = 0.0;
  for (int i = 0; i < 20000; ++i) {
    Vec3 p(std::sin(i * 0.37) * 50.0, std::cos(i * 0.11) * 40.0, i * 0.013 - 100.0);
    double n = noise(p);
    lo = std::min(lo, n);
    hi = std::max(hi, n);
    // Smooth-step blending: a tiny step moves the value a tiny amount.
    EXPECT_NEAR(noise(p + Vec3(1e-7)), n, 1e-5);
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
  EXPECT_LT(lo, 0.2);  // it really spans the range
  EXPECT_GT(hi, 0.8);
}

TEST(Patterns, TurbulenceSumsOctaves) {
  Vec3 p(0.3, -1.7, 2.2);
  OctaveParams one{1, 0.5, 2.0};
  EXPECT_DOUBLE_EQ(turbulence(p, one), std::clamp(2.0 * noise(p) - 0.5, 0.0, 1.0));
  OctaveParams two{2, 0.5, 2.0};
  EXPECT_DOUBLE_EQ(turbulence(p, two), turbulence(p, one) + 0.5 * (2.0 * noise(p * 2.0) - 0.5));
  EXPECT_EQ(vector_turbulence(p, two), vector_noise(p) + 0.5 * vector_noise(p * 2.0));
}

TEST(Patterns, TurbulenceDisplacesOtherPatterns) {
  PigmentDesc d = grey_ramp(PatternKind::Bozo, [](PatternParams& q) {
    q.turbulence = {0.5, 0.2, 0.1};
  });
  Pigment p(d);
  Vec3 x(0.7, 0.2, -0.4);
  Vec3 moved = x + vector_turbulence(x, OctaveParams{}) * Vec3(0.5, 0.2, 0.1);
  EXPECT_DOUBLE_EQ(p.eval(x).rgb.x, noise(moved));
}

TEST(Patterns, MapLookupMatchesSearchBlendMap) {
  // Two entries at 0.4: a value of exactly 0.4 takes the first, above it blends from the second.
  PigmentDesc d;
  d.pattern = PatternKind::Gradient;
  d.map = {{0.2, solid({1, 0, 0})},
           {0.4, solid({0, 1, 0})},
           {0.4, solid({0, 0, 1})},
           {0.8, solid({1, 1, 1})}};
  Pigment p(d);
  EXPECT_EQ(p.eval({0.1, 0, 0}).rgb, Color(1, 0, 0));  // below the first entry
  EXPECT_EQ(p.eval({0.4, 0, 0}).rgb, Color(0, 1, 0));
  Color c = p.eval({0.6, 0, 0}).rgb;
  EXPECT_NEAR(c.x, 0.5, 1e-12);
  EXPECT_NEAR(c.z, 1.0, 1e-12);
  EXPECT_EQ(p.eval({0.9, 0, 0}).rgb, Color(1, 1, 1));  // above the last entry
}

TEST(Patterns, MapValuesThatStepBackAreSearchedAsPovRayDoes) {
  // woods.inc's T_Wood32 has [0.95 ...] then [0.90 ...]: the search takes the
  // first entry at or above the value, so 0.97 blends from 0.90 to 1.00.
  PigmentDesc d;
  d.pattern = PatternKind::Gradient;
  d.map = {{0.0, solid({0, 0, 0})},
           {0.95, solid({1, 0, 0})},
           {0.90, solid({0, 1, 0})},
           {1.0, solid({0, 0, 1})}};
  Pigment p(d);
  Color c = p.eval({0.97, 0, 0}).rgb;
  EXPECT_NEAR(c.y, 0.3, 1e-9);
  EXPECT_NEAR(c.z, 0.7, 1e-9);
  c = p.eval({0.5, 0, 0}).rgb;  // between 0 and 0.95
  EXPECT_NEAR(c.x, 0.5 / 0.95, 1e-9);
}

TEST(Patterns, FrequencyPhaseAndWrap) {
  Pigment twice(grey_ramp(PatternKind::Gradient, [](PatternParams& q) { q.frequency = 2.0; }));
  EXPECT_NEAR(twice.eval({0.3, 0, 0}).rgb.x, 0.6, 1e-12);
  EXPECT_NEAR(twice.eval({0.7, 0, 0}).rgb.x, std::fmod(1.4, 1.00001), 1e-12);
  Pigment plain(grey_ramp(PatternKind::Gradient));
  EXPECT_EQ(plain.eval({1.0, 0, 0}).rgb.x, 1.0);              // fmod(1, 1.00001) keeps 1
  EXPECT_NEAR(plain.eval({-0.25, 0, 0}).rgb.x, 0.75, 1e-12);  // negatives wrap
  EXPECT_NEAR(plain.eval({2.25, 0, 0}).rgb.x, 0.25, 1e-12);
  Pigment shifted(grey_ramp(PatternKind::Gradient, [](PatternParams& q) { q.phase = 0.5; }));
  EXPECT_NEAR(shifted.eval({0.25, 0, 0}).rgb.x, 0.75, 1e-12);
}

TEST(Patterns, WaveTypes) {
  EXPECT_NEAR(cycloidal(0.25), 1.0, 1e-12);
  EXPECT_NEAR(cycloidal(-0.25), -1.0, 1e-12);
  EXPECT_NEAR(triangle_wave(0.25), 0.5, 1e-12);
  EXPECT_NEAR(triangle_wave(0.75), 0.5, 1e-12);
  EXPECT_NEAR(triangle_wave(-0.25), 0.5, 1e-12);
  auto at = [](WaveType w, double x) {
    Pigment p(grey_ramp(PatternKind::Gradient, [w](PatternParams& q) {
      q.wave = w;
      q.poly_exponent = 3.0;
    }));
    return p.eval({x, 0, 0}).rgb.x;
  };
  EXPECT_NEAR(at(WaveType::Sine, 0.25), 1.0, 1e-12);
  EXPECT_NEAR(at(WaveType::Triangle, 0.8), 0.4, 1e-12);
  EXPECT_NEAR(at(WaveType::Scallop, 0.5), 1.0, 1e-12);  // |sin(2 pi v / 2)|
  EXPECT_NEAR(at(WaveType::Scallop, 1.0 / 3.0), std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(at(WaveType::Cubic, 0.5), 0.5, 1e-12);
  EXPECT_NEAR(at(WaveType::Cubic, 0.25), 0.15625, 1e-12);
  EXPECT_NEAR(at(WaveType::Poly, 0.5), 0.125, 1e-12);
  // Marble's own default is the triangle wave: x = 0.8 reads 0.4.
  Pigment marble(grey_ramp(PatternKind::Marble));
  EXPECT_NEAR(marble.eval({0.8, 0, 0}).rgb.x, 0.4, 1e-12);
}

TEST(Patterns, GradientAxisIsNormalised) {
  Pigment p(grey_ramp(PatternKind::Gradient, [](PatternParams& q) { q.gradient = {0, 2, 0}; }));
  EXPECT_NEAR(p.eval({5, 0.5, 3}).rgb.x, 0.5, 1e-12);
}

TEST(Patterns, DefaultMaps) {
  PigmentDesc checker;
  checker.pattern = PatternKind::Checker;
  Pigment c(checker);
  EXPECT_EQ(c.eval({0.5, 0.5, 0.5}).rgb, Color(0, 0, 1));
  EXPECT_EQ(c.eval({1.5, 0.5, 0.5}).rgb, Color(0, 1, 0));
  PigmentDesc bozo;
  bozo.pattern = PatternKind::Bozo;
  bozo.params.frequency = 0.0;  // leave the value alone
  Pigment b(bozo);
  Vec3 x(0.3, 0.7, 0.1);
  double n = noise(x);
  Color want = n <= 0.4   ? Color(1)
               : n <= 0.6 ? Color(0, 1, 0)
               : n <= 0.8 ? Color(0, 0, 1)
                          : Color(1, 0, 0);
  EXPECT_EQ(b.eval(x).rgb, want);
  PigmentDesc hex;
  hex.pattern = PatternKind::Hexagon;
  EXPECT_EQ(Pigment(hex).eval({0, 0, 0}).rgb, Color(0, 0, 1));
  PigmentDesc brick;
  brick.pattern = PatternKind::Brick;
  // The point is shifted by the mortar (0.5): y = -0.4 sits in a bed joint,
  // z = 2 in a head joint of the first course, (0.2, 0.2, 0.2) inside a brick.
  EXPECT_EQ(Pigment(brick).eval({0, -0.4, 0}).rgb, Color(0.5));
  EXPECT_EQ(Pigment(brick).eval({4, 1.5, 2}).rgb, Color(0.5));
  EXPECT_EQ(Pigment(brick).eval({0.2, 0.2, 0.2}).rgb, Color(0.6, 0.15, 0.15));
}

}  // namespace
}  // namespace lucent
