// Pigment evaluation; see pigment.h.
//
// The map lookup follows POV-Ray's Search_Blend_Map: a value at or above the
// last entry takes the last entry; otherwise the first entry whose value is
// not below it is the upper one and the entry before it the lower one (a
// value below the first entry, or equal to an entry, takes that entry alone),
// and the colour is lower + (value - lower) / (upper - lower) * (upper -
// lower). Block patterns index their entries directly.
#include "core/materials/pigment.h"

#include <algorithm>

#include "core/base/error.h"

namespace lucent {

namespace {

ColorFT lerp(const ColorFT& a, const ColorFT& b, double f) {
  return {a.rgb + f * (b.rgb - a.rgb), a.filter + f * (b.filter - a.filter),
          a.transmit + f * (b.transmit - a.transmit)};
}

}  // namespace

Pigment::Pigment(const PigmentDesc& desc)
    : solid_(desc.pattern == PatternKind::Solid),
      identity_(desc.transform.is_identity()),
      color_(desc.color),
      transform_(desc.transform) {
  if (solid_) {
    opaque_ = color_.filter == 0.0 && color_.transmit == 0.0;
    return;
  }
  pattern_ = std::make_unique<PatternEvaluator>(desc.pattern, desc.params);
  const std::vector<PigmentMapEntry> map =
      desc.map.empty() ? default_pigment_map(desc.pattern) : desc.map;
  for (const PigmentMapEntry& e : map) {
    if (!e.pigment) throw Error(desc.loc, "pigment map entry without a pigment");
    values_.push_back(e.value);
    entries_.emplace_back(*e.pigment);
    opaque_ = opaque_ && entries_.back().opaque();
  }
  if (!std::is_sorted(values_.begin(), values_.end()))
    throw Error(desc.loc, "pigment map values must be in increasing order");
}

std::optional<double> Pigment::pattern_value(const Vec3& world_point) const {
  if (solid_) return std::nullopt;
  Vec3 p = identity_ ? world_point : transform_.inverse_point(world_point);
  return pattern_->value(pattern_->warp(p));
}

ColorFT Pigment::eval_local(const Vec3& p) const {
  if (solid_) return color_;
  const Vec3 tp = pattern_->warp(p);
  const double v = pattern_->value(tp);
  const size_t last = entries_.size() - 1;
  if (pattern_->is_block()) {
    size_t i = std::min(last, size_t(std::max(0.0, v)));
    return entries_[i].eval(tp);
  }
  size_t cur = last, prev = last;
  if (v < values_[last]) {
    cur = prev = 0;
    while (v > values_[cur]) prev = cur++;
    if (v == values_[cur]) prev = cur;
  }
  ColorFT c = entries_[cur].eval(tp);
  if (prev == cur) return c;
  double f = (v - values_[prev]) / (values_[cur] - values_[prev]);
  return lerp(entries_[prev].eval(tp), c, f);
}

}  // namespace lucent
