// Small builders the C++ twins of the reference .pov files share, so that each
// twin reads line by line like its .pov: POV-Ray style planes (normal
// normalised, distance divided by its length), transform chains in the order
// written, lights, materials and objects. Header-only; reference scenes only.
#pragma once

#include <cmath>
#include <initializer_list>
#include <string>
#include <utility>

#include "core/desc/pov_camera.h"
#include "core/desc/scene_desc.h"

namespace lucent::twin {

// POV-Ray `plane { <n>, d }`: the normal is normalised and d divided by |n|.
inline PlaneDesc pov_plane(const Vec3& n, double d) {
  double len = std::sqrt(glm::dot(n, n));
  return PlaneDesc{n / len, d / len};
}

// Transforms composed in the order they are written in the .pov file.
inline Transform chain(std::initializer_list<Transform> steps) {
  Transform t;
  for (const Transform& s : steps) t = t.then(s);
  return t;
}
inline Transform scale(const Vec3& s) {
  return Transform::scale(s);
}
inline Transform scale(double s) {
  return Transform::scale(Vec3(s));
}
inline Transform rotate(const Vec3& degrees) {
  return Transform::rotate(degrees);
}
inline Transform translate(const Vec3& t) {
  return Transform::translate(t);
}

// The camera every reference scene uses: `location L right x*4/3 up y
// look_at T angle A`.
inline CameraDesc camera(const Vec3& location, const Vec3& look_at, double angle) {
  PovCameraParams p;
  p.location = location;
  p.right = Vec3(4.0 / 3.0, 0.0, 0.0);
  p.up = Vec3(0.0, 1.0, 0.0);
  p.look_at = look_at;
  p.angle = angle;
  return resolve_pov_camera(p);
}

// `light_source { P color C }`.
inline LightDesc point_light(const Vec3& position, const Color& color) {
  LightDesc l;
  l.kind = LightDesc::Kind::Point;
  l.position = position;
  l.color = color;
  return l;
}

// `light_source { P color C spotlight point_at T radius R falloff F tightness K }`.
inline LightDesc spot_light(const Vec3& position, const Color& color, const Vec3& point_at,
                            double radius, double falloff, double tightness) {
  LightDesc l = point_light(position, color);
  l.kind = LightDesc::Kind::Spot;
  l.point_at = point_at;
  l.radius = radius;
  l.falloff = falloff;
  l.tightness = tightness;
  return l;
}

// `light_source { P color C parallel point_at T }`.
inline LightDesc parallel_light(const Vec3& position, const Color& color, const Vec3& point_at) {
  LightDesc l = point_light(position, color);
  l.kind = LightDesc::Kind::Parallel;
  l.point_at = point_at;
  return l;
}

// `pigment { rgb C }` and friends.
inline PigmentDesc rgb(const Color& c) {
  return PigmentDesc::solid(c);
}
inline PigmentDesc rgbf(const Color& c, double filter) {
  return PigmentDesc::solid(c, filter);
}
inline PigmentDesc rgbt(const Color& c, double transmit) {
  return PigmentDesc::solid(c, 0.0, transmit);
}

// `pigment { checker rgb A rgb B <pattern transforms> }`.
inline PigmentDesc checker(const Color& a, const Color& b, const Transform& pattern) {
  PigmentDesc p = PigmentDesc::checker(PigmentDesc::solid(a), PigmentDesc::solid(b));
  p.transform = pattern;
  return p;
}

// `finish { ... }` written as a chain of the keywords it uses, e.g.
// Finish().ambient(0.1).diffuse(0.7).phong(0.9).phong_size(12); everything
// not named keeps POV-Ray's default.
class Finish {
 public:
  Finish& ambient(double a) {
    f_.ambient = Color(a);
    return *this;
  }
  Finish& diffuse(double d) {
    f_.diffuse = d;
    return *this;
  }
  Finish& emission(double e) {
    f_.emission = Color(e);
    return *this;
  }
  // `reflection { ... metallic M }`.
  Finish& reflection_metallic(double m) {
    f_.reflection_metallic = m;
    return *this;
  }
  Finish& brilliance(double b) {
    f_.brilliance = b;
    return *this;
  }
  Finish& phong(double p) {
    f_.phong = p;
    return *this;
  }
  Finish& phong_size(double s) {
    f_.phong_size = s;
    return *this;
  }
  Finish& specular(double s) {
    f_.specular = s;
    return *this;
  }
  Finish& roughness(double r) {
    f_.roughness = r;
    return *this;
  }
  Finish& metallic(double m) {
    f_.metallic = m;
    return *this;
  }
  // `reflection R` (min = max = R).
  Finish& reflection(const Color& r) { return reflection(r, r); }
  // `reflection { MIN, MAX ... }`; the block's keywords follow as calls.
  Finish& reflection(const Color& min, const Color& max) {
    f_.reflection_min = min;
    f_.reflection_max = max;
    return *this;
  }
  Finish& falloff(double f) {
    f_.reflection_falloff = f;
    return *this;
  }
  Finish& exponent(double e) {
    f_.reflection_exponent = e;
    return *this;
  }
  Finish& fresnel() {
    f_.reflection_fresnel = true;
    return *this;
  }
  Finish& conserve_energy() {
    f_.conserve_energy = true;
    return *this;
  }
  operator FinishDesc() const { return f_; }

 private:
  FinishDesc f_;
};

// `interior { ... }`, the same way.
class Interior {
 public:
  Interior& ior(double i) {
    d_.ior = i;
    return *this;
  }
  Interior& fade_distance(double d) {
    d_.fade_distance = d;
    return *this;
  }
  Interior& fade_power(double p) {
    d_.fade_power = p;
    return *this;
  }
  Interior& fade_color(const Color& c) {
    d_.fade_color = c;
    return *this;
  }
  operator InteriorDesc() const { return d_; }

 private:
  InteriorDesc d_;
};

// Adds `texture { pigment finish } interior` as one material; returns its index.
inline int add_material(SceneDesc& s, std::string name, const PigmentDesc& pigment,
                        const FinishDesc& finish, const InteriorDesc& interior = {}) {
  MaterialDesc m;
  m.name = std::move(name);
  m.pigment = pigment;
  m.finish = finish;
  m.interior = interior;
  return s.add_material(std::move(m));
}

// One object: a shape, its material (-1: inherit from the parent CSG) and its
// object transform.
inline ObjectDesc object(std::string name, ShapeDesc shape, int material,
                         const Transform& transform = {}) {
  ObjectDesc o;
  o.name = std::move(name);
  o.shape = std::move(shape);
  o.material = material;
  o.transform = transform;
  return o;
}

// A CSG node over `children`.
inline ObjectDesc csg(std::string name, CsgDesc::Op op, std::initializer_list<ObjectDesc> children,
                      int material, const Transform& transform = {}) {
  CsgDesc c;
  c.op = op;
  c.children.assign(children.begin(), children.end());
  return object(std::move(name), std::move(c), material, transform);
}

// The global settings every .pov file starts with: assumed_gamma 1.0, the
// given max_trace_level and background, everything else POV-Ray's default.
inline SceneDesc begin_scene(std::string source, const CameraDesc& cam, const Color& background,
                             int max_trace_level = 5) {
  SceneDesc s;
  s.source = std::move(source);
  s.camera = cam;
  s.globals.background.rgb = background;
  s.globals.max_trace_level = max_trace_level;
  s.globals.assumed_gamma = 1.0;
  return s;
}

}  // namespace lucent::twin
