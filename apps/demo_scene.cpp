// The built-in default scene; see demo_scene.h.
#include "apps/demo_scene.h"

namespace lucent {

SceneDesc make_demo_scene() {
  SceneDesc s;
  s.source = "built-in demo scene (after Whitted, 1980)";
  s.camera.location = {0.0, 1.6, -6.0};
  Vec3 look_at{0.0, 0.9, 0.0};
  Vec3 dir = glm::normalize(look_at - s.camera.location);
  Vec3 right = glm::normalize(glm::cross(Vec3(0.0, 1.0, 0.0), dir));
  Vec3 up = glm::cross(dir, right);
  // POV-Ray's `angle 50` with right = 4/3: |direction| = 0.5 * |right| / tan(25 deg).
  s.camera.right = right * (4.0 / 3.0);
  s.camera.up = up;
  s.camera.direction = dir * (0.5 * (4.0 / 3.0) / std::tan(radians(25.0)));
  s.globals.background.rgb = {0.35, 0.55, 0.95};
  s.globals.max_trace_level = 8;

  LightDesc light;
  light.position = {-4.0, 8.0, -6.0};
  s.lights.push_back(light);

  MaterialDesc floor;
  floor.name = "checker floor";
  floor.pigment = PigmentDesc::checker(PigmentDesc::solid({0.95, 0.1, 0.05}),
                                       PigmentDesc::solid({0.95, 0.85, 0.1}));
  floor.pigment.transform = Transform::scale(Vec3(0.8));
  floor.finish.diffuse = 0.8;
  floor.finish.ambient = Color(0.15);
  int floor_id = s.add_material(floor);

  MaterialDesc mirror;
  mirror.name = "mirror";
  mirror.pigment = PigmentDesc::solid({0.9, 0.9, 0.9});
  mirror.finish.diffuse = 0.05;
  mirror.finish.ambient = Color(0.02);
  mirror.finish.reflection_min = mirror.finish.reflection_max = Color(0.85);
  mirror.finish.specular = 0.8;
  mirror.finish.roughness = 0.005;
  int mirror_id = s.add_material(mirror);

  MaterialDesc glass;
  glass.name = "glass";
  glass.pigment = PigmentDesc::solid({1.0, 1.0, 1.0}, 0.0, 0.92);
  glass.finish.ambient = Color(0.0);
  glass.finish.diffuse = 0.0;
  glass.finish.specular = 0.9;
  glass.finish.roughness = 0.002;
  glass.finish.reflection_min = Color(0.03);
  glass.finish.reflection_max = Color(1.0);
  glass.finish.reflection_fresnel = true;
  glass.finish.conserve_energy = true;
  glass.interior.ior = 1.5;
  int glass_id = s.add_material(glass);

  ObjectDesc plane;
  plane.name = "floor";
  plane.shape = PlaneDesc{{0.0, 1.0, 0.0}, 0.0};
  plane.material = floor_id;
  s.objects.push_back(plane);

  ObjectDesc ball;
  ball.name = "mirror sphere";
  ball.shape = SphereDesc{{0.9, 1.0, 1.2}, 1.0};
  ball.material = mirror_id;
  s.objects.push_back(ball);

  ObjectDesc lens;
  lens.name = "glass sphere";
  lens.shape = SphereDesc{{-0.9, 1.05, -0.6}, 0.8};
  lens.material = glass_id;
  s.objects.push_back(lens);
  return s;
}

}  // namespace lucent
