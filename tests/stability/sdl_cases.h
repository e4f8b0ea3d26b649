// Helpers for the stability suite's SDL cases (issue 6): the scene files of
// tests/stability/scenes with their parameters declared in front (#declare
// S = scale, T = translation, ...), and image comparisons that score Lucent's
// and POV-Ray's 8-bit images the same way.
#pragma once

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/stability/stability_support.h"

namespace lucent::stability {

// The text of tests/stability/scenes/<name>.pov (empty, with a test failure, if missing).
inline std::string scene_text(const std::string& name) {
  std::ifstream in(fs::path(LUCENT_SOURCE_DIR) / "tests" / "stability" / "scenes" / (name + ".pov"));
  if (!in) ADD_FAILURE() << "missing scene tests/stability/scenes/" << name << ".pov";
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// "#declare S = <scale>; #declare T = <t, 0.5 t, -t>;" followed by `extra`
// declarations and the scene: the same scene scaled by `scale` and moved
// `offset` from the origin (along (1, 0.5, -1)).
inline std::string placed(const std::string& scene, double scale, double offset,
                          const std::string& extra = "") {
  char head[256];
  std::snprintf(head, sizeof head, "#declare S = %.17g;\n#declare T = <%.17g, %.17g, %.17g>;\n", scale,
                offset, 0.5 * offset, -offset);
  return std::string(head) + extra + scene;
}

// The value of channel c (0..2) of pixel i; gray images repeat their channel.
inline float channel(const Image& img, size_t i, int c) {
  int k = img.channels >= 3 ? c : 0;
  return img.pixels[i * size_t(img.channels) + size_t(k)];
}

// Pixels where some colour channel differs by more than `levels` 8-bit levels.
inline long count_differing(const Image& a, const Image& b, int levels) {
  if (a.width != b.width || a.height != b.height) {
    ADD_FAILURE() << "image sizes differ";
    return long(a.pixel_count());
  }
  long n = 0;
  for (size_t i = 0; i < a.pixel_count(); ++i) {
    float worst = 0.0f;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(channel(a, i, c) - channel(b, i, c)));
    if (worst * 255.0f > float(levels) + 0.5f) ++n;
  }
  return n;
}

// Pixels where some channel of `lit` exceeds `dark` by more than `levels` 8-bit levels.
inline long count_brighter(const Image& lit, const Image& dark, int levels) {
  long n = 0;
  for (size_t i = 0; i < lit.pixel_count(); ++i) {
    float worst = 0.0f;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, channel(lit, i, c) - channel(dark, i, c));
    if (worst * 255.0f > float(levels) + 0.5f) ++n;
  }
  return n;
}

// Pixels with a NaN or infinite value in any channel.
inline long count_non_finite(const Image& img) {
  long n = 0;
  for (size_t i = 0; i < img.pixel_count(); ++i)
    for (int c = 0; c < img.channels; ++c)
      if (!std::isfinite(img.pixels[i * size_t(img.channels) + size_t(c)])) {
        ++n;
        break;
      }
  return n;
}

}  // namespace lucent::stability
