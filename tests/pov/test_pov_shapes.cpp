// The SDL importer's polygon, prism, lathe, sor, superellipsoid and blob
// (POV-Ray's point counts, closing rules and warnings), and clipped_by /
// bounded_by (clip objects follow later transforms, clipped_by { bounded_by }).
#include <fstream>

#include "core/scene/scene.h"
#include "tests/pov/pov_test_util.h"

namespace lucent::pov {
namespace {

using test::parse_error;
using test::Parsed;

bool has_warning(const Parsed& p, const std::string& text) {
  for (const PovWarning& w : p.warnings)
    if (w.message.find(text) != std::string::npos) return true;
  return false;
}

TEST(PovShapes, PolygonClosesSubPolygonsAndWarnsWhenOpen) {
  Parsed p(
      "polygon { 10, <0,0>, <1,0>, <1,1>, <0,1>, <0,0>, <0.2,0.2>, <0.8,0.2>, <0.8,0.8>, "
      "<0.2,0.8>, <0.2,0.2> }\n"
      "polygon { 3, <0,0,0>, <1,0,0>, <0,1,0> }");
  ASSERT_EQ(p.scene.objects.size(), 2u);
  const auto& a = std::get<PolygonDesc>(p.scene.objects[0].shape);
  EXPECT_EQ(a.points.size(), 10u);
  EXPECT_DOUBLE_EQ(a.points[1].x, 1.0);
  const auto& b = std::get<PolygonDesc>(p.scene.objects[1].shape);
  ASSERT_EQ(b.points.size(), 4u);  // closed by the parser
  EXPECT_EQ(b.points[3], b.points[0]);
  EXPECT_TRUE(has_warning(p, "polygon not closed"));
  EXPECT_NE(parse_error("polygon { 2, <0,0>, <1,0> }").find("at least three points"),
            std::string::npos);
}

TEST(PovShapes, PrismKeywordsHeightsAndChecks) {
  Parsed p(
      "prism { conic_sweep cubic_spline 1, -0.5, 6, <0,-1>, <1,0>, <0,1>, <-1,0>, <0,-1>, <1,0> "
      "open sturm }");
  const auto& pr = std::get<PrismDesc>(p.scene.objects.at(0).shape);
  EXPECT_EQ(pr.spline, SplineKind::Cubic);
  EXPECT_TRUE(pr.conic);
  EXPECT_TRUE(pr.open);
  EXPECT_DOUBLE_EQ(pr.height1, -0.5);  // swapped into order
  EXPECT_DOUBLE_EQ(pr.height2, 1.0);
  EXPECT_EQ(pr.points.size(), 6u);
  Parsed lin("prism { 0, 1, 3, <0,0>, <1,0>, <0,1> }");
  EXPECT_EQ(std::get<PrismDesc>(lin.scene.objects.at(0).shape).points.size(), 4u);
  EXPECT_TRUE(has_warning(lin, "linear prism not closed"));
  Parsed open_bez("prism { bezier_spline 0, 1, 4, <0,0>, <1,0>, <1,1>, <0,1> }");
  EXPECT_TRUE(open_bez.scene.objects.empty());  // not closed: POV-Ray ignores it
  EXPECT_TRUE(has_warning(open_bez, "prism not closed"));
  EXPECT_NE(parse_error("prism { quadratic_spline 0, 1, 4, <0,0>, <1,0>, <1,1>, <0,1> }")
                .find("at least five"),
            std::string::npos);
  EXPECT_NE(parse_error("prism { bezier_spline 0, 1, 5, <0,0>, <1,0>, <1,1>, <0,1>, <0,0> }")
                .find("four points"),
            std::string::npos);
}

TEST(PovShapes, LatheAndSor) {
  Parsed p(
      "lathe { bezier_spline 4, <0,0>, <1,0>, <1,1>, <0,1> }\n"
      "sor { 5, <0,0>, <1,0.1>, <0.5,0.5>, <0.8,1>, <0.8,1.2> open }");
  const auto& l = std::get<LatheDesc>(p.scene.objects.at(0).shape);
  EXPECT_EQ(l.spline, SplineKind::Bezier);
  EXPECT_EQ(l.points.size(), 4u);
  const auto& s = std::get<SorDesc>(p.scene.objects.at(1).shape);
  EXPECT_TRUE(s.open);
  EXPECT_EQ(s.points.size(), 5u);
  std::string e = parse_error("lathe { linear_spline 3, <0,0>, <-1,0.5>, <0,1> }");
  EXPECT_NE(e.find("lucent_pov_test.pov:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("incorrect point in lathe"), std::string::npos) << e;
  EXPECT_NE(parse_error("sor { 4, <0,0>, <1,1>, <1,0.5>, <1,2> }").find("surface of revolution"),
            std::string::npos);
  EXPECT_NE(parse_error("sor { 3, <0,0>, <1,1>, <1,2> }").find("at least four"), std::string::npos);
}

TEST(PovShapes, SuperellipsoidAndBlob) {
  Parsed p(
      "superellipsoid { <0.25, 1.5> scale 2 }\n"
      "blob { threshold 0.4 sphere { <1,0,0>, 2, 1.5 } sphere { 0, 1, strength -1 translate y }"
      " cylinder { 0, <0,2,0>, 0.5, 1 pigment { rgb 1 } } component 2, 0.7, <0,0,1> sturm pigment "
      "{ rgb x } }");
  const auto& se = std::get<SuperellipsoidDesc>(p.scene.objects.at(0).shape);
  EXPECT_DOUBLE_EQ(se.e, 0.25);
  EXPECT_DOUBLE_EQ(se.n, 1.5);
  const auto& b = std::get<BlobDesc>(p.scene.objects.at(1).shape);
  EXPECT_DOUBLE_EQ(b.threshold, 0.4);
  ASSERT_EQ(b.components.size(), 4u);
  EXPECT_DOUBLE_EQ(b.components[0].radius, 2.0);
  EXPECT_DOUBLE_EQ(b.components[0].strength, 1.5);
  EXPECT_DOUBLE_EQ(b.components[1].strength, -1.0);
  EXPECT_DOUBLE_EQ(b.components[1].a.y, 1.0);  // translated
  EXPECT_TRUE(b.components[2].cylinder);
  EXPECT_DOUBLE_EQ(b.components[2].b.y, 2.0);
  EXPECT_DOUBLE_EQ(b.components[3].strength, 2.0);
  EXPECT_DOUBLE_EQ(b.components[3].a.z, 1.0);
  EXPECT_TRUE(has_warning(p, "textures of blob components"));
  EXPECT_GE(p.scene.objects[1].material, 0);
}

TEST(PovShapes, ClippedByFollowsLaterTransforms) {
  Parsed p("sphere { 0, 1 translate x clipped_by { plane { y, 0 } box { -1, 1 } } translate 2*y }");
  const ObjectDesc& o = p.scene.objects.at(0);
  ASSERT_EQ(o.clipped_by.size(), 2u);
  // The clip saw only the translate after it.
  EXPECT_DOUBLE_EQ(o.clipped_by[0].transform.point(Vec3(0)).y, 2.0);
  EXPECT_DOUBLE_EQ(o.clipped_by[0].transform.point(Vec3(0)).x, 0.0);
  EXPECT_DOUBLE_EQ(o.transform.point(Vec3(0)).x, 1.0);
  // The builder accepts it (a SolidClipped around the sphere).
  auto scene = Scene::build(p.scene);
  ASSERT_TRUE(scene);
}

TEST(PovShapes, BoundedByIsIgnoredUnlessClippedByBoundedBy) {
  Parsed a("sphere { 0, 1 bounded_by { box { -0.5, 0.5 } } }");
  EXPECT_TRUE(a.scene.objects.at(0).clipped_by.empty());
  Parsed b("sphere { 0, 1 bounded_by { box { -0.5, 0.5 } } clipped_by { bounded_by } }");
  ASSERT_EQ(b.scene.objects.at(0).clipped_by.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<BoxDesc>(b.scene.objects[0].clipped_by[0].shape));
  Parsed c("sphere { 0, 1 clipped_by { plane { y, 0 } } bounded_by { clipped_by } }");
  EXPECT_EQ(c.scene.objects.at(0).clipped_by.size(), 1u);
  EXPECT_NE(
      parse_error("sphere { 0, 1 clipped_by { 42 } }").find("expected an object in clipped_by"),
      std::string::npos);
}

TEST(PovShapes, HeightFieldFromAGreyImage) {
  // A 3 x 2 8-bit PGM next to the (in-memory) scene's path, /tmp.
  {
    std::ofstream f("/tmp/lucent_hf_test.pgm", std::ios::binary);
    f << "P5\n3 2\n255\n";
    const unsigned char px[6] = {0, 51, 255, 10, 20, 30};
    f.write(reinterpret_cast<const char*>(px), 6);
  }
  Parsed p("height_field { pgm \"lucent_hf_test.pgm\" smooth water_level 0.25 scale 2 }");
  const auto& hf = std::get<HeightFieldDesc>(p.scene.objects.at(0).shape);
  EXPECT_EQ(hf.width, 3);
  EXPECT_EQ(hf.depth, 2);
  ASSERT_EQ(hf.heights.size(), 6u);
  EXPECT_DOUBLE_EQ(hf.heights[0], 0.0);
  EXPECT_DOUBLE_EQ(hf.heights[1], std::floor(51.0f / 255.0f * 65535.0f));
  EXPECT_DOUBLE_EQ(hf.heights[2], 65535.0);
  EXPECT_TRUE(hf.smooth);
  EXPECT_DOUBLE_EQ(hf.water_level, 0.25);
  EXPECT_TRUE(Scene::build(p.scene));
  std::string e = parse_error("height_field { png \"no_such_heights.png\" }");
  EXPECT_NE(e.find(":1:20: cannot find the height_field image 'no_such_heights.png'"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace lucent::pov
