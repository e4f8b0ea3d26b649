// The atmosphere for the Whitted integrator, after POV-Ray 3.7's
// ComputeSky, ComputeFog, ComputeConstantFogColour and ComputeGroundFogColour
// (facts re-derived, not copied):
// - sky: a missed ray's direction, through the inverse of the sky_sphere's
//   transform, evaluates each pigment from the last to the first; each adds
//   rgb * opacity * emission * (what the pigments before let through), and
//   lets rgb*filter + transmit through. The background colour is one more,
//   opaque layer under them all. The result has no transmit.
//   Scenes before #version 3.7 use 3.6's rule instead (see sky()).
// - fog, over a segment of length `depth` (2e10 for a missed ray, as POV-Ray's
//   BOUND_HUGE): constant fog lets exp(-depth/distance) through; ground fog
//   integrates the density 1/(1+y^2) (1 below y = 0), y = (p.up - offset)/alt,
//   between the segment's ends. Turbulence shortens the segment by
//   exp(-depth/distance) * min(1, turbulence * turb_depth), the turbulence
//   taken at the midpoint scaled by the turbulence vector. The transmittance
//   is at least the fog colour's transmit; filter tints what comes through;
//   each fog adds (1 - att) * its colour. Fog applies only to rays in hollow
//   interiors (or none).
#include <algorithm>
#include <cmath>

#include "core/materials/noise.h"
#include "core/render/whitted.h"

namespace lucent {

namespace {

constexpr double kEpsilon = 1e-10;
constexpr double kBoundHuge = 2.0e10;

// The fraction of light the fog lets through over [origin, origin + depth*dir].
double fog_attenuation(const FogDesc& fog, const Ray& ray, double depth, int noise_generator) {
  double width = depth;
  double density = 1.0;
  Vec3 p1 = ray.origin;
  Vec3 p2 = p1 + ray.direction * width;
  if (fog.type == 2) {
    double start = (glm::dot(p1, fog.up) - fog.offset) / fog.alt;
    double end = (glm::dot(p2, fog.up) - fog.offset) / fog.alt;
    if (start <= 0.0) {
      density = end <= 0.0 ? 1.0 : (std::atan(end) - start) / (end - start);
    } else if (end <= 0.0) {
      density = (std::atan(start) - end) / (start - end);
    } else {
      double delta = start - end;
      density = std::fabs(delta) > kEpsilon ? (std::atan(start) - std::atan(end)) / delta
                                            : 1.0 / (start * start + 1.0);
    }
  }
  if (fog.turbulent) {
    Vec3 mid = fog.type == 2 ? (p1 + p2) * 0.5 : ray.origin + ray.direction * (width / 2.0);
    mid *= fog.turbulence;
    OctaveParams o{fog.octaves, fog.omega, fog.lambda};
    double k = std::exp(-width / fog.distance);
    width *= 1.0 - k * std::min(1.0, turbulence(mid, o, noise_generator) * fog.turb_depth);
  }
  return std::exp(-width * density / fog.distance);
}

}  // namespace

bool WhittedIntegrator::hollow(const InteriorStack& interiors) const {
  for (int i = 0; i < interiors.size(); ++i)
    if (!scene_.objects()[size_t(interiors.at(i).object)].flags.hollow) return false;
  return true;
}

SampleColor WhittedIntegrator::sky(const Ray& ray) const {
  const SkySphere* sky = scene_.sky_sphere();
  if (sky && scene_.globals().language_version < 3.7 - 1e-9) {
    // Before 3.7: each layer is weighed by the summed filter and transmit of
    // the product of the layers above it (all five channels multiplied), and
    // the background shows through that product's filter colour.
    Vec3 p = sky->transform.inverse_point(glm::normalize(ray.direction));
    Color col(0.0), product(1.0);
    double filter = 1.0, transmit = 1.0, trans = 1.0;
    for (size_t i = sky->pigments.size(); i-- > 0;) {
      ColorFT c = sky->pigments[i].eval(p);
      col += c.rgb * (trans * (1.0 - c.filter - c.transmit));
      product *= c.rgb;
      filter *= c.filter;
      transmit *= c.transmit;
      trans = std::fabs(filter) + std::fabs(transmit);
    }
    col *= sky->emission;
    return SampleColor(col + Color(background_) * (product * filter + Color(transmit)), 0.0);
  }
  Color col(0.0);
  Color through(1.0);
  if (sky) {
    Vec3 p = sky->transform.inverse_point(glm::normalize(ray.direction));
    for (size_t i = sky->pigments.size(); i-- > 0;) {
      ColorFT c = sky->pigments[i].eval(p);
      double opacity = 1.0 - c.filter - c.transmit;
      col += c.rgb * opacity * through * sky->emission;
      through *= c.rgb * c.filter + Color(c.transmit);
    }
  }
  // The background, filter and transmit ignored (no alpha output).
  col += Color(background_) * through;
  return SampleColor(col, 0.0);
}

void WhittedIntegrator::apply_fog(const Ray& ray, double depth, SampleColor& colour) const {
  const std::vector<FogDesc>& fogs = scene_.fogs();
  if (fogs.empty()) return;
  if (!(depth < kBoundHuge)) depth = kBoundHuge;
  Color sum_att(1.0), sum_col(0.0);
  for (const FogDesc& fog : fogs) {
    if (!(std::fabs(fog.distance) > kEpsilon)) continue;
    double att = fog_attenuation(fog, ray, depth, scene_.globals().noise_generator);
    att = std::max(att, fog.color.transmit);
    sum_att *= att * (Color(1.0 - fog.color.filter) + fog.color.filter * fog.color.rgb);
    sum_col += (1.0 - att) * fog.color.rgb;
  }
  Color rgb = sum_col + sum_att * Color(colour);
  double grey = 0.297 * sum_att.r + 0.589 * sum_att.g + 0.114 * sum_att.b;
  colour = SampleColor(rgb, colour.w * grey);
}

}  // namespace lucent
