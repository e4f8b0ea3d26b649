// C++ twin of reference/scenes/csg_difference_merge.pov: a box minus a sphere,
// a sphere minus two cylinders, and three overlapping glass spheres as a merge
// and as a union, over a checker floor.
#include "reference/scenes/reference_scenes.h"
#include "reference/scenes/twin_helpers.h"

namespace lucent {

using namespace twin;

namespace {

// The three overlapping spheres the merge and the union share; they carry no
// texture of their own, so they inherit the CSG's.
ObjectDesc glass_cluster(const char* name, CsgDesc::Op op, int material, const Vec3& at) {
  return csg(name, op,
             {object("left", SphereDesc{{-0.45, 0, 0}, 0.6}, -1),
              object("right", SphereDesc{{0.45, 0, 0}, 0.6}, -1),
              object("top", SphereDesc{{0, 0.65, 0}, 0.55}, -1)},
             material, translate(at));
}

}  // namespace

SceneDesc make_csg_difference_merge_scene() {
  SceneDesc s = begin_scene("reference/scenes/csg_difference_merge.pov",
                            camera({0.2, 3.4, -8.5}, {0.1, 0.8, 0.5}, 60.0), {0.5, 0.6, 0.75}, 8);

  s.lights.push_back(point_light({-5, 9, -7}, {1, 1, 1}));
  s.lights.push_back(point_light({6, 5, -5}, {0.3, 0.3, 0.32}));

  int floor = add_material(
      s, "checker floor", checker({0.85, 0.85, 0.8}, {0.35, 0.35, 0.4}, translate({0.5, 0.5, 0.5})),
      Finish().ambient(0.12).diffuse(0.7));
  s.objects.push_back(object("floor", pov_plane({0, 1, 0}, 0), floor));

  // Box minus sphere: the cut faces carry the sphere's own orange texture.
  int box_blue = add_material(s, "box blue", rgb({0.3, 0.55, 0.9}),
                              Finish().ambient(0.1).diffuse(0.7).phong(0.6).phong_size(60));
  int cut_orange = add_material(s, "cut orange", rgb({1, 0.55, 0.1}),
                                Finish().ambient(0.1).diffuse(0.7).phong(0.4).phong_size(30));
  s.objects.push_back(csg("box minus sphere", CsgDesc::Op::Difference,
                          {object("box", BoxDesc{{-1, -1, -1}, {1, 1, 1}}, -1),
                           object("cutter", SphereDesc{{0, 0, 0}, 1.3}, cut_orange)},
                          box_blue, chain({rotate({0, 35, 0}), translate({-3.1, 1, 0.8})})));

  // Sphere minus two crossing cylinders; all faces inherit the red texture.
  int drilled_red = add_material(s, "drilled red", rgb({0.85, 0.2, 0.25}),
                                 Finish().ambient(0.1).diffuse(0.7).specular(0.5).roughness(0.02));
  s.objects.push_back(
      csg("sphere minus cylinders", CsgDesc::Op::Difference,
          {object("ball", SphereDesc{{0, 0, 0}, 1}, -1),
           object("vertical bore", CylinderDesc{{0, -1.5, 0}, {0, 1.5, 0}, 0.45}, -1),
           object("horizontal bore", CylinderDesc{{-1.5, 0, 0}, {1.5, 0, 0}, 0.35}, -1)},
          drilled_red, chain({rotate({-35, 25, 0}), translate({-0.9, 1, 0.3})})));

  // The glass of both clusters: one texture and interior, used twice.
  int glass = add_material(s, "green glass", rgbf({0.35, 0.9, 0.55}, 0.9),
                           Finish().ambient(0.0).diffuse(0.1).phong(0.8).phong_size(120),
                           Interior().ior(1.1));
  s.objects.push_back(glass_cluster("glass merge", CsgDesc::Op::Merge, glass, {3.3, 0.6, 0.6}));
  s.objects.push_back(glass_cluster("glass union", CsgDesc::Op::Union, glass, {1.2, 0.6, 0.2}));
  return s;
}

}  // namespace lucent
