// The importer's area_light, looks_like, sky_sphere, fog and gamma handling:
// fields and POV-Ray's defaults, how transforms reach axes, looks_like
// objects and fog up vectors, declared items, and the errors for bad input.
#include "tests/pov/pov_test_util.h"

namespace lucent::pov {
namespace {

using test::Parsed;
using test::parse_error;

TEST(PovAreaLight, FieldsDefaultsAndTransformedAxes) {
  Parsed p("light_source { <1, 2, 3>, rgb 1 area_light <2, 0, 0>, <0, 0, 4>, 5, 3 rotate y*90 }\n"
           "light_source { 0, 1 area_light x, y, 2, 2 adaptive 1 jitter circular orient area_illumination }");
  ASSERT_EQ(p.scene.lights.size(), 2u);
  const LightDesc& a = p.scene.lights[0];
  EXPECT_TRUE(a.area);
  EXPECT_EQ(a.size1, 5);
  EXPECT_EQ(a.size2, 3);
  EXPECT_EQ(a.adaptive, 100);  // POV-Ray's default: full subdivision
  EXPECT_FALSE(a.jitter || a.circular || a.orient || a.area_illumination);
  // rotate y*90 takes x to -z and z to x, as directions (no translation).
  EXPECT_NEAR(a.axis1.z, -2.0, 1e-12);
  EXPECT_NEAR(a.axis2.x, 4.0, 1e-12);
  EXPECT_NEAR(a.position.x, 3.0, 1e-12);
  const LightDesc& b = p.scene.lights[1];
  EXPECT_EQ(b.adaptive, 1);
  EXPECT_TRUE(b.jitter && b.circular && b.orient && b.area_illumination);
  EXPECT_TRUE(p.warnings.empty());
}

TEST(PovAreaLight, CommasAreOptional) {
  // balcony.pov writes `area_light 400*x 400*y  4,4`, quilt1.pov `<4 0 0> <0 0 4> 10 10`.
  Parsed p("light_source { 0, 1 area_light 400*x 400*y 4,4 }\n"
           "light_source { 0, 1 area_light <4 0 0> <0 0 4> 10 10 }");
  ASSERT_EQ(p.scene.lights.size(), 2u);
  EXPECT_DOUBLE_EQ(p.scene.lights[0].axis2.y, 400.0);
  EXPECT_EQ(p.scene.lights[0].size2, 4);
  EXPECT_DOUBLE_EQ(p.scene.lights[1].axis2.z, 4.0);
  EXPECT_EQ(p.scene.lights[1].size1, 10);
}

TEST(PovLights, ColourAfterADeclaredLightIsIgnoredAsPovRayDoes) {
  Parsed p("#declare Key = light_source { <1, 2, 3> color rgb 1 }\n"
           "light_source { Key translate x * -10 color rgb <0.3, 0.3, 0.4> }");
  ASSERT_EQ(p.scene.lights.size(), 1u);
  EXPECT_DOUBLE_EQ(p.scene.lights[0].color.b, 1.0);
  EXPECT_DOUBLE_EQ(p.scene.lights[0].position.x, -9.0);
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_NE(p.warnings[0].message.find("ignored"), std::string::npos);
}

TEST(PovLights, LightsInsideObjectsMoveWithThem) {
  // desk.pov places a declared light with object { }; lamps put a
  // light_source inside a union with its bulb.
  Parsed p("#declare L = light_source { <0, 5, 0> color rgb 1 }\n"
           "object { L translate x }\n"
           "#declare Lamp = union { light_source { <0, 1, 0> rgb 0.5 } sphere { 0, 1 } }\n"
           "object { Lamp translate z * 3 rotate y * 90 }");
  ASSERT_EQ(p.scene.lights.size(), 2u);
  EXPECT_DOUBLE_EQ(p.scene.lights[0].position.x, 1.0);
  EXPECT_DOUBLE_EQ(p.scene.lights[0].position.y, 5.0);
  EXPECT_NEAR(p.scene.lights[1].position.x, 3.0, 1e-12);  // z * 3 turned onto +x
  EXPECT_NEAR(p.scene.lights[1].position.y, 1.0, 1e-12);
  EXPECT_EQ(p.scene.objects.size(), 1u);  // the sphere; the bare light adds no object
  EXPECT_TRUE(p.warnings.empty());
}

TEST(PovAreaLight, BadSizesAreErrorsWithLocations) {
  EXPECT_NE(parse_error("light_source { 0, 1 area_light x, y, 0, 2 }").find(":1:38: area_light size must be greater than zero"),
            std::string::npos);
  EXPECT_NE(parse_error("light_source { 0, 1 area_light x, y, 1, 4 circular }").find("more than 1 point"),
            std::string::npos);
  // A missing comma is not an error (POV-Ray's Parse_Comma is optional), but
  // a missing size is.
  EXPECT_EQ(parse_error("light_source { 0, 1 area_light x, y 2, 2 }"), "");
  EXPECT_NE(parse_error("light_source { 0, 1 area_light x, y, 2 }"), "");
}

TEST(PovLooksLike, ObjectMovesToTheLightAndFollowsLaterTransforms) {
  Parsed p("light_source { <0, 5, 0>, 1 looks_like { sphere { 0, 0.5 } translate x } rotate z*90 }");
  ASSERT_EQ(p.scene.objects.size(), 1u);
  const ObjectDesc& o = p.scene.objects[0];
  EXPECT_TRUE(o.flags.no_shadow);
  // Moved to <0,5,0>, then the block's translate x: <1,5,0>; then the light's
  // rotate z*90: <-5,1,0>, where the light is now <-5,0,0>.
  Vec3 c = o.transform.point(Vec3(0.0));
  EXPECT_NEAR(c.x, -5.0, 1e-12);
  EXPECT_NEAR(c.y, 1.0, 1e-12);
  EXPECT_NEAR(p.scene.lights[0].position.x, -5.0, 1e-12);
}

TEST(PovLooksLike, DeclaredLightPlacesItsObjectEachTime) {
  Parsed p("#declare Bulb = sphere { 0, 0.2 pigment { rgb 1 } }\n"
           "#declare L = light_source { <0, 1, 0>, 1 looks_like { Bulb } }\n"
           "light_source { L translate x*2 }\nlight_source { L translate -x*2 }");
  ASSERT_EQ(p.scene.lights.size(), 2u);
  ASSERT_EQ(p.scene.objects.size(), 2u);
  EXPECT_NEAR(p.scene.objects[0].transform.point(Vec3(0.0)).x, 2.0, 1e-12);
  EXPECT_NEAR(p.scene.objects[1].transform.point(Vec3(0.0)).x, -2.0, 1e-12);
  EXPECT_NEAR(p.scene.objects[1].transform.point(Vec3(0.0)).y, 1.0, 1e-12);
}

TEST(PovLooksLike, OnlyOneAndItMustBeAnObject) {
  EXPECT_NE(parse_error("light_source { 0, 1 looks_like { sphere { 0, 1 } } looks_like { sphere { 0, 1 } } }")
                .find("only one looks_like"),
            std::string::npos);
  EXPECT_NE(parse_error("light_source { 0, 1 looks_like { 3 } }").find("expected an object"),
            std::string::npos);
}

TEST(PovSkySphere, PigmentsEmissionTransformAndDeclared) {
  Parsed p("#declare S = sky_sphere { pigment { rgb 1 } pigment { rgbt <0, 0, 1, 0.5> } }\n"
           "sky_sphere { S emission 0.5 rotate x*90 }");
  ASSERT_EQ(p.scene.sky_sphere.size(), 1u);
  const SkySphereDesc& s = p.scene.sky_sphere[0];
  ASSERT_EQ(s.pigments.size(), 2u);
  EXPECT_DOUBLE_EQ(s.pigments[1].color.transmit, 0.5);
  EXPECT_DOUBLE_EQ(s.emission.g, 0.5);
  EXPECT_NEAR(s.transform.vector(Vec3(0.0, 1.0, 0.0)).z, 1.0, 1e-12);
  EXPECT_TRUE(p.warnings.empty());
}

TEST(PovSkySphere, EmptyIsAnErrorAndASecondOneReplacesTheFirst) {
  EXPECT_NE(parse_error("sky_sphere { emission 1 }").find("empty sky_sphere"), std::string::npos);
  Parsed p("sky_sphere { pigment { rgb 1 } }\nsky_sphere { pigment { rgb 0.5 } pigment { rgb 0 } }");
  ASSERT_EQ(p.scene.sky_sphere.size(), 1u);
  EXPECT_EQ(p.scene.sky_sphere[0].pigments.size(), 2u);
  EXPECT_EQ(p.warnings.size(), 1u);
}

TEST(PovFog, FieldsDefaultsAndUpVector) {
  Parsed p("#declare C = rgb <0.5, 0.6, 0.7>;\n"
           "fog { distance 20 color rgbf <1, 1, 1, 0.4> }\n"
           "fog { fog_type 2 100 C fog_offset 1 fog_alt 2 up <0, 2, 0> rotate z*90 turbulence 0.5 "
           "octaves 20 omega 0.4 lambda 3 turb_depth 0.2 }");
  ASSERT_EQ(p.scene.fogs.size(), 2u);
  const FogDesc& a = p.scene.fogs[0];
  EXPECT_EQ(a.type, 1);
  EXPECT_DOUBLE_EQ(a.distance, 20.0);
  EXPECT_DOUBLE_EQ(a.color.filter, 0.4);
  EXPECT_FALSE(a.turbulent);
  EXPECT_DOUBLE_EQ(a.turb_depth, 0.5);
  const FogDesc& b = p.scene.fogs[1];
  EXPECT_EQ(b.type, 2);
  EXPECT_DOUBLE_EQ(b.distance, 100.0);  // a bare float, with a warning
  EXPECT_DOUBLE_EQ(b.color.rgb.g, 0.6);  // a bare colour identifier
  EXPECT_NEAR(b.up.x, -1.0, 1e-12);     // normalised, turned by the rotate
  EXPECT_TRUE(b.turbulent);
  EXPECT_DOUBLE_EQ(b.turbulence.y, 0.5);
  EXPECT_EQ(b.octaves, 10);  // clamped to 1..10
  EXPECT_DOUBLE_EQ(b.lambda, 3.0);
  EXPECT_EQ(p.warnings.size(), 1u);
}

TEST(PovFog, TranslateIsIgnoredWithAWarningAndBadItemsFail) {
  Parsed p("fog { distance 5 up y translate x*3 }");
  EXPECT_DOUBLE_EQ(p.scene.fogs[0].up.y, 1.0);
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_NE(p.warnings[0].message.find("translated"), std::string::npos);
  EXPECT_NE(parse_error("fog { distance 5 sphere }").find(":1:18: unexpected 'sphere' in fog"),
            std::string::npos);
  EXPECT_NE(parse_error("fog { distance 5 up 0 }").find("up vector"), std::string::npos);
}

TEST(PovGamma, AssumedGammaIsKeptWithoutWarnings) {
  Parsed p("#version 3.7;\nglobal_settings { assumed_gamma 2.2 }");
  EXPECT_DOUBLE_EQ(p.scene.globals.assumed_gamma, 2.2);
  EXPECT_FALSE(p.scene.globals.gamma_off);
  EXPECT_TRUE(p.warnings.empty());
}

TEST(PovGamma, LegacyVersionWithoutAssumedGammaTurnsGammaOff) {
  Parsed legacy("#version 3.6;\nsphere { 0, 1 }");
  EXPECT_TRUE(legacy.scene.globals.gamma_off);
  EXPECT_DOUBLE_EQ(legacy.scene.globals.language_version, 3.6);
  Parsed set("#version 3.6;\nglobal_settings { assumed_gamma 1.0 }");
  EXPECT_FALSE(set.scene.globals.gamma_off);
  Parsed modern("#version 3.7;\nsphere { 0, 1 }");
  EXPECT_FALSE(modern.scene.globals.gamma_off);
}

TEST(PovGamma, SrgbLiteralsGoIntoTheWorkingGamma) {
  Parsed p("#version 3.7;\nglobal_settings { assumed_gamma 2.2 }\n#declare C = srgb <0.5, 0.5, 0.5>;");
  double linear = std::pow((0.5 + 0.055) / 1.055, 2.4);
  EXPECT_NEAR(p.get("C").v[0], std::pow(linear, 1.0 / 2.2), 1e-9);
}

}  // namespace
}  // namespace lucent::pov
