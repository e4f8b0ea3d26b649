// Stability suite, contact leaks (issue 6, "where methods fail"): objects
// resting on a floor (a sphere touching it at one point, a box whose bottom
// face lies in its plane, a cylinder lying on it) with the only light below
// the floor, and a cylinder, a box and a sphere passing through a wall with
// the light behind it (tests/stability/scenes/contact.pov). Every point the
// camera sees is then in shadow, from the geometry alone: a pixel brighter
// than the same scene rendered without the light is light that leaked under
// a contact (a shadow ray that started on the wrong side of the floor). Each
// scene is rendered as is, scaled by 1e-4 and 1e4, and moved 1e5 away.
// Figure: leaking pixels out of w*h, Lucent and POV-Ray. A control renders
// the same scene with the floor or wall `no_shadow`, which must light much
// of the objects (over 2% of the image: measured 3336 and 1012 pixels), so
// the light really does face what the camera sees.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/stability/sdl_cases.h"

namespace lucent {
namespace {

constexpr int kWidth = 160, kHeight = 120;
constexpr int kLevels = 2;

struct Case {
  const char* id;
  int scene;  // 1: floor, light below; 2: wall, light behind
  double scale;
  double offset;
};

std::string sdl(const Case& c, bool light_on, const std::string& occluder_extra = "") {
  std::string text = stability::scene_text("contact");
  if (!occluder_extra.empty()) {
    // The floor (scene 1) or the wall (scene 2) gets `no_shadow`.
    for (const char* plane : {"plane { y, 0 ", "plane { -z, 0 "}) {
      size_t at = text.find(plane);
      if (at != std::string::npos) text.insert(at + std::string(plane).size(), occluder_extra + " ");
    }
  }
  std::string extra = "#declare L = " + std::string(light_on ? "1" : "0") +
                      ";\n#declare SCENE = " + std::to_string(c.scene) + ";\n";
  return stability::placed(text, c.scale, c.offset, extra);
}

class StabilityContact : public ::testing::TestWithParam<Case> {};

TEST_P(StabilityContact, NoLightLeaksThroughContacts) {
  const Case& c = GetParam();
  std::string tag = std::string("contact_") + c.id;
  Image lit = stability::render_lucent(sdl(c, true), tag, kWidth, kHeight);
  Image dark = stability::render_lucent(sdl(c, false), tag + "_dark", kWidth, kHeight);
  long leaks = stability::count_brighter(lit, dark, kLevels);
  if (c.scale == 1.0 && c.offset == 0.0) {
    Image control = stability::render_lucent(sdl(c, true, "no_shadow"), tag + "_control", kWidth, kHeight);
    long lit_control = stability::count_brighter(control, dark, kLevels);
    std::printf("control %s: %ld pixels lit with the occluder no_shadow\n", c.id, lit_control);
    EXPECT_GT(lit_control, kWidth * kHeight / 50) << "the light must face what the camera sees";
  }
  std::optional<double> povray_leaks;
  auto pov_lit = stability::render_povray(sdl(c, true), tag, kWidth, kHeight);
  auto pov_dark = stability::render_povray(sdl(c, false), tag + "_dark", kWidth, kHeight);
  if (pov_lit && pov_dark) povray_leaks = double(stability::count_brighter(*pov_lit, *pov_dark, kLevels));
  std::printf("FIGURE contact %s: Lucent %ld, POV-Ray %s of %d pixels leak\n", c.id, leaks,
              povray_leaks ? std::to_string(long(*povray_leaks)).c_str() : "(not run)", kWidth * kHeight);
  EXPECT_EQ(leaks, 0) << c.id;
  stability::record_figure({tag, "self-intersection",
                            std::string(c.scene == 1 ? "Sphere, box and cylinder resting on a floor, light below "
                                                     : "Cylinder, box and sphere through a wall, light behind ") +
                                "(" + c.id + ")",
                            "lit pixels that must be in shadow", "pixels", double(leaks), povray_leaks, 0.0,
                            double(kWidth * kHeight),
                            "against the same scene without the light; ambient only must remain"});
}

INSTANTIATE_TEST_SUITE_P(
    Placements, StabilityContact,
    ::testing::Values(Case{"floor", 1, 1.0, 0.0}, Case{"floor_scaled_1em4", 1, 1e-4, 0.0},
                      Case{"floor_scaled_1e4", 1, 1e4, 0.0}, Case{"floor_translated_1e5", 1, 1.0, 1e5},
                      Case{"wall", 2, 1.0, 0.0}, Case{"wall_scaled_1em4", 2, 1e-4, 0.0},
                      Case{"wall_scaled_1e4", 2, 1e4, 0.0}, Case{"wall_translated_1e5", 2, 1.0, 1e5}),
    [](const auto& info) { return std::string(info.param.id); });

}  // namespace
}  // namespace lucent
