// SDL normals, layered textures and patterned textures: what the importer
// puts into MaterialDesc (defaults, bump_size, accuracy, maps, declared and
// #default normals, layers bottom first, texture_map and block-pattern
// entries, transforms that follow), and its errors and warnings.
#include <gtest/gtest.h>

#include "tests/pov/pov_test_util.h"

namespace lucent::pov::test {
namespace {

const MaterialDesc& material0(const Parsed& p) {
  const ObjectDesc& o = p.scene.objects.at(0);
  if (o.material < 0) throw Error("object 0 has no material");
  return p.scene.materials.at(size_t(o.material));
}

TEST(PovNormals, PatternBumpSizeAndDefaults) {
  Parsed p("sphere { 0, 1 pigment { rgb 1 } normal { bumps 0.7 scale 2 } }\n"
           "sphere { 0, 1 normal { dents } }\n"
           "sphere { 0, 1 normal { granite bump_size 0.3 accuracy 0.05 no_bump_scale } }");
  const NormalDesc& a = *material0(p).normal;
  EXPECT_EQ(a.pattern, PatternKind::Bumps);
  EXPECT_DOUBLE_EQ(a.amount, 0.7);
  EXPECT_DOUBLE_EQ(a.transform.point(Vec3(1.0)).x, 2.0);
  const NormalDesc& b = *p.scene.materials.at(size_t(p.scene.objects[1].material)).normal;
  EXPECT_EQ(b.pattern, PatternKind::Dents);
  EXPECT_DOUBLE_EQ(b.amount, 0.5);  // POV-Ray's default bump_size
  EXPECT_DOUBLE_EQ(b.accuracy, 0.02);
  EXPECT_FALSE(b.no_bump_scale);
  const NormalDesc& c = *p.scene.materials.at(size_t(p.scene.objects[2].material)).normal;
  EXPECT_EQ(c.pattern, PatternKind::Granite);
  EXPECT_DOUBLE_EQ(c.amount, 0.3);
  EXPECT_DOUBLE_EQ(c.accuracy, 0.05);
  EXPECT_TRUE(c.no_bump_scale);
}

TEST(PovNormals, DeclaredDefaultAndFollowingTransforms) {
  Parsed p("#declare N = normal { ripples 0.9 frequency 3 }\n"
           "#default { normal { wrinkles 0.2 } }\n"
           "sphere { 0, 1 texture { pigment { rgb 1 } normal { N scale 3 } } translate x }\n"
           "sphere { 0, 1 texture { pigment { rgb 1 } } }");
  const NormalDesc& a = *material0(p).normal;
  EXPECT_EQ(a.pattern, PatternKind::Ripples);
  EXPECT_DOUBLE_EQ(a.amount, 0.9);
  EXPECT_DOUBLE_EQ(a.params.frequency, 3.0);
  Vec3 origin = a.transform.point(Vec3(0.0));  // scale 3, then the object's translate
  EXPECT_DOUBLE_EQ(origin.x, 1.0);
  EXPECT_DOUBLE_EQ(a.transform.point(Vec3(1.0, 0.0, 0.0)).x, 4.0);
  const auto& b = p.scene.materials.at(size_t(p.scene.objects[1].material)).normal;
  ASSERT_TRUE(b);
  EXPECT_EQ(b->pattern, PatternKind::Wrinkles);  // from #default
  EXPECT_EQ(p.get("N").kind, Value::Kind::Normal);
}

TEST(PovNormals, MapsAndBlockNormals) {
  Parsed p("sphere { 0, 1 normal { gradient x slope_map { [0 <0, 1>] [0.5, <1, 0>] [1 <0, -1>] } } }\n"
           "sphere { 0, 1 normal { bozo normal_map { [0.3 bumps 0.8 scale 0.1] [0.7 dents] } } }\n"
           "sphere { 0, 1 normal { checker normal { bumps } normal { waves 0.2 } } }");
  const NormalDesc& a = *material0(p).normal;
  ASSERT_EQ(a.slope_map.size(), 3u);
  EXPECT_DOUBLE_EQ(a.slope_map[1].value, 0.5);
  EXPECT_DOUBLE_EQ(a.slope_map[1].height, 1.0);
  EXPECT_DOUBLE_EQ(a.slope_map[2].slope, -1.0);
  const NormalDesc& b = *p.scene.materials.at(size_t(p.scene.objects[1].material)).normal;
  ASSERT_EQ(b.map.size(), 2u);
  EXPECT_DOUBLE_EQ(b.map[0].value, 0.3);
  EXPECT_EQ(b.map[0].normal->pattern, PatternKind::Bumps);
  EXPECT_DOUBLE_EQ(b.map[0].normal->amount, 0.8);
  EXPECT_EQ(b.map[1].normal->pattern, PatternKind::Dents);
  const NormalDesc& c = *p.scene.materials.at(size_t(p.scene.objects[2].material)).normal;
  ASSERT_EQ(c.map.size(), 2u);
  EXPECT_EQ(c.map[1].normal->pattern, PatternKind::Waves);
  EXPECT_DOUBLE_EQ(c.map[1].normal->amount, 0.2);
}

TEST(PovNormals, UnsupportedPatternWarnsOnceAndIsFlat) {
  Parsed p("sphere { 0, 1 normal { facets 0.5 } }\nsphere { 0, 1 normal { facets } }");
  int count = 0;
  for (const PovWarning& w : p.warnings) count += w.message.find("facets") != std::string::npos;
  EXPECT_EQ(count, 1);
  EXPECT_EQ(material0(p).normal->pattern, PatternKind::Solid);  // no perturbation
}

TEST(PovTextures, LayeredTexturesBottomFirst) {
  Parsed p("#declare T = texture { pigment { rgb <1, 0, 0> } } texture { pigment { rgbt <0, 0, 1, 0.5> } }\n"
           "sphere { 0, 1 texture { T } }\n"
           "sphere { 0, 1 interior { ior 1.5 } texture { pigment { rgb 1 } } texture { pigment { rgbt 1 } finish { phong 1 } } }\n"
           "sphere { 0, 1 interior { ior 1.5 } texture { pigment { rgbt 1 } } }");
  const MaterialDesc& a = material0(p);
  ASSERT_EQ(a.layers.size(), 2u);
  EXPECT_DOUBLE_EQ(a.layers[0].pigment.color.rgb.r, 1.0);
  EXPECT_DOUBLE_EQ(a.layers[1].pigment.color.transmit, 0.5);
  const MaterialDesc& b = p.scene.materials.at(size_t(p.scene.objects[1].material));
  ASSERT_EQ(b.layers.size(), 2u);
  EXPECT_DOUBLE_EQ(b.layers[1].finish.phong, 1.0);
  EXPECT_DOUBLE_EQ(b.interior.ior, 1.5);
  // An interior alone is no texture: the first texture replaces the default.
  const MaterialDesc& c = p.scene.materials.at(size_t(p.scene.objects[2].material));
  EXPECT_TRUE(c.layers.empty());
  EXPECT_DOUBLE_EQ(c.pigment.color.transmit, 1.0);
  EXPECT_DOUBLE_EQ(c.interior.ior, 1.5);
}

TEST(PovTextures, TextureMapAndBlockPatternTextures) {
  Parsed p("#declare G = texture { pigment { rgb <0, 1, 0> } }\n"
           "sphere { 0, 1 texture { gradient x texture_map { [0.2 G] [0.8 pigment { rgb 1 } finish { phong 1 }] } turbulence 0.3 scale 2 } }\n"
           "sphere { 0, 1 texture { checker texture { G } texture { pigment { rgb 1 } normal { bumps } } } }");
  const MaterialDesc& a = material0(p);
  ASSERT_EQ(a.layers.size(), 1u);
  const TextureDesc& t = a.layers[0];
  EXPECT_EQ(t.pattern, PatternKind::Gradient);
  EXPECT_DOUBLE_EQ(t.params.turbulence.x, 0.3);
  EXPECT_DOUBLE_EQ(t.transform.point(Vec3(1.0)).x, 2.0);
  ASSERT_EQ(t.map.size(), 2u);
  EXPECT_DOUBLE_EQ(t.map[0].value, 0.2);
  EXPECT_DOUBLE_EQ(t.map[0].layers.at(0).pigment.color.rgb.g, 1.0);
  EXPECT_DOUBLE_EQ(t.map[1].layers.at(0).finish.phong, 1.0);
  // Entries live in the pattern's space: the texture's scale is not theirs.
  EXPECT_TRUE(t.map[1].layers.at(0).pigment.transform.is_identity());
  const TextureDesc& c = p.scene.materials.at(size_t(p.scene.objects[1].material)).layers.at(0);
  EXPECT_EQ(c.pattern, PatternKind::Checker);
  ASSERT_EQ(c.map.size(), 2u);
  ASSERT_TRUE(c.map[1].layers.at(0).normal);
  EXPECT_EQ(c.map[1].layers.at(0).normal->pattern, PatternKind::Bumps);
}

TEST(PovTextures, PigmentMapEntriesArePigmentBodies) {
  Parsed p("sphere { 0, 1 pigment { gradient y pigment_map { [0 rgb 1] [1 checker rgb 0 rgb 1 scale 0.1] } } }");
  const PigmentDesc& pig = material0(p).pigment;
  ASSERT_EQ(pig.map.size(), 2u);
  EXPECT_EQ(pig.map[0].pigment->pattern, PatternKind::Solid);
  EXPECT_EQ(pig.map[1].pigment->pattern, PatternKind::Checker);
}

TEST(PovTextures, LayeringErrorsHaveLocations) {
  std::string e = parse_error("sphere { 0, 1\n  texture { checker texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } }\n"
                              "  texture { pigment { rgbt 1 } } }");
  EXPECT_NE(e.find("lucent_pov_test.pov:3:3"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot layer over a patterned texture"), std::string::npos) << e;
  e = parse_error("sphere { 0, 1 texture { texture_map { [0 pigment { rgb 1 }] } } }");
  EXPECT_NE(e.find("texture_map needs a continuous pattern"), std::string::npos) << e;
  e = parse_error("sphere { 0, 1 normal { bumps slope_map { [0 <0, 1> } } }");
  EXPECT_NE(e.find("lucent_pov_test.pov:1:"), std::string::npos) << e;
}

}  // namespace
}  // namespace lucent::pov::test
