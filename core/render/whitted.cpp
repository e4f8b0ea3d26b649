// The Whitted integrator after POV-Ray 3.7's Trace (backend/render/trace.cpp
// facts, re-derived): see whitted.h. Textures are walked as POV-Ray's
// ComputeOneTextureColour and ComputeLightedTexture do: patterned textures
// blend their entries' full results; plain layers add their own light, each
// seen through the filter colour of the layers above, refraction uses the
// top layer's normal and every layer reflects along its own normal.
#include "core/render/whitted.h"

#include <algorithm>
#include <cmath>

#include "core/math/fast_pow.h"
#include "core/math/ray_offset.h"
#include "core/render/optics.h"
#include "core/render/whitted_util.h"

using namespace lucent::whitted_detail;

namespace lucent {


WhittedIntegrator::WhittedIntegrator(const Scene& scene, int max_depth, RadiositySamples radiosity)
    : scene_(scene),
      max_level_(std::min(max_depth > 0 ? max_depth : scene.globals().max_trace_level, kMaxTraceLevelLimit)),
      adc_bailout_(scene.globals().adc_bailout),
      ambient_light_(scene.globals().ambient_light),
      radiosity_(scene.globals().radiosity),
      rad_samples_(radiosity),
      background_(scene.globals().background.rgb, 0.0) {
  // POV-Ray 3.7 ignores finish ambient under radiosity (older scenes keep it).
  use_ambient_ = !radiosity_.enabled || scene.globals().language_version < 3.7 - 1e-9;
  if (rad_samples_.first <= 0) rad_samples_.first = kDefaultRadiositySamples;
  if (rad_samples_.deeper <= 0) rad_samples_.deeper = kDefaultDeeperRadiositySamples;
  // The camera may start inside objects: their interiors apply from the start.
  const Vec3& eye = scene.camera().location;
  for (size_t i = 0; i < scene.objects().size(); ++i)
    if (scene.inside_object(int(i), eye))
      camera_interiors_.push({int(i), &scene.object_material(int(i))});
}

SampleColor WhittedIntegrator::trace_camera(const Ray& ray, RayCounters& c, double tmax,
                                            RadiosityTile* tile) const {
  ++c.camera;
  // The seed only drives the reference radiosity gather's sample rotation.
  const uint64_t seed = !tile && radiosity_.enabled ? camera_ray_seed(ray) : 0;
  Path path{1.0, 0, camera_interiors_, max_level_, adc_bailout_, 0, seed, tile};
  return trace(ray, RayKind::Camera, path, false, c, tmax);
}

SampleColor WhittedIntegrator::trace(const Ray& ray, RayKind kind, const Path& path,
                                     bool continued, RayCounters& c, double tmax,
                                     double* hit_distance) const {
  if (hit_distance) *hit_distance = kInfinity;
  if (path.level >= path.max_level || path.weight < path.adc_bailout) {
    if (path.weight < path.adc_bailout) ++c.adc_saved;
    else ++c.depth_limited;
    return SampleColor(0.0);
  }
  AccelHit hit;
  bool found = scene_.intersect(ray, tmax, kind, hit);
  SampleColor colour;
  if (found) {
    if (hit_distance) *hit_distance = hit.t;
    Path next = path;
    if (!continued) ++next.level;
    colour = shade(ray, hit, next, c);
  } else {
    colour = sky(ray);
  }
  // Fog over the ray's stretch, when it travels through air or hollow
  // interiors; not below a radiosity gather unless radiosity's `media` is on
  // (POV-Ray's radiosity tracer drops its volume quality flag).
  if (!scene_.fogs().empty() && hollow(path.interiors) &&
      (path.rad_depth == 0 || radiosity_.media))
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
  // The raw normal, flipped to face the incoming ray.
  Vec3 n = glm::dot(sp.normal, ray.direction) > 0.0 ? -sp.normal : sp.normal;
  Hit h{ray, hit, sp, n, path};
  return shade_texture(h, sp.material->texture, sp.point, nullptr, c);
}

SampleColor WhittedIntegrator::shade_texture(const Hit& h, const TextureNode& node, const Vec3& p,
                                             const WarpChain* warps, RayCounters& c) const {
  if (!node.patterned()) return lighted_texture(h, node.layers(), p, warps, c);
  TextureNode::Pick k = node.pick(p);
  WarpChain inner{&node, warps};
  SampleColor a = shade_texture(h, *k.cur, k.local, &inner, c);
  if (k.prev == k.cur) return a;
  SampleColor b = shade_texture(h, *k.prev, k.local, &inner, c);
  return k.f * a + (1.0 - k.f) * b;
}

Vec3 WhittedIntegrator::layer_normal(const TextureLayer& layer, const Vec3& p, const Vec3& raw,
                                     const WarpChain* warps) {
  if (!layer.normal) return raw;
  // Into the spaces of the enclosing texture patterns, outermost first.
  const WarpChain* chain[64];
  size_t depth = 0;
  for (const WarpChain* w = warps; w && depth < 64; w = w->outer) chain[depth++] = w;
  Vec3 n = raw;
  for (size_t i = depth; i-- > 0;) n = Normal::to_pattern(chain[i]->node->transform(), n, true);
  n = layer.normal->perturb(p, n);
  for (size_t i = 0; i < depth; ++i) n = Normal::from_pattern(chain[i]->node->transform(), n, true);
  return n;
}

Color WhittedIntegrator::reflectivity(const FinishDesc& f, double cos_incidence,
                                      const InteriorStack& interiors, const InteriorRef& self,
                                      double& weight) {
  Color reflec(0.0);
  if (f.reflection_fresnel) {
    double ior = interiors.fresnel_ior(self);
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
    weight *= max_component(reflec);
    return reflec;
  }
  weight *= std::max(max_component(f.reflection_max), max_component(f.reflection_min));
  double frac = std::fabs(f.reflection_falloff - 1.0) > kEpsilon
                    ? pow_fast(1.0 - cos_incidence, f.reflection_falloff)
                    : 1.0 - cos_incidence;
  if (std::fabs(frac) < kEpsilon) return f.reflection_min;
  if (std::fabs(frac - 1.0) < kEpsilon) return f.reflection_max;
  return frac * f.reflection_max + (1.0 - frac) * f.reflection_min;
}

SampleColor WhittedIntegrator::lighted_texture(const Hit& h, const std::vector<TextureLayer>& layers,
                                               const Vec3& p, const WarpChain* warps,
                                               RayCounters& c) const {
  const Ray& ray = h.ray;
  const Vec3& d = ray.direction;
  const Path& path = h.path;
  const Material& m = *h.sp.material;
  InteriorRef self{h.hit.object, &m};
  // Per layer, what its reflection needs later (POV-Ray's WNRX list).
  struct LayerReflection {
    double weight;
    Vec3 normal;
    Color reflec;
    double exponent;
  };
  LayerReflection inline_list[4];
  std::vector<LayerReflection> heap_list;
  LayerReflection* list = inline_list;
  if (layers.size() > 4) {
    heap_list.resize(layers.size());
    list = heap_list.data();
  }

  // The layers' own colours add up, each seen through the filter colour of
  // the layers above it; the remaining translucency stops the walk early.
  Color result(0.0), filter(1.0);
  double trans = 1.0;
  Vec3 top_normal = h.raw_normal;
  size_t count = 0;
  // Radiosity: gathered once per side, by the first layer it is worth it for.
  const bool radiosity = radiosity_.enabled && path.rad_depth < radiosity_.recursion_limit;
  bool front_done = false, back_done = false;
  Color front_amb(0.0), back_amb(0.0);
  for (; count < layers.size() && trans > path.adc_bailout; ++count) {
    const TextureLayer& layer = layers[count];
    const FinishDesc& f = layer.finish;
    Vec3 n = layer_normal(layer, p, h.raw_normal, warps);
    if (count == 0) top_normal = n;
    ColorFT cp = layer.pigment.eval(p);
    double cos_incidence = -glm::dot(d, n);
    LayerReflection& lr = list[count];
    lr.weight = path.weight * trans;
    lr.normal = n;
    lr.exponent = f.reflection_exponent;
    lr.reflec = reflectivity(f, cos_incidence, path.interiors, self, lr.weight);
    if (f.reflection_metallic != 0.0) {
      double fm = metallic_fresnel(cos_incidence);
      lr.reflec *= Color(1.0) + f.reflection_metallic * (1.0 - fm) * (cp.rgb - Color(1.0));
    }
    // Ambient, emission and direct light, scaled by the opacity.
    double opacity = 1.0 - cp.filter - cp.transmit;
    Color own = cp.rgb * f.emission * opacity;
    if (use_ambient_) own += cp.rgb * f.ambient * ambient_light_ * opacity;
    if (radiosity) {
      // Worth gathering when the layer could show enough of it (POV-Ray's test).
      double most = greyscale(filter * cp.rgb) * opacity;
      if (!front_done && most * f.diffuse > path.adc_bailout) {
        front_amb = radiosity_ambient(h, h.raw_normal, n, path.weight * most * f.diffuse, 0, c);
        front_done = true;
      }
      own += cp.rgb * front_amb * (opacity * f.diffuse);
      if (f.diffuse_back != 0.0) {
        if (!back_done && most * f.diffuse_back > path.adc_bailout) {
          back_amb = radiosity_ambient(h, -h.raw_normal, -n, path.weight * most * f.diffuse_back,
                                       1, c);
          back_done = true;
        }
        own += cp.rgb * back_amb * (opacity * f.diffuse_back);
      }
    }
    // A pretrace pass keeps only the cache it fills: the camera-level points'
    // own light is not needed (the gathers below them do light their hits).
    const bool pretrace_point = path.tile && path.tile->pretrace() && path.rad_depth == 0;
    if (layer.lit && !scene_.lights().empty() && !pretrace_point)
      own += direct_light(h.sp, layer, n, ray, cp, opacity, path.interiors,
                          path.rad_depth == 0, c);
    result += own * filter;
    filter *= filter_color(cp);
    if (f.conserve_energy)
      filter *= Color(std::min(1.0, 1.0 - lr.reflec.r), std::min(1.0, 1.0 - lr.reflec.g),
                      std::min(1.0, 1.0 - lr.reflec.b));
    trans = std::min(1.0, std::fabs(greyscale(filter)));
  }

  // Transmission, through the top layer's normal.
  double transmit = 0.0;
  bool tir = false;
  if (trans > path.adc_bailout) {
    double w1 = std::max(std::fabs(filter.r), std::max(std::fabs(filter.g), std::fabs(filter.b)));
    SampleColor through(0.0);
    tir = refract(ray, h.hit, h.sp, top_normal, h.raw_normal, path, path.weight * w1, through, c);
    // Leaving an interior: absorption over the distance travelled inside it.
    Color att = path.interiors.contains(self) ? fade(m.interior, h.hit.t) : Color(1.0);
    if (tir) {
      result += att * Color(through);
    } else {
      result += att * Color(through) * filter;
      transmit = greyscale(att) * through.w * trans;
    }
  }

  // Reflection per layer (after total internal reflection, which already
  // traced the top normal's reflected ray, only layers with other normals).
  for (size_t i = 0; i < count; ++i) {
    const LayerReflection& lr = list[i];
    if (tir && std::fabs(top_normal.x - lr.normal.x) <= kEpsilon &&
        std::fabs(top_normal.y - lr.normal.y) <= kEpsilon &&
        std::fabs(top_normal.z - lr.normal.z) <= kEpsilon)
      continue;
    if (lr.reflec.r == 0.0 && lr.reflec.g == 0.0 && lr.reflec.b == 0.0) continue;
    Color r = Color(reflect(ray, h.sp, lr.normal, h.raw_normal, path, lr.weight, c));
    // POV-Ray raises the reflected colour to 1/exponent (it stores the inverse).
    if (lr.exponent != 1.0) r = glm::pow(glm::max(r, Color(0.0)), Color(1.0 / lr.exponent));
    result += lr.reflec * r;
  }
  return SampleColor(result, transmit);
}

bool WhittedIntegrator::refract(const Ray& ray, const AccelHit& hit, const SurfacePoint& sp,
                                const Vec3& n, const Vec3& raw, const Path& path, double weight,
                                SampleColor& out, RayCounters& c) const {
  Path next = path;
  next.weight = weight;
  double eta = next.interiors.cross(InteriorRef{hit.object, sp.material});
  Ray nray{{}, ray.direction};
  if (std::fabs(eta - 1.0) < kEpsilon) {
    nray.origin = spawn_origin(sp, nray.direction, ray);
    // Same index on both sides: the ray continues without using a trace level.
    ++c.refracted;
    out = trace(nray, RayKind::Refracted, next, true, c);
    return false;
  }
  // A perturbed normal may face away from the ray: refract through its flip.
  Vec3 facing = glm::dot(ray.direction, n) <= 0.0 ? n : -n;
  if (!refract_direction(ray.direction, facing, eta, nray.direction)) {
    // Total internal reflection: the reflected ray carries the transmitted weight.
    out = reflect(ray, sp, n, raw, path, weight, c);
    return true;
  }
  nray.origin = spawn_origin(sp, nray.direction, ray);
  ++c.refracted;
  out = trace(nray, RayKind::Refracted, next, false, c);
  return false;
}

SampleColor WhittedIntegrator::reflect(const Ray& ray, const SurfacePoint& sp, const Vec3& n,
                                       const Vec3& raw, const Path& path, double weight,
                                       RayCounters& c) const {
  const Vec3& d = ray.direction;
  Vec3 r = d - 2.0 * glm::dot(d, n) * n;
  // A perturbed normal can send the ray below the raw surface: then mirror
  // by the raw normal instead (the ray went into the rear side of the
  // perturbed surface) or reflect it back up by the raw normal.
  double below = glm::dot(r, raw);
  if (below < 0.0) {
    if (glm::dot(r, n) < 0.0) r = d - 2.0 * glm::dot(d, raw) * raw;
    else r += -2.0 * below * raw;
  }
  r = glm::normalize(r);
  ++c.reflected;
  Path next = path;
  next.weight = weight;
  return trace({spawn_origin(sp, r, ray), r}, RayKind::Reflected, next, false, c);
}

}  // namespace lucent
