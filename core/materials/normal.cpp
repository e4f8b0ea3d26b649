// Normal perturbation after POV-Ray 3.7's Perturb_Normal; see normal.h.
//
// POV-Ray facts (normal.cpp, parstxtr.cpp, warps.cpp):
//  * bump_size defaults to 0.5 and accuracy to 0.02.
//  * bumps adds bump_size * DNoise(p); dents adds bump_size * noise(p)^3 *
//    DNoise(p); wrinkles adds bump_size * sum over ten octaves (scale 1, 2,
//    4, ...) of |DNoise(p * scale)| / scale, per component.
//  * ripples and waves add, per wave source c_i (of N), (p - c_i) * s_i /
//    (d_i N), d_i = |p - c_i| (1 when 0), with s_i = bump_size *
//    cycloidal(d_i frequency + phase) for ripples and bump_size *
//    cycloidal(d_i frequency f_i + phase) / f_i for waves.
//  * Any other pattern perturbs by its slope: with A = -5 bump_size * 0.02 /
//    accuracy, the normal gains A * v_k * P_k for the four unit vectors P_k
//    of a regular tetrahedron, v_k being the pattern value (through the
//    slope_map's Hermite cubic on <height, slope> entries when there is
//    one) at p + accuracy * P_k.
//  * With a normal_map the pattern value picks one entry or blends two: each
//    entry perturbs the normal (in this pattern's space) and the results are
//    mixed linearly, then brought back and normalised.
//  * The normal is normalised, taken into the pattern space, normalised,
//    perturbed, taken back and normalised; no_bump_scale skips the
//    normalisations (and is inherited by normal_map entries).
#include "core/materials/normal.h"

#include <algorithm>
#include <cmath>

#include "core/base/error.h"
#include "core/materials/pattern_table.h"

