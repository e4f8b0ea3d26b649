// The importer's global_settings { radiosity { } }: every keyword into
// RadiositySettings with POV-Ray 3.7's defaults and range errors, rad_def.inc's
// Rad_Settings() macro, load_file/save_file warnings and object no_radiosity.
#include <filesystem>

#include "tests/pov/pov_test_util.h"

namespace lucent::pov::test {
namespace {

const RadiositySettings& rad(const Parsed& p) { return p.scene.globals.radiosity; }

TEST(PovRadiosity, OffWithoutABlockAndDefaultsWithAnEmptyOne) {
  Parsed none("global_settings { assumed_gamma 1 }");
  EXPECT_FALSE(rad(none).enabled);
  Parsed p("global_settings { radiosity { } }");
  const RadiositySettings& r = rad(p);
  EXPECT_TRUE(r.enabled);
  EXPECT_EQ(r.count, 35);
  EXPECT_EQ(r.direction_pool, 1600);
  EXPECT_DOUBLE_EQ(r.error_bound, 1.8);
  EXPECT_EQ(r.recursion_limit, 2);
  EXPECT_DOUBLE_EQ(r.brightness, 1.0);
  EXPECT_DOUBLE_EQ(r.gray_threshold, 0.0);
  EXPECT_DOUBLE_EQ(r.low_error_factor, 0.5);
  EXPECT_DOUBLE_EQ(r.minimum_reuse, 0.015);
  EXPECT_DOUBLE_EQ(r.maximum_reuse, 0.2);
  EXPECT_EQ(r.nearest_count, 5);
  EXPECT_DOUBLE_EQ(r.pretrace_start, 0.08);
  EXPECT_DOUBLE_EQ(r.pretrace_end, 0.04);
  EXPECT_DOUBLE_EQ(r.adc_bailout, 0.01);
  EXPECT_DOUBLE_EQ(r.max_sample, -1.0);
  EXPECT_FALSE(r.always_sample || r.normal || r.media || r.subsurface);
  EXPECT_EQ(r.loc.line, 1);
  EXPECT_TRUE(p.warnings.empty()) << p.warnings[0].message;
}

TEST(PovRadiosity, EveryKeyword) {
  Parsed p(R"(global_settings { radiosity {
      count 900, 2000 error_bound 0.2 recursion_limit 3 brightness 1.5
      gray_threshold 0.25 low_error_factor 0.7 minimum_reuse 0.01 maximum_reuse 0.3
      nearest_count 9, 4 pretrace_start 0.1 pretrace_end 0.01 always_sample on
      normal on media on subsurface on adc_bailout 0.005 max_sample 2.5
  } })");
  const RadiositySettings& r = rad(p);
  EXPECT_EQ(r.count, 900);
  EXPECT_EQ(r.direction_pool, 2000);
  EXPECT_DOUBLE_EQ(r.error_bound, 0.2);
  EXPECT_EQ(r.recursion_limit, 3);
  EXPECT_DOUBLE_EQ(r.brightness, 1.5);
  EXPECT_DOUBLE_EQ(r.gray_threshold, 0.25);
  EXPECT_DOUBLE_EQ(r.low_error_factor, 0.7);
  EXPECT_DOUBLE_EQ(r.minimum_reuse, 0.01);
  EXPECT_DOUBLE_EQ(r.maximum_reuse, 0.3);
  EXPECT_EQ(r.nearest_count, 9);
  EXPECT_EQ(r.nearest_count_pretrace, 4);
  EXPECT_DOUBLE_EQ(r.pretrace_start, 0.1);
  EXPECT_DOUBLE_EQ(r.pretrace_end, 0.01);
  EXPECT_TRUE(r.always_sample);
  EXPECT_TRUE(r.normal);
  EXPECT_TRUE(r.media);
  EXPECT_TRUE(r.subsurface);
  EXPECT_DOUBLE_EQ(r.adc_bailout, 0.005);
  EXPECT_DOUBLE_EQ(r.max_sample, 2.5);
}

// The block as Blender 3.4's render_povray writes it (render.py, radio_enable on).
TEST(PovRadiosity, BlenderExporterBlock) {
  Parsed p(R"(global_settings {
    assumed_gamma 1.0
    max_trace_level 5
    radiosity {
        adc_bailout 0.00392
        brightness 1
        count 35
        error_bound 1.8
        gray_threshold 0
        low_error_factor 0.5
        maximum_reuse 0.2
        minimum_reuse 0.015
        nearest_count 5
        pretrace_start 0.08
        pretrace_end 0.04
        recursion_limit 3
        always_sample 0
        normal 0
        media 0
        subsurface 0
    }
    ambient_light rgb<0, 0, 0>
})");
  EXPECT_TRUE(rad(p).enabled);
  EXPECT_EQ(rad(p).recursion_limit, 3);
  EXPECT_DOUBLE_EQ(rad(p).adc_bailout, 0.00392);
  EXPECT_FALSE(rad(p).always_sample || rad(p).normal || rad(p).media || rad(p).subsurface);
  EXPECT_EQ(p.scene.globals.max_trace_level, 5);
  EXPECT_TRUE(p.warnings.empty());
}

