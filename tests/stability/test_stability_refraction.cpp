// Stability suite, refraction (issue 6, "where methods fail"):
// - total internal reflection in a 45-degree glass prism (ior 1.5): the
//   camera looks through the entrance face, the hypotenuse reflects totally
//   (sin 45 * 1.5 > 1, Snell) and the exit face shows a green emitter at the
//   analytic value (1, or with Fresnel faces R0 = ((n-1)/(n+1))^2 in
//   POV-Ray's model); a red emitter sits where the light would go if the
//   hypotenuse let it through (it must stay at 0);
// - nested dielectrics: a glass sphere in water in a glass tank, with
//   POV-Ray's interior semantics (the water overlaps the tank's walls; the
//   innermost interior entered gives the ior): Lucent against POV-Ray;
// - thin shells: a hollow glass sphere whose shell is 1e-3 .. 1e-6 of its
//   radius, which in the limit leaves rays nearly undeviated: the image
//   against the same scene without the shell, away from the silhouette.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "tests/stability/stability_support.h"

namespace lucent {
namespace {

RenderSettings whitted(int w, int h) {
  RenderSettings s;
  s.width = w;
  s.height = h;
  s.threads = 2;
  s.integrator = IntegratorKind::Whitted;
  return s;
}

// --- Total internal reflection ----------------------------------------------

// The prism: x in -1..1, entrance face z = 0, exit face y = 1, hypotenuse
// z = y + 1 (its outward normal (0,-1,1)/sqrt 2, 45 degrees to the camera's
// rays). Rays along +z at |y| < 0.8 reflect at the hypotenuse into +y and
// leave through y = 1 towards the green emitter; the red one is where they
// would go if the hypotenuse let them through.
std::string prism_scene(bool fresnel) {
  return std::string(R"(#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 40 adc_bailout 1e-9 }
camera { orthographic location <0, 0, -5> direction z right 1.6*x up 1.6*y }
#declare Emit = finish { ambient 1 diffuse 0 };
box { <-10, 3, -10>, <10, 4, 2> pigment { rgb <0, 1, 0> } finish { Emit } }
plane { z, 6 pigment { rgb <1, 0, 0> } finish { Emit } }
intersection {
  box { <-1, -1, 0>, <1, 1, 2> }
  plane { <0, -1, 1>, 0.70710678118654752 }
  pigment { rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 )") +
         (fresnel ? "reflection { 0, 1 fresnel on } conserve_energy" : "") + R"( }
  interior { ior 1.5 }
}
)";
}

struct PrismFigures {
  double green_err = 0.0, red = 0.0;
};

PrismFigures prism_figures(const float* px, size_t n, size_t stride, double green) {
  PrismFigures f;
  for (size_t i = 0; i < n; ++i) {
    f.green_err = std::max(f.green_err, std::fabs(double(px[i * stride + 1]) - green));
    f.red = std::max(f.red, double(px[i * stride]));
  }
  return f;
}

TEST(StabilityRefraction, TotalInternalReflectionInAPrismMatchesFresnelAndSnell) {
  const double n = 1.5;
  // Snell: the hypotenuse's 45-degree incidence is past the critical angle,
  // so all of the light reflects: without Fresnel terms at the faces (POV-Ray
  // transmits a filter-1 pigment whole), every pixel is the emitter's 1.
  const double critical = std::asin(1.0 / n);
  ASSERT_GT(kPi / 4.0, critical);
  // With reflection { fresnel } and conserve_energy, physics gives the two
  // faces' normal-incidence transmission and their interreflections,
  // T0^2 / (1 - R0^2); POV-Ray's model (and Lucent's, which follows it)
  // takes R0 off once per slab: T0 (reference/stability_known_differences.md).
  const double r0 = std::pow((n - 1.0) / (n + 1.0), 2.0), t0 = 1.0 - r0;
  const double physical = t0 * t0 / (1.0 - r0 * r0);
  const int w = 64, h = 64;
  PrismFigures lucent[2], pov[2];
  bool have_pov = false;
  for (int fresnel = 0; fresnel < 2; ++fresnel) {
    std::string sdl = prism_scene(fresnel), tag = fresnel ? "tir_prism_fresnel" : "tir_prism";
    double green = fresnel ? t0 : 1.0;
    Film film = render_scene(stability::load_sdl(sdl, tag, w, h), whitted(w, h));
    lucent[fresnel] = prism_figures(&film.pixels()[0].r, film.pixels().size(), 4, green);
    if (auto img = stability::render_povray(sdl, tag, w, h, "-A +FN16 File_Gamma=1.0")) {
      pov[fresnel] = prism_figures(img->pixels.data(), img->pixel_count(), 4, green);
      have_pov = true;
    }
  }
  std::printf("FIGURE tir_prism: max |green - 1|: Lucent %.3g, POV-Ray %.3g; light through the "
              "hypotenuse: Lucent %.3g, POV-Ray %.3g; with Fresnel, max |green - T0|: Lucent %.3g, "
              "POV-Ray %.3g (physical %.6f)\n",
              lucent[0].green_err, pov[0].green_err, lucent[0].red, pov[0].red, lucent[1].green_err,
              pov[1].green_err, physical);
  // The film is float: 1e-5 is rounding; any light through the hypotenuse,
  // or a missed prism (a misplaced face), is far above it.
  constexpr double kBound = 1e-5;
  EXPECT_LT(lucent[0].green_err, kBound);
  EXPECT_EQ(lucent[0].red, 0.0);
  EXPECT_LT(lucent[1].green_err, kBound);
  EXPECT_EQ(lucent[1].red, 0.0);
  char note[400];
  std::snprintf(note, sizeof note,
                "critical angle %.2f deg < 45: light through the hypotenuse Lucent %.3g, POV-Ray %.3g. With "
                "Fresnel faces both give T0 = %.4f (max error Lucent %.2g, POV-Ray %.2g); physics gives "
                "T0^2/(1-R0^2) = %.4f: a model difference of both (16-bit PNG: POV-Ray's figure has "
                "1.5e-5 rounding)",
                critical * 180.0 / kPi, lucent[0].red, pov[0].red, t0, lucent[1].green_err, pov[1].green_err,
                physical);
  stability::record_figure({"refraction_tir_prism", "refraction",
                            "Total internal reflection in a 45-degree glass prism (ior 1.5)",
                            "max |pixel - analytic| (linear)", "radiance", lucent[0].green_err,
                            have_pov ? std::optional<double>(pov[0].green_err) : std::nullopt, kBound, 0.0,
                            note});
}

// --- Nested dielectrics --------------------------------------------------------

const char* kTank = R"(#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 20 }
camera { location <0.3, 1.4, -5> look_at <0, 0.8, 0> angle 42 }
light_source { <-3, 6, -6> rgb 1 }
plane { z, 3 pigment { checker rgb <1, 0.9, 0.2> rgb <0.1, 0.2, 0.8> scale 0.4 }
        finish { ambient 0.3 diffuse 0.7 } }
plane { y, -0.01 pigment { checker rgb 1 rgb 0.3 scale 0.5 } finish { ambient 0.3 diffuse 0.7 } }
#declare Glass = material {
  texture { pigment { rgbf <1, 1, 1, 0.97> }
            finish { ambient 0 diffuse 0 specular 0.6 roughness 0.005
                     reflection { 0.02, 1 fresnel on } conserve_energy } }
  interior { ior 1.5 } }
// The tank: 0.1 thick glass walls, open at the top.
difference { box { <-1.5, 0, -1>, <1.5, 2, 1> } box { <-1.4, 0.1, -0.9>, <1.4, 2.1, 0.9> }
             material { Glass } }
// The water overlaps the walls (POV-Ray's advice for coincident interiors).
box { <-1.45, 0.05, -0.95>, <1.45, 1.6, 0.95>
      material { texture { pigment { rgbf <0.85, 1, 1, 0.97> }
                           finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy } }
                 interior { ior 1.33 } } }
