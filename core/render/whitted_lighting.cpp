// The Whitted integrator's light sources: direct light on a texture layer
// (diffuse with brilliance and diffuse_back, phong, specular, metallic
// highlights) and shadow rays filtered through transparent textures and
// interiors, after POV-Ray 3.7's ComputeDiffuseLight and ComputeShadowColour.
#include <algorithm>
#include <cmath>

#include "core/render/whitted.h"
#include "core/math/fast_pow.h"
#include "core/render/whitted_util.h"

using namespace lucent::whitted_detail;

namespace lucent {

Color WhittedIntegrator::direct_light(const SurfacePoint& sp, const TextureLayer& layer,
                                      const Vec3& n, const Ray& ray, const ColorFT& cp,
                                      double opacity, const InteriorStack& interiors,
                                      bool highlights, RayCounters& c) const {
  const FinishDesc& f = layer.finish;
  bool double_illuminate = scene_.objects()[size_t(sp.object)].flags.double_illuminate;
  Color total(0.0);
  for (const Light& light : scene_.lights()) {
    // Below a radiosity gather an area light is its centre point (POV-Ray's
    // radiosity tracer runs without its area-light quality flag).
    const bool area = light.area() && highlights;
    const bool full_area = light.area_illumination() && highlights;
    // area_illumination attenuates each grid point on its own, later.
    LightSample ls = full_area ? light.ray_to(sp.point, Vec3(0.0)) : light.sample(sp.point);
    if (near_black(ls.color)) continue;
    bool backside = false;
    double cos_light = glm::dot(n, ls.direction);
    if (!double_illuminate && !full_area && cos_light < kEpsilon) {
      if (f.diffuse_back == 0.0) continue;
      backside = true;
    }
    Color cl = ls.color;
    if (!light.shadowless()) {
      cl = area ? area_shadow(sp, ray, light, ls.color, interiors, c)
                : shadow_filter(spawn_origin(sp, ls.direction, ray), ls, interiors, c);
      if (near_black(cl)) continue;
    }
    if (full_area) {
      total += full_area_light(sp, layer, n, ray, cp, opacity, light, cl, double_illuminate,
                               highlights);
      continue;
    }
    total += light_terms(layer, n, ray, cp, opacity, light, ls.direction, cl, backside, highlights);
  }
  return total;
}

Color WhittedIntegrator::light_terms(const TextureLayer& layer, const Vec3& n, const Ray& ray,
                                     const ColorFT& cp, double opacity, const Light& light,
                                     const Vec3& to_light, const Color& cl, bool backside,
                                     bool highlights) const {
  const FinishDesc& f = layer.finish;
  const Vec3& d = ray.direction;
  Color total(0.0);
  double cos_light = glm::dot(n, to_light);
  double diffuse = backside ? f.diffuse_back : f.diffuse;
  if (diffuse > 0.0) {
    double intensity = f.brilliance != 1.0 ? pow_fast(std::fabs(cos_light), f.brilliance)
                                           : std::fabs(cos_light);
    total += intensity * diffuse * opacity * cp.rgb * cl;
  }
  // No highlights from behind, nor from shadowless lights (POV-Ray's fill
  // lights), nor for radiosity gather rays.
  if (backside || light.shadowless() || !highlights) return total;
  // Metallic highlights take the pigment's colour, fading to white at grazing light.
  Color highlight = cl;
  if (f.metallic > 0.0 && layer.has_highlights)
    highlight = cl * (Color(1.0) + f.metallic * (1.0 - metallic_fresnel(cos_light)) * (cp.rgb - Color(1.0)));
  if (f.phong > 0.0) {
    Vec3 r = d - 2.0 * glm::dot(d, n) * n;
    double cos_r = glm::dot(r, to_light);
    if (cos_r > 0.0 && (f.phong_size < 60.0 || cos_r > 0.0008))
      total += f.phong * pow_fast(cos_r, f.phong_size) * highlight;
  }
  if (f.specular > 0.0) {
    Vec3 h = 0.5 * (to_light - d);
    double len = glm::length(h);
    if (len > 0.0) {
      double cos_h = glm::dot(h, n) / len;
      if (cos_h > 0.0) total += f.specular * pow_fast(cos_h, layer.specular_exponent) * highlight;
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
  // An opaque blocker anywhere on the way ends the walk below in black (no
  // ray can reach the 256-crossing cap first: Scene::opaque_first_shadows),
  // so one yes/no query over the opaque objects settles most shadow rays.
  // Counted as one shadow ray when it settles the test; when it does not, the
  // walk's rays are counted as before (so unblocked counts stay POV-Ray's).
  if (scene_.opaque_first_shadows() && scene_.occluded_by_opaque(r, remaining, RayKind::Shadow)) {
    ++c.shadow;
    return Color(0.0);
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
    if (m.opaque()) return Color(0.0);
    color *= m.texture.shadow_filter(sp.point);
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

}  // namespace lucent
