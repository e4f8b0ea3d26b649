// A uniform wrapper over the BSDF lobes and a set of glTF parameter
// combinations, shared by the consistency and energy tests.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/bsdf/bsdf.h"
#include "core/bsdf/lobes.h"

namespace lucent::test {

struct AnyBsdf {
  std::string name;
  std::function<Color(const Vec3&, const Vec3&)> eval;
  std::function<double(const Vec3&, const Vec3&)> pdf;
  std::function<bool(const Vec3&, double, const Vec2&, BsdfSample&)> sample;
  bool reflection_only = false;
};

inline AnyBsdf wrap(const std::string& name, std::shared_ptr<LambertLobe> l) {
  return {name, [l](const Vec3& o, const Vec3& i) { return Color(l->eval(o, i)); },
          [l](const Vec3& o, const Vec3& i) { return l->pdf(o, i); },
          [l](const Vec3& o, double, const Vec2& u, BsdfSample& s) { return l->sample(o, u, s); },
          true};
}

inline AnyBsdf wrap(const std::string& name, std::shared_ptr<ConductorLobe> l) {
  return {name, [l](const Vec3& o, const Vec3& i) { return l->eval(o, i); },
          [l](const Vec3& o, const Vec3& i) { return l->pdf(o, i); },
          [l](const Vec3& o, double, const Vec2& u, BsdfSample& s) { return l->sample(o, u, s); },
          true};
}

inline AnyBsdf wrap(const std::string& name, std::shared_ptr<DielectricLobe> l) {
  return {name, [l](const Vec3& o, const Vec3& i) { return l->eval(o, i); },
          [l](const Vec3& o, const Vec3& i) { return l->pdf(o, i); },
          [l](const Vec3& o, double uc, const Vec2& u, BsdfSample& s) {
            return l->sample(o, uc, u, s);
          },
          false};
}

inline AnyBsdf wrap(const std::string& name, std::shared_ptr<GltfBsdf> b, bool reflection_only) {
  return {name, [b](const Vec3& o, const Vec3& i) { return b->eval(o, i); },
          [b](const Vec3& o, const Vec3& i) { return b->pdf(o, i); },
          [b](const Vec3& o, double uc, const Vec2& u, BsdfSample& s) {
            return b->sample(o, uc, u, s);
          },
          reflection_only};
}

inline std::string two_digits(double v) {
  std::string s = std::to_string(static_cast<int>(std::lround(v * 100)));
  return s;
}

inline GltfBsdfParams gltf_params(const Color& base, double m, double r, double t, bool thin) {
  GltfBsdfParams p;
  p.base_color = base;
  p.metallic = m;
  p.roughness = r;
  p.transmission = t;
  p.thin = thin;
  return p;
}

// Non-delta BSDFs covering every lobe and mixture.
inline std::vector<AnyBsdf> rough_bsdfs() {
  std::vector<AnyBsdf> v;
  v.push_back(wrap("lambert", std::make_shared<LambertLobe>()));
  for (double r : {0.1, 0.5, 1.0})
    v.push_back(wrap("conductor_r" + two_digits(r),
                     std::make_shared<ConductorLobe>(r * r, Color(0.9, 0.6, 0.3))));
  for (double r : {0.1, 0.5})
    for (bool thin : {false, true})
      v.push_back(wrap("dielectric_r" + two_digits(r) + (thin ? "_thin" : "_volume"),
                       std::make_shared<DielectricLobe>(r * r, 1.5, thin, Color(0.7, 0.8, 0.9))));
  struct G {
    double m, r, t;
    bool thin;
  };
  for (G g : {G{0, 0.5, 0, true}, G{1, 0.3, 0, true}, G{0.5, 0.8, 0, true}, G{0, 0.4, 1, false},
              G{0, 0.6, 0.5, true}, G{0.2, 0.3, 0.6, false}}) {
    auto b = std::make_shared<GltfBsdf>(gltf_params(Color(0.8, 0.5, 0.2), g.m, g.r, g.t, g.thin));
    v.push_back(wrap("gltf_m" + two_digits(g.m) + "_r" + two_digits(g.r) + "_t" + two_digits(g.t) +
                         (g.thin ? "_thin" : "_volume"),
                     b, g.t == 0.0));
  }
  return v;
}

}  // namespace lucent::test