sphere { <0.2, 0.8, 0>, 0.55 material { Glass } }
)";

// Pixels whose 8-bit values differ by more than `tol` steps in any channel,
// and the mean absolute difference (0..1).
struct Diff {
  int wrong = 0;
  double mean = 0.0;
};

Diff compare(const Image& a, const Image& b, int tol = 2) {
  Diff d;
  for (size_t i = 0; i < a.pixel_count(); ++i) {
    double worst = 0.0;
    for (int c = 0; c < 3; ++c) {
      double e = std::fabs(double(a.pixels[i * 4 + size_t(c)]) - double(b.pixels[i * 4 + size_t(c)]));
      worst = std::max(worst, e);
      d.mean += e / 3.0;
    }
    d.wrong += worst * 255.0 > tol + 0.5;
  }
  d.mean /= double(a.pixel_count());
  return d;
}

TEST(StabilityRefraction, GlassSphereInWaterInAGlassTankMatchesPovRay) {
  const int w = 160, h = 120;
  Image lucent = stability::render_lucent(kTank, "nested_tank", w, h, whitted(w, h));
  auto pov = stability::render_povray(kTank, "nested_tank", w, h);
  if (!pov) GTEST_SKIP() << "povray is not installed: the nested-dielectrics figure is Lucent against POV-Ray";
  Diff d = compare(lucent, *pov);
  std::printf("FIGURE nested_tank: %d of %d pixels differ by > 2/255, mean |difference| %.3g\n", d.wrong,
              w * h, d.mean);
  // Measured: 7 pixels (of 19200, single pixels on edges seen through two
  // walls). One wrong ior anywhere along a path (the water's where the
  // glass's belongs, or air inside the sphere) moves hundreds.
  constexpr int kBound = 10;
  EXPECT_LE(d.wrong, kBound);
  char note[200];
  std::snprintf(note, sizeof note,
                "POV-Ray is the reference of this figure; mean |difference| %.2g", d.mean);
  stability::record_figure({"refraction_nested_tank", "refraction",
                            "Nested dielectrics: glass sphere in water in a glass tank (POV-Ray interiors)",
                            "pixels off POV-Ray by > 2/255", "pixels", double(d.wrong), std::nullopt, double(kBound),
                            double(w * h), note});
}

