// Stability suite, coincident surfaces (issue 6, "where methods fail"):
// tests/stability/scenes/coincident.pov on Lucent and on POV-Ray: two
// coincident planes with different colours, two boxes sharing a face, and
// CSG difference, intersection and merge with coplanar faces. Every surface
// is one flat colour, so the figure is speckle: pixels whose colour differs
// from at least 7 of their 8 neighbours while at least 6 of those agree
// among themselves (a lone pixel in a uniform area; edges do not count).
//
// The right images:
// - coincident surfaces of different objects: the object declared first
//   wins, so the planes and the shared box face are red. Lucent does this
//   deterministically (a tie in t goes to the lower object index,
//   core/accel/embree_accelerator.cpp); before, the shared box face had 143
//   speckle pixels, in whatever order Embree offered the two boxes.
// - CSG with coplanar faces: the regularised set operation. The
//   difference's hole is open to the floor (green); the intersection and the
//   merge show each shared face once, in one colour. Lucent, like POV-Ray,
//   decides a crossing by the other child's inside test at the rounded hit
//   point, which is a coin toss on a coplanar face: measured speckle is the
//   bound (reference/stability_known_differences.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/stability/sdl_cases.h"

namespace lucent {
namespace {

constexpr int kWidth = 160, kHeight = 120;

bool similar(const Image& img, size_t a, size_t b) {
  for (int c = 0; c < 3; ++c)
    if (std::fabs(stability::channel(img, a, c) - stability::channel(img, b, c)) > 8.5f / 255.0f) return false;
  return true;
}

long count_speckle(const Image& img) {
  long n = 0;
  for (int y = 1; y + 1 < img.height; ++y)
    for (int x = 1; x + 1 < img.width; ++x) {
      size_t i = size_t(y) * size_t(img.width) + size_t(x);
      size_t nb[8];
      int k = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (dx || dy) nb[k++] = size_t(y + dy) * size_t(img.width) + size_t(x + dx);
      int same = 0;
      for (size_t j : nb) same += similar(img, i, j);
      if (same > 1) continue;
      int best = 0;
      for (size_t a : nb) {
        int agree = 0;
        for (size_t b : nb) agree += similar(img, a, b);
        best = std::max(best, agree);
      }
      if (best >= 6) ++n;
    }
  return n;
}

// Pixels whose colour is (1, 0, 0) or (0, 0, 1).
long count_colour(const Image& img, int channel) {
  long n = 0;
  for (size_t i = 0; i < img.pixel_count(); ++i)
    if (stability::channel(img, i, channel) > 0.9f && stability::channel(img, i, 1) < 0.1f &&
        stability::channel(img, i, 2 - channel) < 0.1f)
      ++n;
  return n;
}

struct Case {
  const char* id;
  int number;
  const char* title;
  long bound;  // measured speckle (0 where Lucent is deterministic)
};

class StabilityCoincident : public ::testing::TestWithParam<Case> {};

TEST_P(StabilityCoincident, NoSpeckle) {
  const Case& c = GetParam();
  std::string sdl = "#declare CASE = " + std::to_string(c.number) + ";\n" + stability::scene_text("coincident");
  std::string tag = std::string("coincident_") + c.id;
  Image lucent = stability::render_lucent(sdl, tag, kWidth, kHeight);
  long speckle = count_speckle(lucent);
  long red = count_colour(lucent, 0), blue = count_colour(lucent, 2);
  std::optional<double> povray_speckle;
  long pov_red = -1, pov_blue = -1;
  if (auto pov = stability::render_povray(sdl, tag, kWidth, kHeight)) {
    povray_speckle = double(count_speckle(*pov));
    pov_red = count_colour(*pov, 0);
    pov_blue = count_colour(*pov, 2);
  }
  std::printf("FIGURE coincident %s: speckle Lucent %ld, POV-Ray %s; red/blue pixels Lucent %ld/%ld, "
              "POV-Ray %ld/%ld\n",
              c.id, speckle, povray_speckle ? std::to_string(long(*povray_speckle)).c_str() : "(not run)", red,
              blue, pov_red, pov_blue);
  EXPECT_LE(speckle, c.bound) << c.id;
  if (c.number == 1) {
    EXPECT_EQ(blue, 0) << "coincident planes: the first declared (red) wins";
  }
  if (c.number == 2) {
    EXPECT_EQ(blue, 0) << "shared box face: the first declared (red) wins";
    EXPECT_GT(red, 1000);
  }
  stability::record_figure({tag, "coincident surfaces", c.title, "speckle pixels", "pixels", double(speckle),
                            povray_speckle, double(c.bound), double(kWidth * kHeight),
                            "a pixel unlike at least 7 of its 8 neighbours where 6 agree; flat colours"});
}

INSTANTIATE_TEST_SUITE_P(
    Cases, StabilityCoincident,
    ::testing::Values(Case{"planes", 1, "Two coincident planes, red then blue", 0},
                      Case{"box_faces", 2, "Two boxes sharing their top face, red then blue", 0},
                      Case{"difference", 3, "CSG difference with coplanar top and bottom faces", 118},
                      Case{"intersection", 4, "CSG intersection of boxes sharing three faces", 142},
                      Case{"merge", 5, "CSG merge of boxes sharing the top face", 0}),
    [](const auto& info) { return std::string(info.param.id); });

}  // namespace
}  // namespace lucent
