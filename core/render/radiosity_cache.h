// POV-Ray 3.7's radiosity irradiance cache, re-derived from its behaviour
// and documentation (Ward, Rubinstein and Clear's irradiance caching as
// POV-Ray's radiosity.cpp applies it): samples of the ambient estimate
// (point, normal, irradiance, harmonic mean distance to what the gather rays
// hit, the nearest hit and its direction, quality) filed in an octree by
// their radius of influence, and the weighted reuse of the samples near a
// point. The whole rule set is in radiosity_cache.cpp; the gathering in
// whitted_radiosity.cpp; the pretrace passes in radiosity_pretrace.cpp.
//
// Determinism: POV-Ray lets every thread add samples to one shared tree while
// others read it, so its image depends on the thread timing. Here the shared
// cache (RadiosityCache) is only read while a pass runs: each render block
// (RadiosityTile) files the samples it takes in its own small tree, which its
// later queries see together with the shared one, and after the pass the
// blocks' samples are added to the shared cache in block order. So every
// block's pixels depend only on the block, the pass and the passes before,
// never on the thread count or the order the blocks ran in.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/desc/scene_desc.h"
#include "core/math/types.h"

namespace lucent {

// POV-Ray's settings at one radiosity bounce depth (its
// RadiosityRecursionSettings): rays per sample max(5, count / 2^depth), the
// reuse count nearest_count (then min(2, nearest_count), then 1), the error
// bound, minimum_reuse and maximum_reuse doubled per depth, the octree
// overfill factor (1 at depth 0, 8 below: deeper lookups trade misses for
// speed), the trace level int(1.5 (depth + 1)) and weight
// (brightness / 2)^(depth + 1) of the gather rays.
struct RadiosityDepthSettings {
  int rays = 0;
  int reuse_count = 0;
  double error_bound_factor = 1.0;
  double min_reuse = 0.0, max_reuse = 0.0;
  double overfill = 1.0;
  int trace_level = 0;
  double weight = 0.0;
  double address_factor = 0.0;  // error_bound * error_bound_factor / overfill
};
std::vector<RadiosityDepthSettings> radiosity_depth_settings(const RadiositySettings& rs);

// The sample directions: POV-Ray 3.7's pool of `directionPoolSize` (count's
// second value, default 1600) cosine-weighted directions around +Y, from the
// 2-D Halton sequence in bases 2 (the squared radius) and 3 (the angle),
// Halton index i + 1 for entry i; a gather takes the pool's entries in turn.
class RadiosityDirections {
 public:
  explicit RadiosityDirections(int pool);
  size_t size() const { return dirs_.size(); }
  const Vec3& operator[](size_t i) const { return dirs_[i % dirs_.size()]; }

 private:
  std::vector<Vec3> dirs_;
};

struct RadiositySample {
  Vec3 point;
  Vec3 normal;      // the normal the sample was gathered around
  Vec3 to_nearest;  // unit direction of the nearest thing a gather ray hit
  Color irradiance;
  double harmonic_mean = 0.0;  // clamped to [minimum_reuse, maximum_reuse] x distance to the eye
  double nearest = 0.0;        // distance of the nearest hit
  double quality = 1.0;        // 1, or less where the gather rays met under-sampled points
  int depth = 0;               // radiosity bounce depth
};

// An octree of samples after POV-Ray's: cells of power-of-two size, a sample
// filed in the smallest cell whose region (the cell grown by half its size on
// every side) holds the cube of its address radius; a query visits the
// cells whose region holds the point, children first, each cell's samples in
// the order they were filed. Not thread-safe for insertion; reads are.
class RadiosityOctree {
 public:
  explicit RadiosityOctree(const Vec3& origin = Vec3(0.0)) : origin_(origin) {}
  void insert(const RadiositySample& s, double address_radius);
  // Calls f(sample, squared distance) for every sample whose cell region
  // holds p and that lies closer to p than harmonic_mean x `bound`.
  template <class F>
  void visit(const Vec3& p, double bound, F&& f) const {
    if (nodes_.empty()) return;
    const Vec3 u = (p - origin_) + Vec3(kBias);
    visit_node(0, u, p, bound, f);
  }
  size_t size() const { return samples_.size(); }
  size_t nodes() const { return nodes_.size(); }
  bool empty() const { return samples_.empty(); }