TEST(PovRadiosity, CountBeyondThePoolRaisesItAndOffFlagsStayOff) {
  Parsed p("global_settings { radiosity { count 2500 normal off always_sample 0 } }");
  EXPECT_EQ(rad(p).count, 2500);
  EXPECT_EQ(rad(p).direction_pool, 2500);
  EXPECT_FALSE(rad(p).normal);
  EXPECT_FALSE(rad(p).always_sample);
}

TEST(PovRadiosity, LoadAndSaveFileWarnAndAreIgnored) {
  Parsed p(R"(global_settings { radiosity { load_file "a.rad" save_file "b.rad" count 50 } })");
  EXPECT_EQ(rad(p).count, 50);
  ASSERT_EQ(p.warnings.size(), 2u);
  EXPECT_NE(p.warnings[0].message.find("load_file"), std::string::npos);
  EXPECT_NE(p.warnings[1].message.find("save_file"), std::string::npos);
}

TEST(PovRadiosity, OutOfRangeValuesAreErrorsWithLocations) {
  auto err = [](const std::string& body) {
    return parse_error("global_settings {\n radiosity { " + body + " } }");
  };
  EXPECT_NE(err("count 0").find(":2:14: radiosity count must be a positive number"),
            std::string::npos)
      << err("count 0");
  EXPECT_NE(err("count 100, 50").find("direction pool"), std::string::npos);
  EXPECT_NE(err("recursion_limit 0").find("recursion_limit must be in the range 1 to 20"),
            std::string::npos);
  EXPECT_NE(err("recursion_limit 21").find("1 to 20"), std::string::npos);
  EXPECT_NE(err("brightness 0").find("brightness must be a positive"), std::string::npos);
  EXPECT_NE(err("gray_threshold 1.5").find("gray_threshold must be from 0.0 to 1.0"),
            std::string::npos);
  EXPECT_NE(err("error_bound -1").find("error_bound"), std::string::npos);
  EXPECT_NE(err("nearest_count 21").find("nearest_count must be a value from 1 to 20"),
            std::string::npos);
  EXPECT_NE(err("nearest_count 5, 5").find("adaptive pretrace"), std::string::npos);
  EXPECT_NE(err("pretrace_end 0").find("pretrace_end must be greater than 0"), std::string::npos);
  EXPECT_NE(err("pretrace_start 1.5").find("pretrace_start"), std::string::npos);
  EXPECT_NE(err("minimum_reuse -0.1").find("minimum_reuse"), std::string::npos);
  EXPECT_NE(err("adc_bailout 0").find("adc_bailout"), std::string::npos);
  EXPECT_NE(err("load_file 3").find("file name string"), std::string::npos);
  EXPECT_NE(err("photons 3").find("unexpected 'photons' in radiosity"), std::string::npos);
}

TEST(PovRadiosity, RadDefIncludeRadSettingsMacro) {
  if (!std::filesystem::exists("/usr/share/povray-3.7/include/rad_def.inc"))
    GTEST_SKIP() << "rad_def.inc not installed (Debian package povray-includes)";
  Parsed p(R"(#version 3.7;
#include "rad_def.inc"
global_settings { radiosity { Rad_Settings(Radiosity_IndoorHQ, on, off) brightness 1.25 } }
#declare V = version;)");
  const RadiositySettings& r = rad(p);
  EXPECT_TRUE(r.enabled);
  EXPECT_EQ(r.count, 400);
  EXPECT_EQ(r.nearest_count, 8);
  EXPECT_DOUBLE_EQ(r.error_bound, 0.15);
  EXPECT_EQ(r.recursion_limit, 3);
  EXPECT_DOUBLE_EQ(r.low_error_factor, 0.5);
  EXPECT_DOUBLE_EQ(r.pretrace_end, 0.004);
  EXPECT_DOUBLE_EQ(r.adc_bailout, 0.005);
  EXPECT_DOUBLE_EQ(r.brightness, 1.25);  // written after the macro, so it wins
  EXPECT_TRUE(r.normal);
  EXPECT_FALSE(r.media);
  EXPECT_DOUBLE_EQ(p.num("V"), 3.7);  // the include restores the scene's #version

  Parsed fast(R"(#include "rad_def.inc"
global_settings { radiosity { Rad_Settings(Radiosity_Fast, off, off) } })");
  EXPECT_EQ(rad(fast).count, 80);
  EXPECT_EQ(rad(fast).recursion_limit, 1);
  EXPECT_DOUBLE_EQ(rad(fast).low_error_factor, 0.9);
  EXPECT_DOUBLE_EQ(rad(fast).minimum_reuse, 0.025);
}

TEST(PovRadiosity, DefaultDirectiveAndObjectRadiosityBlocksStillParse) {
  Parsed p(R"(#default { finish { ambient 0 diffuse 0.7 } }
global_settings { radiosity { count 100 } }
sphere { 0, 1 radiosity { importance 0.5 } }
sphere { 0, 1 no_radiosity }
sphere { 0, 1 no_radiosity off })");
  EXPECT_EQ(rad(p).count, 100);
  EXPECT_DOUBLE_EQ(p.scene.default_material.finish.diffuse, 0.7);
  ASSERT_EQ(p.scene.objects.size(), 3u);
  EXPECT_FALSE(p.scene.objects[0].flags.no_radiosity);
  EXPECT_TRUE(p.scene.objects[1].flags.no_radiosity);
  EXPECT_FALSE(p.scene.objects[2].flags.no_radiosity);
}

}  // namespace
}  // namespace lucent::pov::test
