// The Whitted integrator after POV-Ray 3.7's Trace (backend/render/trace.cpp
// facts, re-derived): see whitted.h. Only single-layer textures exist so far.
#include "core/render/whitted.h"

#include <algorithm>
#include <cmath>

#include "core/math/ray_offset.h"
#include "core/render/optics.h"

namespace lucent {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

double greyscale(const Color& c) { return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b; }
bool near_black(const Color& c) {
  return std::fabs(c.r) < kEpsilon && std::fabs(c.g) < kEpsilon && std::fabs(c.b) < kEpsilon;
}
Color filter_color(const ColorFT& c) { return c.rgb * c.filter + Color(c.transmit); }

// POV-Ray's empirical metallic Fresnel term for an angle with cosine `cos_angle`.
double metallic_fresnel(double cos_angle) {
  double x = std::fabs(std::acos(std::clamp(cos_angle, -1.0, 1.0))) / (kPi / 2.0);
  double f = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
  return std::clamp(f, 0.0, 1.0);
}

// Distance absorption of an interior over `depth` (fade_distance/fade_power).
Color fade(const InteriorDesc& in, double depth) {
  if (!(std::fabs(in.fade_distance) > kEpsilon)) return Color(1.0);
  if (in.fade_power >= 1000.0) return glm::exp(-(Color(1.0) - in.fade_color) * (depth / in.fade_distance));
  double k = 1.0 + std::pow(depth / in.fade_distance, in.fade_power);
  return in.fade_color + (Color(1.0) - in.fade_color) / k;
}

}  // namespace

WhittedIntegrator::WhittedIntegrator(const Scene& scene, int max_depth)
    : scene_(scene),
      max_level_(max_depth > 0 ? max_depth : scene.globals().max_trace_level),
      adc_bailout_(scene.globals().adc_bailout),
      ambient_light_(scene.globals().ambient_light),
      background_(scene.globals().background.rgb, 0.0) {
  // The camera may start inside objects: their interiors apply from the start.
  const Vec3& eye = scene.camera().location;
  for (size_t i = 0; i < scene.objects().size(); ++i)
    if (scene.inside_object(int(i), eye))
      camera_interiors_.push({int(i), &scene.object_material(int(i))});
}

SampleColor WhittedIntegrator::trace_camera(const Ray& ray, RayCounters& c) const {
  ++c.camera;
  Path path{1.0, 0, camera_interiors_};
  return trace(ray, RayKind::Camera, path, false, c);
}

SampleColor WhittedIntegrator::trace(const Ray& ray, RayKind kind, const Path& path,
                                     bool continued, RayCounters& c) const {
  if (path.level >= max_level_ || path.weight < adc_bailout_) {
    if (path.weight < adc_bailout_) ++c.adc_saved;
    else ++c.depth_limited;
    return SampleColor(0.0);
  }
  AccelHit hit;
  bool found = scene_.intersect(ray, kInfinity, kind, hit);
  SampleColor colour;
  if (found) {
    Path next = path;
    if (!continued) ++next.level;
    colour = shade(ray, hit, next, c);
  } else {
    colour = sky(ray);
  }
  // Fog over the ray's stretch, when it travels through air or hollow interiors.
  if (!scene_.fogs().empty() && hollow(path.interiors))
    apply_fog(ray, found ? hit.t : kInfinity, colour);
  return colour;
}

Vec3 WhittedIntegrator::spawn_origin(const SurfacePoint& sp, const Vec3& direction,
                                     const Ray& parent) const {
  // Offset to the side of the *geometric* surface the new ray leaves by: with
  // interpolated normals the shading normal can lie on the other side.
  Vec3 g = glm::dot(sp.geometric_normal, direction) >= 0.0 ? sp.geometric_normal
                                                            : -sp.geometric_normal;
  if (sp.on_mesh) return offset_ray_origin_float(sp.point, g);
  return offset_ray_origin_double(sp.point, g, parent.origin);
}

