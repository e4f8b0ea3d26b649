// POV-Ray 3.7 radiosity by Monte Carlo gathering, in place of POV-Ray's
// irradiance cache (facts from POV-Ray's radiosity.cpp and trace.cpp,
// re-derived): the ambient estimate at a point is the mean radiance of rays
// sent in a cosine distribution around the surface normal, each traced by
// the Whitted tracer as a radiosity ray: its trace level restarts at
// int(1.5 * (depth + 1)) with the level limit raised to at least one more,
// its weight is (brightness / 2)^(depth + 1) (at least radiosity's
// adc_bailout), adc_bailout becomes radiosity's, the points it reaches show
// no highlights, and they gather again while depth < recursion_limit. A
// sample brighter than max_sample (when positive) is scaled down to it. The
// mean is desaturated by gray_threshold and scaled by brightness; the caller
// multiplies it by pigment, opacity and diffuse, and drops finish ambient.
// Samples: a Hammersley set, rotated per camera sample by a hash of its ray
// (Cranley-Patterson), so renders repeat and neighbouring pixels decorrelate.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/render/whitted.h"
#include "core/render/whitted_util.h"

using namespace lucent::whitted_detail;

namespace lucent {

namespace {

double radical_inverse2(uint32_t i) {
  i = (i << 16) | (i >> 16);
  i = ((i & 0x00ff00ffu) << 8) | ((i & 0xff00ff00u) >> 8);
  i = ((i & 0x0f0f0f0fu) << 4) | ((i & 0xf0f0f0f0u) >> 4);
  i = ((i & 0x33333333u) << 2) | ((i & 0xccccccccu) >> 2);
  i = ((i & 0x55555555u) << 1) | ((i & 0xaaaaaaaau) >> 1);
  return double(i) * 0x1.0p-32;
}

// An orthonormal frame (t, b) around the unit vector n (Duff et al. 2017).
void frame_around(const Vec3& n, Vec3& t, Vec3& b) {
  double sign = std::copysign(1.0, n.z);
  double a = -1.0 / (sign + n.z);
  double k = n.x * n.y * a;
  t = Vec3(1.0 + sign * n.x * n.x * a, sign * k, -sign * n.x);
  b = Vec3(k, sign + n.y * n.y * a, -n.y);
}

uint64_t double_bits(double v) {
  uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

}  // namespace

uint64_t WhittedIntegrator::camera_ray_seed(const Ray& ray) {
  uint64_t s = 0x6a09e667f3bcc909ull;
  for (int i = 0; i < 3; ++i) {
    s = mix_seed(s, double_bits(ray.origin[i]));
    s = mix_seed(s, double_bits(ray.direction[i]));
  }
  return s;
}

Color WhittedIntegrator::gather_radiosity(const Hit& h, const Vec3& raw, const Vec3& n,
                                          uint64_t stream, RayCounters& c) const {
  const Path& path = h.path;
  const RadiositySettings& rs = radiosity_;
  const int depth = path.rad_depth;
  const int count = depth == 0 ? rad_samples_.first : rad_samples_.deeper;
  Vec3 axis = rs.normal ? n : raw;
  Vec3 t, b;
  frame_around(axis, t, b);

  Path child = path;
  child.rad_depth = depth + 1;
  child.level = int(1.5 * double(depth + 1));
  child.max_level = std::max(path.max_level, child.level + 1);
  child.adc_bailout = rs.adc_bailout;
  child.weight = std::max(rs.adc_bailout + kEpsilon, std::pow(0.5 * rs.brightness, depth + 1));

  const uint64_t base = mix_seed(mix_seed(path.seed, uint64_t(path.level) * 4 + stream), depth);
  const uint64_t rot = mix_bits(base);
  const double rot_u = unit_double(rot), rot_v = unit_double(mix_bits(rot));
  Color sum(0.0);
  for (int i = 0; i < count; ++i) {
    double u = (double(i) + 0.5) / double(count) + rot_u;
    double v = radical_inverse2(uint32_t(i)) + rot_v;
    u -= std::floor(u);
    v -= std::floor(v);
    // Cosine-distributed around the axis: radius sqrt(u) on the unit disc.
    double r = std::sqrt(u), phi = 2.0 * kPi * v;
    Vec3 dir = r * std::cos(phi) * t + r * std::sin(phi) * b + std::sqrt(std::max(0.0, 1.0 - u)) * axis;
    // With `normal on` a direction may dip below the true surface: mirror it up.
    double below = glm::dot(dir, raw);
    if (below < 0.0) dir -= 2.0 * below * raw;
    dir = glm::normalize(dir);
    child.seed = mix_seed(base, uint64_t(i) + 1);
    ++c.radiosity;
    Color col = Color(trace({spawn_origin(h.sp, dir, h.ray), dir}, RayKind::Radiosity, child, false, c));
    if (rs.max_sample > 0.0) {
      double m = max_component(col);
      if (m > rs.max_sample) col *= rs.max_sample / m;
    }
    sum += col;
  }
  Color amb = count > 0 ? sum / double(count) : Color(0.0);
  amb = amb * (1.0 - rs.gray_threshold) + Color(rs.gray_threshold * greyscale(amb));
  return amb * rs.brightness;
}

}  // namespace lucent
