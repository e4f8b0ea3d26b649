// POV-Ray 3.7 radiosity (facts from POV-Ray's radiosity.cpp and trace.cpp,
// re-derived), in two modes.
//
// The irradiance cache (cached_radiosity, cached_gather; the cache itself in
// radiosity_cache.cpp): a point's ambient estimate is the weighted mean of
// the cached samples near it, at its bounce depth, within the error bound
// (error_bound, times low_error_factor in the pretrace, widened by
// 0.25 - weight for points whose result hardly shows, doubled per depth).
// Where their total weight times 4 falls short of the depth's reuse count
// (nearest_count, then 2, then 1) a new sample is gathered (in the final
// render only where nothing at all is near, unless always_sample is on) and
// blended in: the next `count / 2^depth` (at least 5) directions of the
// pool, turned from +Y onto the normal (the raw one, or the layer's with
// `normal on`, skipping directions below the raw surface), each traced as a
// radiosity ray; the sample keeps the harmonic mean of the hit distances
// (clamped to minimum_reuse .. maximum_reuse times the distance to the eye)
// as its radius, the nearest hit and its direction, and its quality: rays
// whose own points reused too little (POV-Ray's ticket quality) count less.
//
// The reference gather (gather_radiosity, --radiosity-reference): the
// ambient estimate at a point is the mean radiance of rays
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

Color WhittedIntegrator::cached_radiosity(const Hit& h, const Vec3& raw, const Vec3& n,
                                          double weight, RayCounters& c) const {
  RadiosityTile& tile = *h.path.tile;
  const RadiosityCache& cache = tile.cache();
  const RadiositySettings& rs = cache.settings();
  const int depth = h.path.rad_depth;
  const RadiosityDepthSettings& ds = cache.depth(depth);
  const Vec3 effective = rs.normal ? n : raw;
  double bound = rs.error_bound * (tile.final() ? 1.0 : rs.low_error_factor);
  if (weight < 0.25) bound += 0.25 - weight;
  RadiosityLookup near = tile.find(h.sp.point, effective, bound * ds.error_bound_factor, depth);
  double reuse = near.weight;
  Color amb = reuse > 0.0 ? near.weighted / reuse : Color(0.0);
  if (depth == 0) {
    ++tile.top_queries;
    tile.top_reuse += 4.0 * reuse;
  }
  if (reuse * 4.0 >= double(ds.reuse_count) || (tile.final() && !rs.always_sample && reuse > 0.0)) {
    ++tile.reused;
  } else {
    Color fresh;
    double quality = cached_gather(h, raw, effective, fresh, c);
    amb = reuse > 0.0 ? (amb * reuse + fresh * quality) / (reuse + quality) : fresh;
    reuse += quality;
    ++tile.gathered;
  }
  tile.quality = std::min(4.0 * reuse / double(ds.reuse_count), tile.quality);
  amb = amb * (1.0 - rs.gray_threshold) + Color(rs.gray_threshold * greyscale(amb));
  return amb * rs.brightness;
}

double WhittedIntegrator::cached_gather(const Hit& h, const Vec3& raw, const Vec3& n, Color& out,
                                        RayCounters& c) const {
  const Path& path = h.path;
  RadiosityTile& tile = *path.tile;
  const RadiosityCache& cache = tile.cache();
  const RadiositySettings& rs = cache.settings();
  const int depth = path.rad_depth;
  const RadiosityDepthSettings& ds = cache.depth(depth);
  const RadiosityDirections& pool = cache.directions();
  const Vec3& p = h.sp.point;
  const double to_eye = glm::length(cache.eye() - p);
  const double min_dist = to_eye * ds.min_reuse;
  const double max_dist = to_eye * ds.max_reuse;
  const size_t count = std::min(size_t(ds.rays), pool.size());

  Path child = path;
  child.rad_depth = depth + 1;
  child.level = ds.trace_level;
  child.max_level = std::max(path.max_level, child.level + 1);
  child.adc_bailout = rs.adc_bailout;
  child.weight = std::max(rs.adc_bailout + kEpsilon, ds.weight);
  const double saved_quality = tile.quality;

  // The pool's +Y turned onto the normal: x to normal x (z, or y near z), z to x x normal.
  bool raw_mode =
      std::fabs(raw.x - n.x) + std::fabs(raw.y - n.y) + std::fabs(raw.z - n.z) < kEpsilon;
  Vec3 fx, fy, fz;
  size_t remaining = 0;
  auto start = [&](bool use_raw) {
    raw_mode = use_raw;
    fy = use_raw ? raw : n;
    Vec3 off = std::fabs(fy.z) > 0.9 ? Vec3(0.0, 1.0, 0.0) : Vec3(0.0, 0.0, 1.0);
    fx = glm::normalize(glm::cross(fy, off));
    fz = glm::normalize(glm::cross(fx, fy));
    // With the perturbed normal a few tries may fall below the raw surface;
    // after 5 per ray the raw normal takes over.
    remaining = use_raw ? pool.size() : std::min(count * 5, pool.size());
  };
  auto next = [&](Vec3& dir) {
    while (remaining > 0) {
      --remaining;
      const Vec3& v = pool[tile.next_direction(depth)];
      if (fy.y > 1.0 - 0.001) dir = v;
      else if (fy.y < -1.0 + 0.001) dir = -v;
      else dir = fx * v.x + fy * v.y + fz * v.z;
      if (raw_mode || glm::dot(dir, raw) > 0.0) return true;
    }
    return false;
  };
  start(raw_mode);

  Color sum(0.0);
  double quality_sum = 0.0, inverse_sum = 0.0, nearest = kInfinity;
  Vec3 nearest_dir(0.0);
  unsigned ok = 0, ok_raw = 0;
  for (size_t i = 0; i < count; ++i) {
    Vec3 dir;
    bool got = next(dir);
    if (!got && !raw_mode) {
      start(true);
      got = next(dir);
    }
    if (!got) break;
    ++ok;
    if (raw_mode) ++ok_raw;
    dir = glm::normalize(dir);
    tile.quality = 1.0;
    ++c.radiosity;
    double dist = kInfinity;
    Color col = Color(trace({spawn_origin(h.sp, dir, h.ray), dir}, RayKind::Radiosity, child, false,
                            c, kInfinity, &dist));
    const double quality = tile.quality;
    if (rs.max_sample > 0.0) {
      double m = max_component(col);
      if (m > rs.max_sample) col *= rs.max_sample / m;
    }
    quality_sum += quality;
    sum += col * quality;
    if (dist < nearest) {
      nearest = dist;
      nearest_dir = dir;
    }
    inverse_sum += 1.0 / dist;
  }
  out = quality_sum == 0.0 ? sum : sum / quality_sum;
  const double quality = ok ? quality_sum / double(ok) : 0.0;
  // A sample whose nearest hit is almost at the point (two surfaces meeting)
  // may carry precision trouble: it is used here but not kept.
  if (ok && nearest > max_dist * 0.0001) {
    RadiositySample s;
    s.point = p;
    s.normal = ok_raw > ok - ok_raw ? raw : n;
    s.to_nearest = nearest_dir;
    s.irradiance = out;
    s.harmonic_mean = std::min(std::max(double(ok) / inverse_sum, min_dist), max_dist);
    s.nearest = nearest;
    s.quality = quality;
    s.depth = depth;
    tile.add(s);
  }
  tile.quality = std::max(saved_quality, quality);
  return quality;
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
