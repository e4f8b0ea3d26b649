// Stability suite, deep recursion (issue 6, "where methods fail"): a camera
// inside a closed mirror box, so that every ray reflects until
// max_trace_level or adc_bailout stops it. Each surface hit adds the finish's
// ambient term A and passes r of what it sees on, so a pixel is the
// geometric series A (1 + r + ... + r^(n-1)), n the number of hits: the trace
// level (max_trace_level) or the first hit whose weight r^k fell below
// adc_bailout, whichever comes first. The figures are the largest relative
// error of the pixels against that series (Lucent's linear film, POV-Ray's
// 16-bit linear PNG), and the reflected rays against the analytic count. It
// also checks max_trace_level above 256: POV-Ray warns and uses 256; Lucent
// does the same (and never recurses deeper, which a deep C++ recursion would
// not survive).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/stability/stability_support.h"

namespace lucent {
namespace {

constexpr int kW = 32, kH = 24;

std::string mirror_box(int level, double adc, double ambient, double r) {
  char buf[600];
  std::snprintf(buf, sizeof buf,
                "global_settings { assumed_gamma 1.0 max_trace_level %d adc_bailout %.17g }\n"
                "camera { location <0.1, 0.05, 0> look_at <0.3, 0.2, 1> }\n"
                "box { -1, 1 pigment { rgb 1 } finish { ambient %.17g diffuse 0 reflection %.17g } }\n",
                level, adc, ambient, r);
  return buf;
}

// The number of surface hits: the camera ray's hit has weight 1, the k-th
// reflection's r^k; a ray is traced while its weight is >= adc and the level
// is below max_level.
int hits(int max_level, double adc, double r) {
  int n = 0;
  double w = 1.0;
  while (n < std::min(max_level, 256) && w >= adc) {
    ++n;
    w *= r;
  }
  return n;
}

double series(double ambient, double r, int n) {
  double sum = 0.0, w = 1.0;
  for (int k = 0; k < n; ++k, w *= r) sum += w;
  return ambient * sum;
}

// The largest |v / expected - 1| over the red channel of an image.
double worst_relative(const std::vector<double>& values, double expected) {
  double worst = 0.0;
  for (double v : values) worst = std::max(worst, std::fabs(v / expected - 1.0));
  return worst;
}

// Pixels more than 0.1% off (a ray lost on the way: POV-Ray's box lets a few
// through at its edges after many reflections).
int wrong_pixels(const std::vector<double>& values, double expected) {
  int n = 0;
  for (double v : values) n += std::fabs(v / expected - 1.0) > 1e-3;
  return n;
}

struct Case {
  const char* id;
  int level;
  double adc;
  double r;
};

// Lucent's relative error is the float film's rounding over 256 terms;
// POV-Ray's adds its 16-bit PNG's quantisation (at a value near 0.5).
constexpr double kLucentBound = 1e-4;

void run_case(const Case& k) {
  int n = hits(k.level, k.adc, k.r);
  double ambient = 0.5 / series(1.0, k.r, n);  // the pixel near 0.5 whatever n
  double expected = series(ambient, k.r, n);
  std::string sdl = mirror_box(k.level, k.adc, ambient, k.r);

  RenderSettings s;
  s.width = kW;
  s.height = kH;
  s.threads = 2;
  s.integrator = IntegratorKind::Whitted;
  RenderStats stats;
  Film film = render_scene(stability::load_sdl(sdl, k.id, kW, kH), s, &stats);
  std::vector<double> lucent;
  for (const glm::vec4& p : film.pixels()) lucent.push_back(p.r);
  double lucent_err = worst_relative(lucent, expected);
  // Both renderers count the reflected ray that the limit stops (POV-Ray's
  // "Reflected Rays" is 256 per pixel at level 256), so n per pixel.
  uint64_t expected_reflected = uint64_t(kW) * kH * uint64_t(n);

  std::optional<double> pov_err;
  int pov_wrong = -1;
  if (auto img = stability::render_povray(sdl, k.id, kW, kH, "-A +FN16 File_Gamma=1.0")) {
    std::vector<double> pov;
    for (size_t i = 0; i < img->pixel_count(); ++i) pov.push_back(img->pixels[i * size_t(img->channels)]);
    pov_err = worst_relative(pov, expected);
    pov_wrong = wrong_pixels(pov, expected);
  }
  int lucent_wrong = wrong_pixels(lucent, expected);
  std::printf("FIGURE %s: %d hits, expected %.6f; Lucent worst relative error %.3g (%llu reflected rays, "
              "analytic %llu, %.3f s); POV-Ray %s, %d pixels wrong\n",
              k.id, n, expected, lucent_err, (unsigned long long)stats.reflected_rays,
              (unsigned long long)expected_reflected, stats.seconds,
              pov_err ? std::to_string(*pov_err).c_str() : "not run", pov_wrong);
  EXPECT_LT(lucent_err, kLucentBound) << k.id;
  EXPECT_EQ(lucent_wrong, 0) << k.id;
  EXPECT_EQ(stats.reflected_rays, expected_reflected) << k.id;

  char note[400];
  std::snprintf(note, sizeof note,
                "%d hits per pixel; pixels off by >0.1%%: Lucent %d, POV-Ray %d of %d (POV-Ray's rays "
                "escape at the box's edges after many reflections); Lucent %llu reflected rays "
                "(analytic %llu) in %.3f s",
                n, lucent_wrong, pov_wrong, kW * kH, (unsigned long long)stats.reflected_rays,
                (unsigned long long)expected_reflected, stats.seconds);
  char title[200];
  std::snprintf(title, sizeof title, "Mirror box, reflection %g, max_trace_level %d, adc_bailout %g", k.r,
                k.level, k.adc);
  stability::record_figure({std::string("recursion_") + k.id, "deep recursion", title,
                            "max relative pixel error against the geometric series", "relative",
                            lucent_err, pov_err, kLucentBound, 0.0, note});
}

TEST(StabilityRecursion, MirrorBoxAtTraceLevel256MatchesTheGeometricSeries) {
  for (const Case& k : {Case{"level256_r1_adc0", 256, 0.0, 1.0}, Case{"level256_r099_adc0", 256, 0.0, 0.99}})
    run_case(k);
}

TEST(StabilityRecursion, AdcBailoutAtItsLimits) {
  for (const Case& k : {Case{"adc_1e-10_r099", 256, 1e-10, 0.99}, Case{"adc_1over255_r09", 256, 1.0 / 255.0, 0.9},
                        Case{"adc_0.5_r099", 256, 0.5, 0.99}, Case{"adc_1over255_r099", 256, 1.0 / 255.0, 0.99}})
    run_case(k);
}

// POV-Ray 3.7: "Maximum max_trace_level is 256 but 1000 was specified. Going
// to use max_trace_level 256." Lucent warns the same way (with the place) and
// renders what POV-Ray renders.
TEST(StabilityRecursion, TraceLevelAbove256IsClampedWithAWarning) {
  std::vector<PovWarning> warnings;
  PovOptions opts;
  opts.warning_sink = [&](const PovWarning& w) { warnings.push_back(w); };
  SceneDesc d = load_pov_string(mirror_box(100000, 0.0, 0.001, 1.0), "deep.pov", opts);
  EXPECT_EQ(d.globals.max_trace_level, 256);
  bool said = false;
  for (const PovWarning& w : warnings)
    if (w.message.find("256") != std::string::npos && w.message.find("max_trace_level") != std::string::npos) {
      said = true;
      EXPECT_EQ(w.loc.line, 1);
    }
  EXPECT_TRUE(said) << "no warning about max_trace_level 100000";
  // A SceneDesc built in C++ is clamped too (the recursion's own bound).
  d.globals.max_trace_level = 100000;
  RenderSettings s;
  s.width = 4;
  s.height = 3;
  s.threads = 2;
  s.integrator = IntegratorKind::Whitted;
  RenderStats stats;
  Film film = render_scene(d, s, &stats);
  EXPECT_EQ(stats.reflected_rays, 12u * 256u);
  EXPECT_NEAR(film.pixels()[0].r, 0.256, 1e-5);

  std::optional<double> pov_level;
  if (auto img = stability::render_povray(mirror_box(1000, 0.0, 0.001, 1.0), "level1000", 4, 3,
                                          "-A +FN16 File_Gamma=1.0"))
    pov_level = std::round(img->pixels[0] / 0.001);  // 16-bit PNG: to the nearest hit
  stability::record_figure({"recursion_level_above_256", "deep recursion",
                            "Mirror box (reflection 1) with max_trace_level 1000: the level used",
                            "surface hits per pixel", "hits", std::round(film.pixels()[0].r / 0.001), pov_level, 256.0, 0.0,
                            "both warn and clamp to 256 (Lucent did not clamp before this suite; a C++ "
                            "SceneDesc is clamped by the scene builder)",
                            "equal"});
}

}  // namespace
}  // namespace lucent
