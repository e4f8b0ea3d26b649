// WhittedIntegrator: recursive ray tracing with POV-Ray 3.7's lighting model
// (ambient, emission, diffuse with brilliance, phong, specular, metallic;
// reflection with falloff/fresnel/exponent/metallic; refraction with the
// interior stack, total internal reflection and fade absorption; shadow rays
// filtered through transparent objects), and POV-Ray's ray-weight bookkeeping
// for adc_bailout and max_trace_level. It sees only the Scene's queries.
// Under global_settings { radiosity } the ambient term gives way to the
// diffuse reflection of irradiance gathered by rays traced with this same
// tracer (whitted_radiosity.cpp): from POV-Ray's irradiance cache when the
// camera ray carries a RadiosityTile (radiosity_cache.h), else gathered
// afresh at every point (the reference mode).
#pragma once

#include "core/render/interior_stack.h"
#include "core/render/radiosity_cache.h"
#include "core/render/ray_counters.h"
#include "core/sampling/pixel_sampler.h"
#include "core/scene/scene.h"

namespace lucent {

// Radiosity gather rays per shading point: `first` at the first radiosity
// level, `deeper` at the levels below it (<= 0: the defaults).
struct RadiositySamples {
  int first = 0;
  int deeper = 0;
};

class WhittedIntegrator {
 public:
  static constexpr int kDefaultRadiositySamples = 256;
  static constexpr int kDefaultDeeperRadiositySamples = 1;

  // max_depth <= 0 uses the scene's max_trace_level.
  WhittedIntegrator(const Scene& scene, int max_depth, RadiositySamples radiosity = {});

  // Radiance (linear rgb) and transmit (see-through to the background) along
  // a camera ray, which sees surfaces only up to `tmax` (camera clipping).
  // Whitted's camera stays a pinhole: the renderer gives it no lens samples.
  // Radiosity comes from `tile`'s cache when given (the block's state in a
  // pretrace pass or the final render), else from the reference gather.
  SampleColor trace_camera(const Ray& ray, RayCounters& counters, double tmax = kInfinity,
                           RadiosityTile* tile = nullptr) const;

 private:
  struct Path {
    double weight;
    int level;  // rays traced so far on this path (POV-Ray's trace level)
    InteriorStack interiors;
    int max_level;       // POV-Ray's maxAllowedTraceLevel
    double adc_bailout;  // the scene's, or radiosity's below a gather
    int rad_depth;       // radiosity gathers above this ray (0: not a gather ray)
    uint64_t seed;       // decorrelates the gather patterns of pixels and bounces
    RadiosityTile* tile;  // the irradiance cache's block state (null: reference gather)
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

  // `hit_distance`, when given, receives the distance to the first hit
  // (infinity when the ray hits nothing or is not traced).
  SampleColor trace(const Ray& ray, RayKind kind, const Path& path, bool continued,
                    RayCounters& c, double tmax = kInfinity, double* hit_distance = nullptr) const;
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
  // `highlights` false (below a radiosity gather): no phong or specular, and
  // area lights act as point lights, as POV-Ray's radiosity tracer does.
  Color direct_light(const SurfacePoint& sp, const TextureLayer& layer, const Vec3& n,
                     const Ray& ray, const ColorFT& pigment, double opacity,
                     const InteriorStack& interiors, bool highlights, RayCounters& c) const;
  // Diffuse, phong and specular from one light direction with colour `cl`.
  Color light_terms(const TextureLayer& layer, const Vec3& n, const Ray& ray,
                    const ColorFT& pigment, double opacity, const Light& light,
                    const Vec3& to_light, const Color& cl, bool backside,
                    bool highlights) const;
  // Radiosity (whitted_radiosity.cpp): POV-Ray's ambient estimate at the hit,
  // gathered around `raw` (or the layer normal `n` with radiosity `normal on`):
  // the mean radiance of cosine-distributed rays, desaturated by
  // gray_threshold and scaled by brightness.
  Color gather_radiosity(const Hit& h, const Vec3& raw, const Vec3& n, uint64_t stream,
                         RayCounters& c) const;
  // POV-Ray's ComputeAmbient with the irradiance cache of h.path.tile: reuse
  // the cached samples near the point or gather a new one (cached_gather,
  // POV-Ray's GatherLight) and file it. `weight` is the ray's weight times
  // the most the layer can show of the result (it widens the error bound
  // where the result hardly matters).
  Color cached_radiosity(const Hit& h, const Vec3& raw, const Vec3& n, double weight,
                         RayCounters& c) const;
  // Returns the new sample's quality; `out` receives its irradiance.
  double cached_gather(const Hit& h, const Vec3& raw, const Vec3& n, Color& out,
                       RayCounters& c) const;
  // The ambient estimate from whichever mode the path is in.
  Color radiosity_ambient(const Hit& h, const Vec3& raw, const Vec3& n, double weight,
                          uint64_t stream, RayCounters& c) const {
    return h.path.tile ? cached_radiosity(h, raw, n, weight, c)
                       : gather_radiosity(h, raw, n, stream, c);
  }
  // The seed of a camera ray's gathers: a hash of the ray, so each camera
  // sample has its own pattern and renders repeat for any thread count.
  static uint64_t camera_ray_seed(const Ray& ray);
  Color shadow_filter(const Vec3& origin, const LightSample& ls, const InteriorStack& interiors,
                      RayCounters& c) const;
  // Area lights (whitted_area.cpp): the shadowed colour averaged over the
  // grid, and area_illumination's per-grid-point lighting.
  Color area_shadow(const SurfacePoint& sp, const Ray& ray, const Light& light, const Color& color,
                    const InteriorStack& interiors, RayCounters& c) const;
  Color full_area_light(const SurfacePoint& sp, const TextureLayer& layer, const Vec3& n,
                        const Ray& ray, const ColorFT& pigment, double opacity,
                        const Light& light, const Color& cl, bool double_illuminate,
                        bool highlights) const;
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
  bool use_ambient_;  // finish ambient counts (not under 3.7 radiosity)
  RadiositySettings radiosity_;
  RadiositySamples rad_samples_;
  SampleColor background_;
  InteriorStack camera_interiors_;
};

}  // namespace lucent
