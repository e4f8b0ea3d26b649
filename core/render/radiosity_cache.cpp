// The irradiance cache of radiosity_cache.h: per-depth settings, the
// direction pool, the octree and POV-Ray 3.7's reuse test and weights.
#include "core/render/radiosity_cache.h"

#include <algorithm>
#include <cmath>

namespace lucent {

namespace {

constexpr double kInFrontLimit = -0.05;    // samples further in front than this are dropped
constexpr double kNearEpsilon = 0.000001;  // below this distance a sample is "at" the point
constexpr double kWeightEpsilon = 0.001;   // weights below this are dropped

// The radical inverse of i in `base` (the Halton sequence's coordinate).
double halton(uint64_t i, unsigned base) {
  double h = 0.0, q = 1.0 / base;
  while (i > 0) {
    h += double(i % base) * q;
    i /= base;
    q /= base;
  }
  return h;
}

}  // namespace

std::vector<RadiosityDepthSettings> radiosity_depth_settings(const RadiositySettings& rs) {
  std::vector<RadiosityDepthSettings> out(size_t(std::max(1, rs.recursion_limit)));
  for (size_t d = 0; d < out.size(); ++d) {
    RadiosityDepthSettings& s = out[d];
    const double scale = std::ldexp(1.0, int(d));  // 2^depth
    s.rays = std::max(5, int(double(rs.count) / scale));
    s.reuse_count = d == 0 ? rs.nearest_count : d == 1 ? std::min(2, rs.nearest_count) : 1;
    s.error_bound_factor = scale;
    s.min_reuse = rs.minimum_reuse * scale;
    s.max_reuse = rs.maximum_reuse * scale;
    s.overfill = d == 0 ? 1.0 : 8.0;
    s.trace_level = int(1.5 * double(d + 1));
    s.weight = std::pow(0.5 * rs.brightness, double(d + 1));
    s.address_factor = rs.error_bound * s.error_bound_factor / s.overfill;
  }
  return out;
}

RadiosityDirections::RadiosityDirections(int pool) {
  dirs_.resize(size_t(std::max(1, pool)));
  for (size_t i = 0; i < dirs_.size(); ++i) {
    double r = std::sqrt(halton(i + 1, 2));
    double theta = 2.0 * kPi * halton(i + 1, 3);
    double x = r * std::cos(theta), z = r * std::sin(theta);
    dirs_[i] = Vec3(x, std::sqrt(std::max(0.0, 1.0 - x * x - z * z)), z);
  }
}

void RadiosityOctree::place(Node& n) {
  n.size = std::ldexp(1.0, n.level);
  n.centre = Vec3((double(n.x) + 0.5) * n.size, (double(n.y) + 0.5) * n.size,
                  (double(n.z) + 0.5) * n.size);
}

namespace {
// Whether cell (a_level, a) is cell (b_level, b) or holds it.
bool holds(int a_level, int64_t ax, int64_t ay, int64_t az, int b_level, int64_t bx, int64_t by,
           int64_t bz) {
  if (a_level < b_level) return false;
  const int shift = a_level - b_level;
  return (bx >> shift) == ax && (by >> shift) == ay && (bz >> shift) == az;
}
}  // namespace

int32_t RadiosityOctree::find_or_make(const Node& cell) {
  // The tree keeps only cells that hold samples or branch; a kid may lie
  // several levels below its parent. Regions nest (a cell's region lies
  // inside its parent's), so visiting the kept cells whose region holds a
  // point visits what the full tree would, in the same order.
  auto make = [&](const Node& c) {
    Node n;
    n.x = c.x;
    n.y = c.y;
    n.z = c.z;
    n.level = c.level;
    place(n);
    nodes_.push_back(std::move(n));
    return int32_t(nodes_.size() - 1);
  };
  auto slot_of = [](const Node& parent, int level, int64_t x, int64_t y, int64_t z) {
    const int shift = parent.level - 1 - level;
    return int((((x >> shift) & 1) << 2) | (((y >> shift) & 1) << 1) | ((z >> shift) & 1));
  };
  int32_t at = 0;
  for (;;) {
    const Node& n = nodes_[size_t(at)];
    if (n.level == cell.level) return at;  // n is the cell
    const int slot = slot_of(n, cell.level, cell.x, cell.y, cell.z);
    const int32_t kid = n.kids[slot];
    if (kid < 0) {
      const int32_t made = make(cell);
      nodes_[size_t(at)].kids[slot] = made;
      return made;
    }
    const Node k = nodes_[size_t(kid)];
    if (holds(k.level, k.x, k.y, k.z, cell.level, cell.x, cell.y, cell.z)) {
      at = kid;
      continue;
    }
    // The kid and the cell part below n: their smallest common cell.
    Node common;
    common.level = std::max(k.level, cell.level);
    common.x = cell.x >> (common.level - cell.level);
    common.y = cell.y >> (common.level - cell.level);
    common.z = cell.z >> (common.level - cell.level);
    while (!holds(common.level, common.x, common.y, common.z, k.level, k.x, k.y, k.z)) {
      common.x >>= 1;
      common.y >>= 1;
      common.z >>= 1;
      ++common.level;
    }
    const int32_t mid = make(common);
    nodes_[size_t(at)].kids[slot] = mid;
    nodes_[size_t(mid)].kids[slot_of(nodes_[size_t(mid)], k.level, k.x, k.y, k.z)] = kid;
    if (common.level == cell.level) return mid;  // the cell holds the kid
    const int32_t made = make(cell);
    nodes_[size_t(mid)].kids[slot_of(nodes_[size_t(mid)], cell.level, cell.x, cell.y, cell.z)] =
        made;
    return made;
  }
}

void RadiosityOctree::insert(const RadiositySample& sample, double radius) {
  const uint32_t index = uint32_t(samples_.size());
  samples_.push_back(sample);
  if (nodes_.empty()) {  // the root: level kRootLevel, cell 0
    nodes_.emplace_back();
    place(nodes_.back());
  }
  const Vec3 u = (sample.point - origin_) + Vec3(kBias);

  // The cell: the largest power of two not above the box's width 2r, then
  // up until the cell's region holds both corners of the box.
  int level = 0;
  const double width = 2.0 * radius;
  if (width > 0.0 && std::isfinite(width)) {
    int e = 0;
    std::frexp(width, &e);
    level = e - 1;
  }
  level = std::clamp(level, kMinLevel, kRootLevel);
  Node cell;
  bool placed = false;
  if (is_finite(u) && level < kRootLevel) {
    const double s = std::ldexp(1.0, level);
    const double limit = std::ldexp(1.0, kRootLevel - level);  // cells per axis at this level
    double fx = std::floor(u.x / s), fy = std::floor(u.y / s), fz = std::floor(u.z / s);
    if (fx >= 0.0 && fy >= 0.0 && fz >= 0.0 && fx < limit && fy < limit && fz < limit) {
      cell.x = int64_t(fx);
      cell.y = int64_t(fy);
      cell.z = int64_t(fz);
      cell.level = level;
      place(cell);
      const Vec3 lo = u - Vec3(radius), hi = u + Vec3(radius);
      while (cell.level < kRootLevel && !(in_region(cell, lo) && in_region(cell, hi))) {
        cell.x >>= 1;
        cell.y >>= 1;
        cell.z >>= 1;
        ++cell.level;
        place(cell);
      }
      placed = cell.level < kRootLevel;
    }
  }
  int32_t at = 0;
  if (placed) at = find_or_make(cell);
  nodes_[size_t(at)].entries.push_back({sample.point, sample.harmonic_mean, index});
}

void radiosity_accumulate(const RadiositySample& s, double square, const Vec3& p, const Vec3& n,
                          double bound, bool smooth, RadiosityLookup& acc) {
  const Vec3 delta = p - s.point;
  const double dist = std::sqrt(square);
  double ri = s.harmonic_mean;
  const bool apart = dist > kNearEpsilon;
  Vec3 unit(0.0);
  if (apart) {
    unit = delta / dist;
    // Toward the nearest surface the gather rays found, the radius shrinks to that distance.
    double toward = glm::dot(s.to_nearest, unit);
    if (toward > 0.0) ri = toward * s.nearest + (1.0 - toward) * ri;
  }
  if (!(dist < ri * bound)) return;
  const double error = dist / ri + 2.0 * std::sqrt(std::fabs(1.0 - glm::dot(n, s.normal)));
  if (!(error < bound)) return;
  double in_front = 1.0;
  if (apart) {
    Vec3 half = n + s.normal;
    double len = glm::length(half);
    if (!(len > 0.0)) return;  // opposite normals
    in_front = glm::dot(unit, half) / len;
  }
  if (!(in_front > kInFrontLimit)) return;
  double t = error / bound, w;
  if (smooth)
    w = t < 0.5 ? 1.0 - 2.0 * t * t : 2.0 * (1.0 - t) * (1.0 - t);
  else
    w = 1.0 - t;
  if (in_front <= 0.0) w *= 1.0 - in_front / kInFrontLimit;  // fade out over [-0.05, 0]
  if (!(w > kWeightEpsilon)) return;
  w *= s.quality;
  acc.weighted += s.irradiance * w;
  acc.weight += w;
}

RadiosityCache::RadiosityCache(const RadiositySettings& rs, const Vec3& eye)
    : rs_(rs),
      eye_(eye),
      depths_(radiosity_depth_settings(rs)),
      directions_(rs.direction_pool),
      trees_(depths_.size(), RadiosityOctree(eye)) {}

void RadiosityCache::add(const RadiositySample& s) {
  const RadiosityDepthSettings& ds = depths_[size_t(s.depth)];
  trees_[size_t(s.depth)].insert(s, s.harmonic_mean * ds.address_factor);
}

size_t RadiosityCache::size() const {
  size_t n = 0;
  for (const RadiosityOctree& t : trees_) n += t.size();
  return n;
}

RadiosityTile::RadiosityTile(const RadiosityCache& cache, int pass, int serial)
    : cache_(cache),
      pass_(pass),
      trees_(size_t(cache.depths()), RadiosityOctree(cache.eye())),
      cursor_(size_t(cache.depths())) {
  // Each block and pass starts its direction sequences somewhere else in
  // the pool (663 shares no divisor with 1600), so neighbouring blocks'
  // first samples do not all use the same directions.
  const size_t pool = cache.directions().size();
  for (size_t d = 0; d < cursor_.size(); ++d)
    cursor_[d] = (size_t(serial) * 663u + size_t(pass) * 331u + d * 97u) % pool;
}

RadiosityLookup RadiosityTile::find(const Vec3& p, const Vec3& n, double bound, int depth) const {
  RadiosityLookup acc;
  const bool smooth = final() && depth == 0;
  auto add = [&](const RadiositySample& s, double square) {
    radiosity_accumulate(s, square, p, n, bound, smooth, acc);
  };
  cache_.tree(depth).visit(p, bound, add);
  trees_[size_t(depth)].visit(p, bound, add);
  return acc;
}

void RadiosityTile::add(const RadiositySample& s) {
  const RadiosityDepthSettings& ds = cache_.depth(s.depth);
  trees_[size_t(s.depth)].insert(s, s.harmonic_mean * ds.address_factor);
  taken_.push_back(s);
}

}  // namespace lucent