namespace lucent {

namespace {

const Vec3 kPyramid[4] = {{0.942809041, -0.333333333, 0.0},
                          {-0.471404521, -0.333333333, 0.816496581},
                          {-0.471404521, -0.333333333, -0.816496581},
                          {0.0, 1.0, 0.0}};

Vec3 normalised(const Vec3& v) {
  double l = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return l > 0.0 ? v / l : v;
}

double hermite(double t, const SlopeMapEntry& a, const SlopeMapEntry& b) {
  double tt = t * t, ttt = tt * t;
  double r = ttt * (a.slope + b.slope + 2.0 * (a.height - b.height));
  r -= tt * (2.0 * a.slope + b.slope + 3.0 * (a.height - b.height));
  return r + t * a.slope + a.height;
}

bool own_perturbation(PatternKind k) { return pattern_info(k).normal == PatternNormal::OwnPerturbation; }

NormalDesc inherit_no_bump_scale(const NormalDesc& child, bool parent) {
  NormalDesc d = child;
  d.no_bump_scale = d.no_bump_scale || parent;
  return d;
}

}  // namespace

Vec3 Normal::to_pattern(const Transform& transform, const Vec3& n, bool normalise) {
  Vec3 r = normalise ? normalised(n) : n;
  r = transform.inverse().normal(r);
  return normalise ? normalised(r) : r;
}

Vec3 Normal::from_pattern(const Transform& transform, const Vec3& n, bool normalise) {
  Vec3 r = normalise ? normalised(n) : n;
  r = transform.normal(r);
  return normalise ? normalised(r) : r;
}

Normal::Normal(const NormalDesc& desc)
    : kind_(desc.pattern),
      params_(desc.params),
      amount_(desc.amount),
      accuracy_(desc.accuracy),
      normalise_(!desc.no_bump_scale),
      transform_(desc.transform),
      slopes_(desc.slope_map) {
  if (kind_ == PatternKind::Solid) return;  // flat: perturb() leaves the normal as is
  pattern_ = std::make_unique<PatternEvaluator>(kind_, params_);
  if (kind_ == PatternKind::Ripples || kind_ == PatternKind::Waves)
    waves_ = std::make_unique<WaveSources>(std::max(1, params_.number_of_waves));
  for (const NormalMapEntry& e : desc.map) {
    if (!e.normal) throw Error(desc.loc, "normal map entry without a normal");
    values_.push_back(e.value);
    entries_.emplace_back(inherit_no_bump_scale(*e.normal, desc.no_bump_scale));
  }
  if (entries_.empty())
    for (const SlopeMapEntry& s : slopes_) values_.push_back(s.value);
  // Values need not increase: woods.inc has one map that steps back, and
  // POV-Ray's Search_Blend_Map (search_blend_map) takes the first entry at
  // or above the value, which stays well defined.
}

double Normal::slope_value(double v) const {
  if (slopes_.empty()) return v;
  size_t prev = 0, cur = 0;
  search_blend_map(values_, v, prev, cur);
  if (prev == cur) return slopes_[cur].height;
  double t = (v - values_[prev]) / (values_[cur] - values_[prev]);
  return hermite(t, slopes_[prev], slopes_[cur]);
}

Vec3 Normal::perturb_slope(const Vec3& tp, Vec3 n) const {
  double amount = amount_ * -5.0 * (0.02 / accuracy_);
  for (const Vec3& d : kPyramid) {
    double v = slope_value(pattern_->value(tp + accuracy_ * d));
    n += (v * amount) * d;
  }
  return n;
}

Vec3 Normal::perturb(const Vec3& p, const Vec3& n) const { return normalised(perturb_raw(p, n)); }

Vec3 Normal::perturb_raw(const Vec3& p, const Vec3& n) const {
  if (!pattern_) return n;
  const Vec3 local = transform_.is_identity() ? p : transform_.inverse_point(p);
  const Vec3 tp = pattern_->warp(local);
  Vec3 ln = to_pattern(transform_, n, normalise_);

  if (!entries_.empty()) {
    double v = pattern_->value(tp);
    size_t prev = 0, cur = 0;
    if (pattern_->is_block()) {
      prev = cur = std::min(entries_.size() - 1, size_t(std::max(0.0, v)));
    } else {
      search_blend_map(values_, v, prev, cur);
    }
    Vec3 lower = ln;
    ln = entries_[cur].perturb_raw(tp, ln);
    if (prev != cur) {
      lower = entries_[prev].perturb_raw(tp, lower);
      double f = (v - values_[prev]) / (values_[cur] - values_[prev]);
      ln = (1.0 - f) * lower + f * ln;
    }
    return normalised(from_pattern(transform_, ln, normalise_));
  }

  if (!own_perturbation(kind_)) return from_pattern(transform_, perturb_slope(tp, ln), normalise_);

  switch (kind_) {
    case PatternKind::Bumps:
      ln += amount_ * vector_noise(tp);
      break;
    case PatternKind::Dents: {
      double k = noise(tp, params_.noise_generator);
      ln += (k * k * k * amount_) * vector_noise(tp);
      break;
    }
    case PatternKind::Wrinkles: {
      Vec3 sum(0.0);
      double scale = 1.0;
      for (int i = 0; i < 10; ++i, scale *= 2.0) {
        Vec3 d = vector_noise(tp * scale);
        sum += Vec3(std::fabs(d.x / scale), std::fabs(d.y / scale), std::fabs(d.z / scale));
      }
      ln += amount_ * sum;
      break;
    }
    default: {  // ripples, waves
      const bool ripples = kind_ == PatternKind::Ripples;
      const size_t count = waves_->centres.size();
      for (size_t i = 0; i < count; ++i) {
        Vec3 d = tp - waves_->centres[i];
        double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
        if (len == 0.0) len = 1.0;
        double s;
        if (ripples) {
          s = cycloidal(len * params_.frequency + params_.phase) * amount_;
        } else {
          double f = waves_->frequencies[i];
          s = cycloidal(len * params_.frequency * f + params_.phase) * amount_ / f;
        }
        ln += (s / (len * double(count))) * d;
      }
      break;
    }
  }
  return from_pattern(transform_, ln, normalise_);
}

}  // namespace lucent
