// The command line's parsing as a library (apps/, lucent_cli): povray's
// switches and INI options turned into `lucent render` options, and the
// built-in scene catalogue, without starting a process.
#include <gtest/gtest.h>

#include <algorithm>

#include "apps/option_parser.h"
#include "apps/pov_settings.h"
#include "apps/pov_switches.h"
#include "apps/scene_catalog.h"

namespace lucent::cli {
namespace {

bool has(const Args& a, const std::string& s) {
  return std::find(a.begin(), a.end(), s) != a.end();
}

// The value after option `opt` in `a` ("" when absent).
std::string after(const Args& a, const std::string& opt) {
  auto it = std::find(a.begin(), a.end(), opt);
  return it == a.end() || it + 1 == a.end() ? "" : *(it + 1);
}

TEST(CliParsing, PovInvocationsAreRecognised) {
  EXPECT_TRUE(looks_like_pov_invocation({"scene.pov", "+W64"}));
  EXPECT_TRUE(looks_like_pov_invocation({"+Iscene.pov"}));
  EXPECT_FALSE(looks_like_pov_invocation({"render", "scene.pov"}));
  EXPECT_FALSE(looks_like_pov_invocation({"diff", "a.png", "b.png"}));
}

TEST(CliParsing, SwitchesBecomeRenderOptions) {
  Args r = translate_pov_switches({"+Iscene.pov", "+Oout.png", "+W64", "+H48", "+A0.3", "-J"});
  EXPECT_TRUE(has(r, "scene.pov")) << r.size();
  EXPECT_EQ(after(r, "-o"), "out.png");
  EXPECT_EQ(after(r, "--width"), "64");
  EXPECT_EQ(after(r, "--height"), "48");
}

TEST(CliParsing, LaterSwitchesWin) {
  PovSettings s;
  apply_pov_switch(s, "+W100", "cmd");
  apply_pov_switch(s, "+W200", "cmd");
  ASSERT_TRUE(s.width.has_value());
  EXPECT_EQ(*s.width, 200);
}

TEST(CliParsing, IniOptionsSetTheSameSettingsAsSwitches) {
  PovSettings a, b;
  apply_pov_switch(a, "+H77", "cmd");
  apply_pov_ini_option(b, "Height", "77", "test.ini:1");
  ASSERT_TRUE(a.height && b.height);
  EXPECT_EQ(*a.height, *b.height);
  apply_pov_ini_option(b, "Initial_Frame", "3", "test.ini:2");
  EXPECT_EQ(b.initial_frame, 3);
}

TEST(CliParsing, ABadValueIsAUsageErrorNamingItsOrigin) {
  PovSettings s;
  try {
    apply_pov_ini_option(s, "Width", "wide", "scene.ini:4");
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("scene.ini:4"), std::string::npos) << e.what();
  }
  EXPECT_THROW(translate_pov_switches({"scene.pov", "+NoSuchSwitch"}), UsageError);
}

TEST(CliParsing, TheShippedCatalogueHoldsOnlyTheDemo) {
  ASSERT_EQ(catalog_scenes().size(), 1u);
  EXPECT_EQ(catalog_scenes()[0].name, "demo");
  ASSERT_NE(find_catalog_scene("demo"), nullptr);
  EXPECT_EQ(find_catalog_scene("checker_mirror_d3"), nullptr);
  SceneDesc d = find_catalog_scene("demo")->build();
  EXPECT_FALSE(d.objects.empty());
}

}  // namespace
}  // namespace lucent::cli
