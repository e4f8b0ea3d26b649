// The SDL scene parser: shapes as POV-Ray stores them, textures that follow
// later transforms, declared textures with overrides, lights, globals,
// meshes, warnings (one per feature) and strict mode, and the diagnostics.
#include <fstream>

#include "importers/pov/pov_diagnostics.h"
#include "tests/pov/pov_test_util.h"

namespace lucent::pov {
namespace {

using test::Parsed;
using test::parse_error;

TEST(PovScene, PlaneIsNormalisedAndGlobalsRead) {
  Parsed p("global_settings { assumed_gamma 1.0 max_trace_level 7 adc_bailout 0.01 ambient_light rgb 0.5 }\n"
           "background { rgb <0.1, 0.2, 0.3> }\nplane { <0, 2, 0>, 4 }");
  ASSERT_EQ(p.scene.objects.size(), 1u);
  const auto& pl = std::get<PlaneDesc>(p.scene.objects[0].shape);
  EXPECT_DOUBLE_EQ(pl.normal.y, 1.0);
  // POV-Ray puts the plane 4 units along the normalised normal (y = 4), not
  // at 4 / |n|: measured with povray 3.7 (plane { <0, 0, 2>, 1 } hides a
  // sphere at z = 0.75 in Lucent before the fix and not in POV-Ray).
  EXPECT_DOUBLE_EQ(pl.distance, 4.0);
  EXPECT_EQ(p.scene.globals.max_trace_level, 7);
  EXPECT_DOUBLE_EQ(p.scene.globals.adc_bailout, 0.01);
  EXPECT_DOUBLE_EQ(p.scene.globals.ambient_light.g, 0.5);
  EXPECT_DOUBLE_EQ(p.scene.globals.background.rgb.b, 0.3);
}

TEST(PovScene, TextureFollowsLaterTransformsOnly) {
  Parsed p("sphere { 0, 1 translate x pigment { checker rgb 1 rgb 0 } translate y }");
  const ObjectDesc& o = p.scene.objects[0];
  ASSERT_GE(o.material, 0);
  const PigmentDesc& pig = p.scene.materials[size_t(o.material)].pigment;
  EXPECT_EQ(pig.pattern, PatternKind::Checker);
  Vec3 origin = pig.transform.point(Vec3(0.0));
  EXPECT_DOUBLE_EQ(origin.x, 0.0);  // the first translate came before the pigment
  EXPECT_DOUBLE_EQ(origin.y, 1.0);
  Vec3 centre = o.transform.point(Vec3(0.0));
  EXPECT_DOUBLE_EQ(centre.x, 1.0);
  EXPECT_DOUBLE_EQ(centre.y, 1.0);
}

TEST(PovScene, DeclaredTexturesWithOverrides) {
  Parsed p("#declare F = finish { ambient 0.2 phong 0.5 }\n"
           "#declare T = texture { pigment { rgb <1, 0, 0> } finish { F diffuse 0.9 } }\n"
           "sphere { 0, 1 texture { T finish { phong_size 10 reflection { 0.1, 0.8 falloff 2 exponent 0.5 metallic 1 fresnel } } } }\n"
           "box { 0, 1 texture { T } pigment { rgbt <0, 1, 0, 0.4> } finish { metallic roughness 0.2 } interior { ior 1.3 fade_power 2 } }");
  ASSERT_EQ(p.scene.objects.size(), 2u);
  const MaterialDesc& a = p.scene.materials[size_t(p.scene.objects[0].material)];
  EXPECT_DOUBLE_EQ(a.pigment.color.rgb.r, 1.0);
  EXPECT_DOUBLE_EQ(a.finish.ambient.r, 0.2);
  EXPECT_DOUBLE_EQ(a.finish.diffuse, 0.9);
  EXPECT_DOUBLE_EQ(a.finish.phong, 0.5);
  EXPECT_DOUBLE_EQ(a.finish.phong_size, 10.0);
  EXPECT_DOUBLE_EQ(a.finish.reflection_min.r, 0.1);
  EXPECT_DOUBLE_EQ(a.finish.reflection_max.g, 0.8);
  EXPECT_DOUBLE_EQ(a.finish.reflection_falloff, 2.0);
  EXPECT_DOUBLE_EQ(a.finish.reflection_exponent, 0.5);  // as written
  EXPECT_DOUBLE_EQ(a.finish.reflection_metallic, 1.0);
  EXPECT_TRUE(a.finish.reflection_fresnel);
  const MaterialDesc& b = p.scene.materials[size_t(p.scene.objects[1].material)];
  EXPECT_DOUBLE_EQ(b.pigment.color.rgb.g, 1.0);
  EXPECT_DOUBLE_EQ(b.pigment.color.transmit, 0.4);
  EXPECT_DOUBLE_EQ(b.finish.metallic, 1.0);
  EXPECT_DOUBLE_EQ(b.finish.roughness, 0.2);  // as written
  EXPECT_DOUBLE_EQ(b.finish.diffuse, 0.9);    // kept from T
  EXPECT_DOUBLE_EQ(b.interior.ior, 1.3);
  EXPECT_DOUBLE_EQ(b.interior.fade_power, 2.0);
}

TEST(PovScene, CsgChildrenInheritAndFlagsAreSet) {
  Parsed p("#declare S = sphere { 0, 1 }\ndifference { box { -1, 1 } object { S pigment { rgb 1 } } "
           "pigment { rgb 0.5 } no_shadow hollow inverse }");
  const ObjectDesc& d = p.scene.objects[0];
  const auto& csg = std::get<CsgDesc>(d.shape);
  EXPECT_EQ(csg.op, CsgDesc::Op::Difference);
  ASSERT_EQ(csg.children.size(), 2u);
  EXPECT_EQ(csg.children[0].material, -1);
  EXPECT_GE(csg.children[1].material, 0);
  EXPECT_TRUE(d.flags.no_shadow);
  EXPECT_TRUE(d.flags.hollow);
  EXPECT_TRUE(d.inverse);
}

TEST(PovScene, LightsAndCamera) {
  Parsed p("camera { location <0, 0, -5> look_at 0 angle 90 }\n"
           "light_source { <1, 2, 3> color rgb <1, 0.5, 0> spotlight point_at <0, 0, 0> radius 10 falloff 20 tightness 5 translate x }\n"
           "light_source { <0, 10, 0>, rgb 1 parallel shadowless fade_distance 2 fade_power 1 }");
  ASSERT_EQ(p.scene.lights.size(), 2u);
  const LightDesc& s = p.scene.lights[0];
  EXPECT_EQ(s.kind, LightDesc::Kind::Spot);
  EXPECT_DOUBLE_EQ(s.position.x, 2.0);
  EXPECT_DOUBLE_EQ(s.point_at.x, 1.0);  // point_at moves with the light
  EXPECT_DOUBLE_EQ(s.falloff, 20.0);
  EXPECT_DOUBLE_EQ(s.color.g, 0.5);
  EXPECT_EQ(p.scene.lights[1].kind, LightDesc::Kind::Parallel);
  EXPECT_TRUE(p.scene.lights[1].shadowless);
  EXPECT_DOUBLE_EQ(p.scene.lights[1].fade_distance, 2.0);
  EXPECT_DOUBLE_EQ(p.scene.camera.location.z, -5.0);
  EXPECT_NEAR(glm::length(p.scene.camera.right) / glm::length(p.scene.camera.direction), 2.0, 1e-9);
}

TEST(PovScene, MeshesAreSharedAndMesh2Expands) {
  Parsed p("#declare M = mesh { triangle { 0, x, y } smooth_triangle { 0, z, x, z, y, z } }\n"
           "object { M } object { M translate x }\n"
           "mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>, <0,1,0>, <1,1,0> }\n"
           "  normal_vectors { 1, z } face_indices { 2, <0, 1, 2>, <1, 3, 2> } normal_indices { 2, <0,0,0>, <0,0,0> } }");
  ASSERT_EQ(p.scene.objects.size(), 3u);
  ASSERT_EQ(p.scene.meshes.size(), 2u);  // the declared mesh once, placed twice
  EXPECT_EQ(std::get<MeshRefDesc>(p.scene.objects[0].shape).mesh, 0);
  EXPECT_EQ(std::get<MeshRefDesc>(p.scene.objects[1].shape).mesh, 0);
  EXPECT_EQ(p.scene.meshes[0].normals.size(), 6u);
  EXPECT_EQ(p.scene.meshes[1].indices.size(), 6u);
  EXPECT_DOUBLE_EQ(p.scene.meshes[1].positions[4].x, 1.0);
  EXPECT_DOUBLE_EQ(p.scene.meshes[1].positions[4].y, 1.0);
  EXPECT_DOUBLE_EQ(p.scene.meshes[1].normals[4].z, 1.0);
}

TEST(PovScene, BlenderExporterForms) {
  // render_povray writes a bare `angle` for orthographic cameras and
  // `radiosity { importance }` in every object: both parse, and the object
  // modifier warns about nothing when radiosity is off.
  Parsed p("camera { orthographic angle right <-4, 0, 0> up <0, 3, 0> }\n"
           "sphere { 0, 1 radiosity { importance 0.5 } }");
  EXPECT_NEAR(glm::length(p.scene.camera.right), 4.0, 1e-9);
  EXPECT_TRUE(p.warnings.empty());
  EXPECT_EQ(p.scene.objects.size(), 1u);
}

TEST(PovScene, Mesh2TextureListSharesMaterialsAndTakesTheObjectsInterior) {
  // Four faces, two textures: two materials (plus the object's), each with the
  // mesh's interior, so a ray refracts into and out of the same interior.
  Parsed p("mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>, <0,1,0>, <1,1,0> }\n"
           "  texture_list { 2, texture { pigment { rgb x } } texture { pigment { rgb y } } }\n"
           "  face_indices { 4, <0,1,2>, 0, <1,3,2>, 1, <0,2,1>, 0, <1,2,3>, 1 }\n"
           "  interior { ior 1.5 } }");
  ASSERT_EQ(p.scene.meshes.size(), 1u);
  const std::vector<int>& tm = p.scene.meshes[0].triangle_materials;
  ASSERT_EQ(tm.size(), 4u);
  EXPECT_EQ(tm[0], tm[2]);
  EXPECT_EQ(tm[1], tm[3]);
  EXPECT_NE(tm[0], tm[1]);
  EXPECT_EQ(p.scene.materials.size(), 3u);
  for (int m : tm) EXPECT_DOUBLE_EQ(p.scene.materials[size_t(m)].interior.ior, 1.5);
}

TEST(PovScene, DeclaredMeshTexturesFollowEachCopysTransformOnly) {
  Parsed p("#declare M = mesh { triangle { 0, x, y texture { pigment { rgb 1 } } } }\n"
           "object { M translate x } object { M translate y }");
  ASSERT_EQ(p.scene.meshes.size(), 1u);  // shared mesh: the first copy's textures
  int m = p.scene.meshes[0].triangle_materials.at(0);
  Vec3 o = p.scene.materials[size_t(m)].pigment.transform.point(Vec3(0.0));
  EXPECT_DOUBLE_EQ(o.x, 1.0);  // translated by the first copy only, not by both
  EXPECT_DOUBLE_EQ(o.y, 0.0);
}

TEST(PovScene, UnsupportedFeaturesWarnOnceAndStrictRefuses) {
  Parsed p("sphere { 0, 1 normal { facets 0.5 } }\nsphere { 0, 2 normal { facets 0.5 } }\n"
           "sphere_sweep { linear_spline 2, <0,0,0>, 0.1, <1,0,0>, 0.1 }\nglobal_settings { photons { } }\n"
           "global_settings { radiosity { } }\n");  // radiosity is supported: no warning
  int normals = 0, blobs = 0, photons = 0, radiosity = 0;
  for (const PovWarning& w : p.warnings) {
    normals += w.message.find("facets") != std::string::npos;
    blobs += w.message.find("sphere_sweep") != std::string::npos;
    photons += w.message.find("photons") != std::string::npos;
    radiosity += w.message.find("radiosity") != std::string::npos;
  }
  EXPECT_EQ(normals, 1);
  EXPECT_EQ(blobs, 1);
  EXPECT_EQ(photons, 1);
  EXPECT_EQ(radiosity, 0);
  EXPECT_EQ(p.warnings[0].loc.line, 1);
  EXPECT_EQ(p.scene.objects.size(), 2u);  // the sphere_sweep is left out
  PovOptions strict;
  strict.strict = true;
  EXPECT_NE(parse_error("sphere { 0, 1 normal { facets 0.5 } }", strict).find(":1:24: normal 'facets' is not supported"),
            std::string::npos);
}

TEST(PovScene, ErrorsAndDiagnostics) {
  EXPECT_NE(parse_error("sphere { 0, }").find(":1:13: expected an expression"), std::string::npos);
  EXPECT_NE(parse_error("sphere { 0, 1 frobnicate }").find(":1:15: unexpected 'frobnicate' in sphere"),
            std::string::npos);
  EXPECT_NE(parse_error("sphere { 0, 1").find("closing"), std::string::npos);
  EXPECT_NE(parse_error("plane { 0, 1 }").find("plane normal is zero"), std::string::npos);
  const char* file = "/tmp/lucent_pov_diag.pov";
  std::ofstream(file) << "// a scene\n  sphere { <0, 0, 0>, oops }\n";
  try {
    load_pov_scene(file, PovOptions{});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(format_pov_diagnostic(e),
              std::string(file) + ":2:23: error: undeclared identifier 'oops'\n"
                                  "  sphere { <0, 0, 0>, oops }\n"
                                  "                      ^\n");
  }
}

}  // namespace
}  // namespace lucent::pov
