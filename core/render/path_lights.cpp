// Light selection and sampling for next-event estimation (see path_lights.h).
#include "core/render/path_lights.h"

#include <cmath>

#include "core/render/path_material.h"

namespace lucent {

LightSampler::LightSampler(const Scene& scene) : scene_(scene) {
  std::vector<double> power;
  double radius = scene.bounds_radius();
  for (size_t i = 0; i < scene.physical_lights().size(); ++i) {
    entries_.push_back({Kind::Physical, int(i)});
    power.push_back(scene.physical_lights()[i].power(radius));
  }
  for (size_t i = 0; i < scene.emitters().size(); ++i) {
    const EmissiveTriangle& e = scene.emitters()[i];
    entries_.push_back({Kind::Emitter, int(i)});
    power.push_back(luminance(e.emission) * e.area * kPi * (e.double_sided ? 2.0 : 1.0));
  }
  if (scene.environment()) {
    entries_.push_back({Kind::Environment, 0});
    power.push_back(scene.environment()->power() * kPi * radius * radius);
  }
  if (entries_.empty()) return;
  double total = 0.0;
  for (double p : power) total += std::isfinite(p) && p > 0.0 ? p : 0.0;
  // Every light keeps a small share, so none is starved by a bad estimate.
  for (double& p : power) p = (std::isfinite(p) && p > 0.0 ? p : 0.0) + total * 1e-4 / double(power.size()) + 1e-300;
  double sum = 0.0;
  for (double p : power) sum += p;
  emitter_prob_.assign(scene.emitters().size(), 0.0);
  physical_prob_.assign(scene.physical_lights().size(), 0.0);
  for (size_t i = 0; i < entries_.size(); ++i) {
    double prob = power[i] / sum;
    prob_.push_back(prob);
    if (entries_[i].kind == Kind::Physical) physical_prob_[size_t(entries_[i].index)] = prob;
    if (entries_[i].kind == Kind::Emitter) emitter_prob_[size_t(entries_[i].index)] = prob;
    if (entries_[i].kind == Kind::Environment) environment_prob_ = prob;
  }
  choice_ = Distribution1D(std::move(power));
}

bool LightSampler::sample(const Vec3& p, double u_choice, const Vec2& u, LightSampleResult& out) const {
  if (entries_.empty()) return false;
  double unused;
  int cell;
  choice_.sample(u_choice, unused, cell);
  const Entry& e = entries_[size_t(cell)];
  double prob = prob_[size_t(cell)];
  switch (e.kind) {
    case Kind::Physical: {
      LightRay r = scene_.physical_lights()[size_t(e.index)].sample(p, u);
      if (!(r.pdf > 0.0) || !(max_component(r.radiance) > 0.0)) return false;
      out.wi = r.wi;
      out.distance = r.distance;
      out.radiance = r.radiance;
      out.pdf = r.pdf * prob;
      out.delta = r.delta;
      return true;
    }
    case Kind::Emitter: {
      const EmissiveTriangle& t = scene_.emitters()[size_t(e.index)];
      double su = std::sqrt(u.x);
      double b0 = 1.0 - su, b1 = u.y * su;
      Vec3 q = b0 * t.p0 + b1 * t.p1 + (1.0 - b0 - b1) * t.p2;
      Vec3 d = q - p;
      double d2 = glm::dot(d, d);
      if (!(d2 > 0.0)) return false;
      double dist = std::sqrt(d2);
      out.wi = d / dist;
      double cos_l = -glm::dot(t.normal, out.wi);
      if (!t.double_sided && cos_l <= 0.0) return false;
      cos_l = std::fabs(cos_l);
      if (cos_l < 1e-12) return false;
      out.distance = dist;
      out.radiance = t.emission;
      if (t.material && t.material->emissive_tex.present()) {
        SurfacePoint sp;  // only the uvs matter to the emissive texture
        double b2 = 1.0 - b0 - b1;
        sp.uv = b0 * t.uv[0] + b1 * t.uv[1] + b2 * t.uv[2];
        sp.uv1 = b0 * t.uv1[0] + b1 * t.uv1[1] + b2 * t.uv1[2];
        out.radiance = emission_at(scene_, *t.material, sp);
        if (!(max_component(out.radiance) > 0.0)) return false;
      }
      out.pdf = prob * d2 / (cos_l * t.area);
      out.delta = false;
      return true;
    }
    case Kind::Environment: {
      double pdf;
      Color radiance;
      out.wi = scene_.environment()->sample(u, pdf, radiance);
      if (!(pdf > 0.0)) return false;
      out.distance = kInfinity;
      out.radiance = radiance;
      out.pdf = pdf * prob;
      out.delta = false;
      return true;
    }
  }
  return false;
}

double LightSampler::pdf_emitter(int emitter, double dist, double cos_light) const {
  if (emitter < 0 || size_t(emitter) >= emitter_prob_.size()) return 0.0;
  const EmissiveTriangle& t = scene_.emitters()[size_t(emitter)];
  double c = std::fabs(cos_light);
  if (c < 1e-12) return 0.0;
  return emitter_prob_[size_t(emitter)] * dist * dist / (c * t.area);
}

double LightSampler::pdf_environment(const Vec3& wi) const {
  if (!scene_.environment()) return 0.0;
  return environment_prob_ * scene_.environment()->pdf(wi);
}

}  // namespace lucent