 private:
  // Positions are taken relative to `origin` plus 2^24, so cell indices stay
  // non-negative: the root cell [0, 2^25) is centred on the origin.
  static constexpr double kBias = 16777216.0;
  static constexpr int kRootLevel = 25;
  static constexpr int kMinLevel = -36;  // cells below 2^-36 are not made
  // What the distance test reads, kept together per cell.
  struct Entry {
    Vec3 point;
    double harmonic_mean;
    uint32_t index;
  };
  struct Node {
    int64_t x = 0, y = 0, z = 0;
    int level = kRootLevel;
    Vec3 centre{kBias};  // of the cell, in biased coordinates
    double size = 0.0;   // the cell's side; its region reaches `size` from the centre
    int32_t kids[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
    std::vector<Entry> entries;
  };
  static void place(Node& n);              // centre and size from x, y, z and level
  int32_t find_or_make(const Node& cell);  // the node of `cell`, made if need be
  static bool in_region(const Node& n, const Vec3& u) {
    return std::fabs(u.x - n.centre.x) < n.size && std::fabs(u.y - n.centre.y) < n.size &&
           std::fabs(u.z - n.centre.z) < n.size;
  }
  template <class F>
  void visit_node(int32_t index, const Vec3& u, const Vec3& p, double bound, F& f) const {
    const Node& n = nodes_[size_t(index)];
    for (int32_t k : n.kids)
      if (k >= 0 && in_region(nodes_[size_t(k)], u)) visit_node(k, u, p, bound, f);
    for (const Entry& e : n.entries) {
      const Vec3 d = p - e.point;
      const double square = d.x * d.x + d.y * d.y + d.z * d.z;
      const double quick = e.harmonic_mean * bound;
      if (square < quick * quick) f(samples_[e.index], square);
    }
  }

  Vec3 origin_;
  std::vector<Node> nodes_;
  std::vector<RadiositySample> samples_;
};

// The result of a cache query: the weighted mean irradiance and the total
// weight (POV-Ray's "reuse"; 0 when nothing near is usable).
struct RadiosityLookup {
  Color weighted{0.0};
  double weight = 0.0;
};

// POV-Ray's test and weight of one cached sample for a query at p with
// normal n and error bound `bound` (its AverageNearBlock): the radius of
// influence is the harmonic mean distance, pulled toward the nearest-hit
// distance in that hit's direction; the error is distance / radius +
// 2 sqrt(1 - n . n_sample), which must stay below the bound; samples well
// in front of p are dropped (those just in front fade out); the weight is
// 1 - error / bound, or its smooth (pseudo-sigmoid) form for first-level
// queries of the final render, times the sample's quality.
// `square` is the squared distance from p to the sample, known below
// (harmonic_mean x bound)^2 (the octree's quick test).
void radiosity_accumulate(const RadiositySample& s, double square, const Vec3& p, const Vec3& n,
                          double bound, bool smooth, RadiosityLookup& acc);

// The shared cache: one octree per bounce depth, the settings and the
// direction pool. Filled between passes (add_tile), read during them.
class RadiosityCache {
 public:
  RadiosityCache(const RadiositySettings& rs, const Vec3& eye);
  const RadiositySettings& settings() const { return rs_; }
  const RadiosityDepthSettings& depth(int d) const { return depths_[size_t(d)]; }
  int depths() const { return int(depths_.size()); }
  const RadiosityDirections& directions() const { return directions_; }
  const Vec3& eye() const { return eye_; }
  const RadiosityOctree& tree(int d) const { return trees_[size_t(d)]; }
  // Files a sample (not thread-safe).
  void add(const RadiositySample& s);
  size_t size() const;

 private:
  RadiositySettings rs_;
  Vec3 eye_;
  std::vector<RadiosityDepthSettings> depths_;
  RadiosityDirections directions_;
  std::vector<RadiosityOctree> trees_;
};

// What one render block carries through one pass: the samples it took (in
// its own trees, which its queries read together with the shared cache's),
// the cursor of each depth's direction sequence, POV-Ray's ray "ticket"
// quality, and the first-level query statistics the adaptive pretrace reads.
class RadiosityTile {
 public:
  // `pass` 1.. for pretrace passes, 0 for the final render; `serial` the
  // block's index (it picks where the direction sequences start).
  RadiosityTile(const RadiosityCache& cache, int pass, int serial);
  const RadiosityCache& cache() const { return cache_; }
  bool final() const { return pass_ == 0; }
  bool pretrace() const { return pass_ != 0; }
  // The query: shared samples first, then this block's.
  RadiosityLookup find(const Vec3& p, const Vec3& n, double bound, int depth) const;
  void add(const RadiositySample& s);
  const std::vector<RadiositySample>& taken() const { return taken_; }
  // The next direction index of depth d's sequence.
  size_t next_direction(int d) { return cursor_[size_t(d)]++; }

  double quality = 1.0;  // POV-Ray's ticket.radiosityQuality
  // First-level queries and 4 x their reuse weight (adaptive pretrace).
  long top_queries = 0;
  double top_reuse = 0.0;
  // Samples gathered and reused (statistics).
  uint64_t gathered = 0, reused = 0;

 private:
  const RadiosityCache& cache_;
  int pass_;
  std::vector<RadiosityOctree> trees_;
  std::vector<RadiositySample> taken_;
  std::vector<size_t> cursor_;
};

}  // namespace lucent
