// LightSampler: next-event estimation for the path tracer. It chooses one
// light in proportion to its power (physical lights, emissive triangles and
// the environment), samples a point or direction on it and gives the
// solid-angle pdf of that choice, and answers the same pdf for a direction a
// BSDF sample found by chance (for multiple importance sampling).
#pragma once

#include <vector>

#include "core/sampling/distribution.h"
#include "core/scene/scene.h"

namespace lucent {

struct LightSampleResult {
  Vec3 wi{0.0};           // unit, toward the light
  double distance = 0.0;  // to the light's surface (kInfinity: environment or directional)
  Color radiance{0.0};    // arriving radiance (delta lights: irradiance factor)
  double pdf = 0.0;       // solid angle, light choice included (delta: the choice probability)
  bool delta = false;
};

class LightSampler {
 public:
  explicit LightSampler(const Scene& scene);

  bool empty() const { return entries_.empty(); }
  bool sample(const Vec3& p, double u_choice, const Vec2& u, LightSampleResult& out) const;
  // pdf of reaching emitter `emitter` at distance `dist` along `wi` from the
  // previous vertex, where the emitter's normal makes cosine `cos_light`.
  double pdf_emitter(int emitter, double dist, double cos_light) const;
  double pdf_environment(const Vec3& wi) const;
  // Probability of choosing physical light `i` (its pdf() factor for MIS).
  double physical_prob(int i) const { return physical_prob_[size_t(i)]; }

 private:
  enum class Kind : uint8_t { Physical, Emitter, Environment };
  struct Entry {
    Kind kind;
    int index;
  };
  const Scene& scene_;
  std::vector<Entry> entries_;
  Distribution1D choice_;
  std::vector<double> prob_;          // per entry: probability of choosing it
  std::vector<double> emitter_prob_;  // per emitter: probability of choosing it
  std::vector<double> physical_prob_;
  double environment_prob_ = 0.0;
};

}  // namespace lucent
