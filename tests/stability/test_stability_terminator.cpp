// Stability suite, the shadow terminator (issue 6, "where methods fail"): a
// low-poly sphere (48 to 288 triangles) with smooth normals, lit from the
// side so that the light grazes the facets near the terminator. The smooth
// normal says "lit" where the flat facet's neighbours already block the
// shadow ray, which shows as dark, faceted blocks along the terminator. The
// figure is the number of pixels that the mesh renders darker than the
// analytic sphere by more than 10/255, on the lit side (where the analytic
// sphere is lit) and inside the mesh's own outline, on Lucent and POV-Ray.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "tests/stability/stability_support.h"

namespace lucent {
namespace {

const char* kSetup = R"(#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -4> look_at 0 right 2.4*x up 2.4*y }
background { rgb <0, 0, 1> }
light_source { <100, 20, 0> rgb 1 }
#declare Matte = texture { pigment { rgb <1, 1, 0> } finish { ambient 0.1 diffuse 0.9 } };
)";

// A UV sphere of radius 1 with `bands` latitude bands and `segments`
// longitudes as an SDL mesh of smooth triangles (normals = positions).
std::string uv_sphere(int bands, int segments, int& triangles) {
  auto p = [&](int i, int j) {
    double th = kPi * i / bands, ph = 2.0 * kPi * j / segments;
    char b[96];
    std::snprintf(b, sizeof b, "<%.9f, %.9f, %.9f>", std::sin(th) * std::cos(ph), std::cos(th),
                  std::sin(th) * std::sin(ph));
    return std::string(b);
  };
  auto tri = [&](int i0, int j0, int i1, int j1, int i2, int j2) {
    ++triangles;
    return "smooth_triangle { " + p(i0, j0) + ", " + p(i0, j0) + ", " + p(i1, j1) + ", " + p(i1, j1) + ", " +
           p(i2, j2) + ", " + p(i2, j2) + " }\n";
  };
  triangles = 0;
  std::string m = "mesh {\n";
  for (int i = 0; i < bands; ++i)
    for (int j = 0; j < segments; ++j) {
      if (i > 0) m += tri(i, j, i, j + 1, i + 1, j);
      if (i < bands - 1) m += tri(i, j + 1, i + 1, j + 1, i + 1, j);
    }
  return m + "texture { Matte } }\n";
}

// Measured on Lucent (deterministic: no jitter), the same as POV-Ray's count
// pixel for pixel: both start shadow rays on the flat facet. A fix (Cycles'
// shadow-terminator offset along the shading normal) would lower them; a
// regression in the shadow ray's start or the mesh normals would raise them.
int kTerminatorBound(int triangles) {
  switch (triangles) {
    case 48: return 242;
    case 100: return 532;
    case 168: return 193;
    default: return 260;  // 288
  }
}

struct Terminator {
  int darkened = 0;  // lit-side pixels more than 10/255 darker than the analytic sphere
  int lit = 0;       // lit-side pixels inside both outlines
};

bool is_background(const Image& img, size_t i) {
  return img.pixels[i * 4] < 0.02f && img.pixels[i * 4 + 2] > 0.98f;
}

Terminator score(const Image& mesh, const Image& sphere) {
  Terminator t;
  for (size_t i = 0; i < mesh.pixel_count(); ++i) {
    if (is_background(mesh, i) || is_background(sphere, i)) continue;
    // Lit in the analytic image: above the ambient 0.1 (sRGB 0.35) by 10 steps.
    if (sphere.pixels[i * 4] < 0.35f + 10.0f / 255.0f) continue;
    ++t.lit;
    t.darkened += mesh.pixels[i * 4] < sphere.pixels[i * 4] - 10.0f / 255.0f;
  }
  return t;
}

TEST(StabilityTerminator, LowPolySmoothSpheresAgainstTheAnalyticSphere) {
  const int w = 160, h = 160;
  RenderSettings s;
  s.threads = 2;
  s.integrator = IntegratorKind::Whitted;
  std::string sphere = std::string(kSetup) + "sphere { 0, 1 texture { Matte } }\n";
  Image ref = stability::render_lucent(sphere, "terminator_sphere", w, h, s);
  auto ref_pov = stability::render_povray(sphere, "terminator_sphere", w, h);
  struct Size {
    int bands, segments;
  };
  for (Size z : {Size{4, 8}, Size{6, 10}, Size{8, 12}, Size{10, 16}}) {
    int triangles = 0;
    std::string sdl = std::string(kSetup) + uv_sphere(z.bands, z.segments, triangles);
    std::string tag = "terminator_" + std::to_string(triangles);
    Image mesh = stability::render_lucent(sdl, tag, w, h, s);
    Terminator lucent = score(mesh, ref);
    // The part that shadows cause: the same mesh under a shadowless light
    // (the rest is smooth shading on flat facets, against the true sphere).
    std::string unshadowed = sdl;
    unshadowed.replace(unshadowed.find("rgb 1 }"), 7, "rgb 1 shadowless }");
    Terminator shadow_only = score(mesh, stability::render_lucent(unshadowed, tag + "_shadowless", w, h, s));
    std::optional<double> pov;
    int pov_lit = 0;
    if (ref_pov) {
      if (auto img = stability::render_povray(sdl, tag, w, h)) {
        Terminator t = score(*img, *ref_pov);
        pov = t.darkened;
        pov_lit = t.lit;
      }
    }
    std::printf("FIGURE %s: darkened lit pixels: Lucent %d of %d (%d against its shadowless render), "
                "POV-Ray %s of %d\n",
                tag.c_str(), lucent.darkened, lucent.lit, shadow_only.darkened,
                pov ? std::to_string(int(*pov)).c_str() : "not run", pov_lit);
    // Measured (see reference/stability_known_differences.md); a shadow-ray
    // origin that moved back onto the facet would darken many more.
    const int bound = kTerminatorBound(triangles);
    EXPECT_LE(lucent.darkened, bound) << tag;
    char title[120];
    std::snprintf(title, sizeof title, "Shadow terminator: %d-triangle smooth sphere lit at grazing angles",
                  triangles);
    stability::record_figure({tag, "shadow terminator", title,
                              "lit pixels darker than the analytic sphere by > 10/255", "pixels",
                              double(lucent.darkened), pov, double(bound), double(lucent.lit),
                              std::to_string(shadow_only.darkened) +
                                  " of them are shadows (against a shadowless light): flat facets shadow "
                                  "the smooth-shaded points next to the terminator; the rest is smooth "
                                  "shading on flat facets"});
  }
}

}  // namespace
}  // namespace lucent