SampleColor WhittedIntegrator::shade(const Ray& ray, const AccelHit& hit, const Path& path,
                                     RayCounters& c) const {
  SurfacePoint sp = scene_.surface(ray, hit);
  const Material& m = *sp.material;
  const FinishDesc& f = m.finish;
  const Vec3& d = ray.direction;
  // The normal, flipped to face the incoming ray.
  Vec3 n = glm::dot(sp.normal, d) > 0.0 ? -sp.normal : sp.normal;
  ColorFT cp = m.pigment.eval(sp.point);
  double cos_incidence = -glm::dot(d, n);
  InteriorRef self{hit.object, &m};

  // Reflectivity and the reflected ray's weight.
  double reflect_weight = path.weight;
  Color reflec(0.0);
  if (f.reflection_fresnel) {
    double ior = path.interiors.fresnel_ior(self);
    double sqx = ior * ior + cos_incidence * cos_incidence - 1.0;
    if (sqx > 0.0) {
      double g = std::sqrt(sqx), ci = cos_incidence;
      double fr = 0.5 * ((g - ci) * (g - ci)) / ((g + ci) * (g + ci));
      fr *= 1.0 + std::pow(ci * (g + ci) - 1.0, 2) / std::pow(ci * (g - ci) + 1.0, 2);
      fr = std::clamp(fr, 0.0, 1.0);
      reflec = fr * f.reflection_max + (1.0 - fr) * f.reflection_min;
    } else {
      reflec = f.reflection_max;
    }
    reflect_weight *= max_component(reflec);
  } else {
    reflect_weight *= std::max(max_component(f.reflection_max), max_component(f.reflection_min));
    double frac = std::fabs(f.reflection_falloff - 1.0) > kEpsilon
                      ? std::pow(1.0 - cos_incidence, f.reflection_falloff)
                      : 1.0 - cos_incidence;
    if (std::fabs(frac) < kEpsilon) reflec = f.reflection_min;
    else if (std::fabs(frac - 1.0) < kEpsilon) reflec = f.reflection_max;
    else reflec = frac * f.reflection_max + (1.0 - frac) * f.reflection_min;
  }
  if (f.reflection_metallic != 0.0) {
    double fm = metallic_fresnel(cos_incidence);
    reflec *= Color(1.0) + f.reflection_metallic * (1.0 - fm) * (cp.rgb - Color(1.0));
  }

  // Ambient, emission and direct light, scaled by the opacity.
  double opacity = 1.0 - cp.filter - cp.transmit;
  Color result = cp.rgb * f.ambient * ambient_light_ * opacity + cp.rgb * f.emission * opacity;
  if (m.lit && !scene_.lights().empty())
    result += direct_light(sp, n, ray, cp, opacity, path.interiors, c);

  // Transmission.
  Color filter = filter_color(cp);
  if (f.conserve_energy)
    filter *= Color(std::min(1.0, 1.0 - reflec.r), std::min(1.0, 1.0 - reflec.g),
                    std::min(1.0, 1.0 - reflec.b));
  double trans = std::min(1.0, std::fabs(greyscale(filter)));
  double transmit = 0.0;
  bool tir = false;
  if (trans > adc_bailout_) {
    double w1 = std::max(std::fabs(filter.r), std::max(std::fabs(filter.g), std::fabs(filter.b)));
    SampleColor through(0.0);
    tir = refract(ray, hit, sp, n, path, path.weight * w1, through, c);
    // Leaving an interior: absorption over the distance travelled inside it.
    Color att = path.interiors.contains(self) ? fade(m.interior, hit.t) : Color(1.0);
    if (tir) {
      result += att * Color(through);
    } else {
      result += att * Color(through) * filter;
      transmit = greyscale(att) * through.w * trans;
    }
  }

  // Reflection (skipped after total internal reflection, which already
  // traced the reflected ray).
  if (!tir && (reflec.r != 0.0 || reflec.g != 0.0 || reflec.b != 0.0)) {
    Color r = Color(reflect(ray, sp, n, path, reflect_weight, c));
    // POV-Ray raises the reflected colour to 1/exponent (it stores the inverse).
    if (f.reflection_exponent != 1.0)
      r = glm::pow(glm::max(r, Color(0.0)), Color(1.0 / f.reflection_exponent));
    result += reflec * r;
  }
  return SampleColor(result, transmit);
}

Color WhittedIntegrator::direct_light(const SurfacePoint& sp, const Vec3& n, const Ray& ray,
                                      const ColorFT& cp, double opacity,
                                      const InteriorStack& interiors, RayCounters& c) const {
  const FinishDesc& f = sp.material->finish;
  bool double_illuminate = scene_.objects()[size_t(sp.object)].flags.double_illuminate;
  Color total(0.0);
  for (const Light& light : scene_.lights()) {
    // area_illumination attenuates each grid point on its own, later.
    LightSample ls = light.area_illumination() ? light.ray_to(sp.point, Vec3(0.0)) : light.sample(sp.point);
    if (near_black(ls.color)) continue;
    bool backside = false;
    double cos_light = glm::dot(n, ls.direction);
    if (!double_illuminate && !light.area_illumination() && cos_light < kEpsilon) {
      if (f.diffuse_back == 0.0) continue;
      backside = true;
    }
    Color cl = ls.color;
    if (!light.shadowless()) {
      cl = light.area() ? area_shadow(sp, ray, light, ls.color, interiors, c)
                        : shadow_filter(spawn_origin(sp, ls.direction, ray), ls, interiors, c);
      if (near_black(cl)) continue;
    }
    if (light.area_illumination()) {
      total += full_area_light(sp, n, ray, cp, opacity, light, cl, double_illuminate);
      continue;
    }
    total += light_terms(sp, n, ray, cp, opacity, light, ls.direction, cl, backside);
  }
  return total;
}

