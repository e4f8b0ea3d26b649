// WhittedIntegrator: recursive ray tracing with POV-Ray 3.7's lighting model
// (ambient, emission, diffuse with brilliance, phong, specular, metallic;
// reflection with falloff/fresnel/exponent/metallic; refraction with the
// interior stack, total internal reflection and fade absorption; shadow rays
// filtered through transparent objects), and POV-Ray's ray-weight bookkeeping
// for adc_bailout and max_trace_level. It sees only the Scene's queries.
#pragma once

#include "core/render/interior_stack.h"
#include "core/render/ray_counters.h"
#include "core/sampling/pixel_sampler.h"
#include "core/scene/scene.h"

namespace lucent {

class WhittedIntegrator {
 public:
  // max_depth <= 0 uses the scene's max_trace_level.
  WhittedIntegrator(const Scene& scene, int max_depth);

  // Radiance (linear rgb) and transmit (see-through to the background) along
  // a camera ray.
  SampleColor trace_camera(const Ray& ray, RayCounters& counters) const;

 private:
  struct Path {
    double weight;
    int level;  // rays traced so far on this path (POV-Ray's trace level)
    InteriorStack interiors;
  };

  // What the texture walk needs of one hit: the ray, the hit, its surface
  // data and the raw normal turned to face the ray (POV-Ray's rawnormal).
  struct Hit {
    const Ray& ray;
    const AccelHit& hit;
    const SurfacePoint& sp;
    Vec3 raw_normal;
    const Path& path;
  };
  // The texture patterns the walk has entered, innermost first: layer
  // normals are taken into their spaces before perturbation and back after.
  struct WarpChain {
    const TextureNode* node;
    const WarpChain* outer;
  };

  SampleColor trace(const Ray& ray, RayKind kind, const Path& path, bool continued,
                    RayCounters& c) const;
  SampleColor shade(const Ray& ray, const AccelHit& hit, const Path& path, RayCounters& c) const;
  // POV-Ray's ComputeOneTextureColour: a patterned node blends the results
  // of its entries; a plain one is lit (lighted_texture).
  SampleColor shade_texture(const Hit& h, const TextureNode& node, const Vec3& p,
                            const WarpChain* warps, RayCounters& c) const;
  // POV-Ray's ComputeLightedTexture over plain layers (top first) at p.
  SampleColor lighted_texture(const Hit& h, const std::vector<TextureLayer>& layers,
                              const Vec3& p, const WarpChain* warps, RayCounters& c) const;
  // A layer's normal at p: the raw normal through the enclosing patterns'
  // spaces and the layer's perturbation (the raw normal when it has none).
  static Vec3 layer_normal(const TextureLayer& layer, const Vec3& p, const Vec3& raw,
                           const WarpChain* warps);
  // POV-Ray's ComputeReflectivity: the reflection colour of a finish at an
  // incidence; scales `weight` by the largest reflection it can give.
  static Color reflectivity(const FinishDesc& f, double cos_incidence,
                            const InteriorStack& interiors, const InteriorRef& self,
                            double& weight);
  Color direct_light(const SurfacePoint& sp, const TextureLayer& layer, const Vec3& n,
                     const Ray& ray, const ColorFT& pigment, double opacity,
                     const InteriorStack& interiors, RayCounters& c) const;
  // Diffuse, phong and specular from one light direction with colour `cl`.
  Color light_terms(const TextureLayer& layer, const Vec3& n, const Ray& ray,
                    const ColorFT& pigment, double opacity, const Light& light,
                    const Vec3& to_light, const Color& cl, bool backside) const;
  Color shadow_filter(const Vec3& origin, const LightSample& ls, const InteriorStack& interiors,
                      RayCounters& c) const;
  // Area lights (whitted_area.cpp): the shadowed colour averaged over the
  // grid, and area_illumination's per-grid-point lighting.
  Color area_shadow(const SurfacePoint& sp, const Ray& ray, const Light& light, const Color& color,
                    const InteriorStack& interiors, RayCounters& c) const;
  Color full_area_light(const SurfacePoint& sp, const TextureLayer& layer, const Vec3& n,
                        const Ray& ray, const ColorFT& pigment, double opacity,
                        const Light& light, const Color& cl, bool double_illuminate) const;
  // sky_sphere and background for a ray that hits nothing (whitted_atmosphere.cpp),
  // and the fogs over a stretch of `depth` along a ray.
  SampleColor sky(const Ray& ray) const;
  void apply_fog(const Ray& ray, double depth, SampleColor& colour) const;
  bool hollow(const InteriorStack& interiors) const;
  // Returns true on total internal reflection; `out` receives the colour.
  // `n` is the (top layer's) normal facing the ray, `raw` the unperturbed one.
  bool refract(const Ray& ray, const AccelHit& hit, const SurfacePoint& sp, const Vec3& n,
               const Vec3& raw, const Path& path, double weight, SampleColor& out,
               RayCounters& c) const;
  SampleColor reflect(const Ray& ray, const SurfacePoint& sp, const Vec3& n, const Vec3& raw,
                      const Path& path, double weight, RayCounters& c) const;
  // The origin of a ray leaving `sp` along `direction`, off the surface.
  Vec3 spawn_origin(const SurfacePoint& sp, const Vec3& direction, const Ray& parent) const;

  const Scene& scene_;
  int max_level_;
  double adc_bailout_;
  Color ambient_light_;
  SampleColor background_;
  InteriorStack camera_interiors_;
};

}  // namespace lucent