// --- Thin shells -------------------------------------------------------------

std::string shell_scene(double thickness) {
  char buf[1200];
  std::snprintf(buf, sizeof buf, R"(#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }
camera { orthographic location <0, 0, -5> direction z right 2.4*x up 2.4*y }
plane { z, 2 pigment { checker rgb 1 rgb <0.1, 0.1, 0.4> scale 0.1 } finish { ambient 1 diffuse 0 } }
%s
)",
                thickness > 0.0
                    ? ("difference { sphere { 0, 1 } sphere { 0, " + std::to_string(1.0 - thickness) +
                       " } pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 } interior { ior 1.5 } }")
                          .c_str()
                    : "");
  return buf;
}

// Pixels inside radius 0.9 (the shell's walls at < 26 degrees' incidence,
// where a parallel shell of thickness t displaces a ray by about t/3) that
// differ from the scene without the shell by more than 2/255.
int wrong_inside(const Image& img, const Image& ref, int w, int h) {
  int wrong = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double px = ((x + 0.5) / w - 0.5) * 2.4, py = ((y + 0.5) / h - 0.5) * 2.4;
      if (px * px + py * py > 0.81) continue;
      size_t i = size_t(y) * size_t(w) + size_t(x);
      double worst = 0.0;
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::fabs(double(img.pixels[i * 4 + size_t(c)]) - ref.pixels[i * 4 + size_t(c)]));
      wrong += worst * 255.0 > 2.5;
    }
  return wrong;
}

int pixels_inside(int w, int h) {
  int n = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double px = ((x + 0.5) / w - 0.5) * 2.4, py = ((y + 0.5) / h - 0.5) * 2.4;
      n += px * px + py * py <= 0.81;
    }
  return n;
}

TEST(StabilityRefraction, ThinGlassShellsLeaveRaysUndeviated) {
  const int w = 120, h = 120;
  const Image ref_lucent = stability::render_lucent(shell_scene(0.0), "shell_none", w, h, whitted(w, h));
  const auto ref_pov = stability::render_povray(shell_scene(0.0), "shell_none", w, h);
  const int inside = pixels_inside(w, h);
  for (double t : {1e-3, 1e-4, 1e-5, 1e-6}) {
    char tag[32];
    std::snprintf(tag, sizeof tag, "shell_%g", t);
    Image lucent = stability::render_lucent(shell_scene(t), tag, w, h, whitted(w, h));
    int lucent_wrong = wrong_inside(lucent, ref_lucent, w, h);
    std::optional<double> pov_wrong;
    if (ref_pov) {
      if (auto pov = stability::render_povray(shell_scene(t), tag, w, h))
        pov_wrong = wrong_inside(*pov, *ref_pov, w, h);
    }
    std::printf("FIGURE %s: pixels wrong inside r 0.9: Lucent %d, POV-Ray %s of %d\n", tag, lucent_wrong,
                pov_wrong ? std::to_string(int(*pov_wrong)).c_str() : "not run", inside);
    constexpr int kBound = 0;
    EXPECT_LE(lucent_wrong, kBound) << tag;
    char title[120];
    std::snprintf(title, sizeof title, "Thin shell: hollow glass sphere, shell %g of its radius", t);
    stability::record_figure({std::string("refraction_") + tag, "refraction", title,
                              "pixels off the undeviated limit (inside 0.9 R)", "pixels", double(lucent_wrong),
                              pov_wrong, double(kBound), double(inside),
                              "a ray lost in the shell (its second wall missed) keeps glass's ior and "
                              "bends or reflects away from the undeviated limit"});
  }
}

}  // namespace
}  // namespace lucent