Color WhittedIntegrator::light_terms(const SurfacePoint& sp, const Vec3& n, const Ray& ray,
                                     const ColorFT& cp, double opacity, const Light& light,
                                     const Vec3& to_light, const Color& cl, bool backside) const {
  const Material& m = *sp.material;
  const FinishDesc& f = m.finish;
  const Vec3& d = ray.direction;
  Color total(0.0);
  double cos_light = glm::dot(n, to_light);
  double diffuse = backside ? f.diffuse_back : f.diffuse;
  if (diffuse > 0.0) {
    double intensity = f.brilliance != 1.0 ? std::pow(std::fabs(cos_light), f.brilliance)
                                           : std::fabs(cos_light);
    total += intensity * diffuse * opacity * cp.rgb * cl;
  }
  // No highlights from behind, nor from shadowless lights (POV-Ray's fill lights).
  if (backside || light.shadowless()) return total;
  // Metallic highlights take the pigment's colour, fading to white at grazing light.
  Color highlight = cl;
  if (f.metallic > 0.0 && m.has_highlights)
    highlight = cl * (Color(1.0) + f.metallic * (1.0 - metallic_fresnel(cos_light)) * (cp.rgb - Color(1.0)));
  if (f.phong > 0.0) {
    Vec3 r = d - 2.0 * glm::dot(d, n) * n;
    double cos_r = glm::dot(r, to_light);
    if (cos_r > 0.0 && (f.phong_size < 60.0 || cos_r > 0.0008))
      total += f.phong * std::pow(cos_r, f.phong_size) * highlight;
  }
  if (f.specular > 0.0) {
    Vec3 h = 0.5 * (to_light - d);
    double len = glm::length(h);
    if (len > 0.0) {
      double cos_h = glm::dot(h, n) / len;
      if (cos_h > 0.0) total += f.specular * std::pow(cos_h, m.specular_exponent) * highlight;
    }
  }
  return total;
}

Color WhittedIntegrator::shadow_filter(const Vec3& origin, const LightSample& ls,
                                       const InteriorStack& interiors, RayCounters& c) const {
  Color color = ls.color;
  Ray r{origin, ls.direction};
  double remaining = ls.distance * (1.0 - 1e-9);
  // A point beyond a parallel light's plane: POV-Ray's search bound is
  // negative and finds nothing, so the light is never blocked.
  if (!(remaining > 0.0)) return color;
  if (scene_.all_opaque()) {  // nothing to filter through: any blocker will do
    ++c.shadow;
    return scene_.occluded(r, remaining, RayKind::Shadow) ? Color(0.0) : color;
  }
  // The shadow ray starts in the lit point's interiors and toggles each
  // interior it crosses; fade applies over the stretch inside one (POV-Ray's
  // ComputeShadowTexture and ComputeShadowMedia).
  InteriorStack inside = interiors;
  for (int crossings = 0; crossings < 256; ++crossings) {
    ++c.shadow;
    AccelHit hit;
    if (!scene_.intersect(r, remaining, RayKind::Shadow, hit)) return color;
    SurfacePoint sp = scene_.surface(r, hit);
    const Material& m = *sp.material;
    if (m.pigment.opaque()) return Color(0.0);
    ColorFT cp = m.pigment.eval(sp.point);
    if (std::fabs(cp.filter) + std::fabs(cp.transmit) < adc_bailout_) return Color(0.0);
    color *= filter_color(cp);
    InteriorRef self{hit.object, &m};
    if (inside.contains(self) && m.interior.fade_power > 0.0) color *= fade(m.interior, hit.t);
    if (near_black(color)) return Color(0.0);
    if (inside.empty() || !inside.remove(self)) inside.push(self);
    r.origin = spawn_origin(sp, r.direction, r);
    remaining -= hit.t;
    if (remaining <= 0.0) return color;
  }
  return color;
}

bool WhittedIntegrator::refract(const Ray& ray, const AccelHit& hit, const SurfacePoint& sp,
                                const Vec3& n, const Path& path, double weight,
                                SampleColor& out, RayCounters& c) const {
  Path next{weight, path.level, path.interiors};
  double eta = next.interiors.cross(InteriorRef{hit.object, sp.material});
  Ray nray{{}, ray.direction};
  if (std::fabs(eta - 1.0) < kEpsilon) {
    nray.origin = spawn_origin(sp, nray.direction, ray);
    // Same index on both sides: the ray continues without using a trace level.
    ++c.refracted;
    out = trace(nray, RayKind::Refracted, next, true, c);
    return false;
  }
  if (!refract_direction(ray.direction, n, eta, nray.direction)) {
    // Total internal reflection: the reflected ray carries the transmitted weight.
    out = reflect(ray, sp, n, path, weight, c);
    return true;
  }
  nray.origin = spawn_origin(sp, nray.direction, ray);
  ++c.refracted;
  out = trace(nray, RayKind::Refracted, next, false, c);
  return false;
}

SampleColor WhittedIntegrator::reflect(const Ray& ray, const SurfacePoint& sp, const Vec3& n,
                                       const Path& path, double weight, RayCounters& c) const {
  Vec3 r = reflect_direction(ray.direction, n);
  ++c.reflected;
  Path next{weight, path.level, path.interiors};
  return trace({spawn_origin(sp, r, ray), r}, RayKind::Reflected, next, false, c);
}

}  // namespace lucent
