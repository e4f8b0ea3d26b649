// Pigment evaluation; see pigment.h.
#include "core/materials/pigment.h"

#include <algorithm>

#include "core/base/error.h"

namespace lucent {

namespace {

ColorFT lerp(const ColorFT& a, const ColorFT& b, double f) {
  return {a.rgb + (b.rgb - a.rgb) * f, a.filter + (b.filter - a.filter) * f,
          a.transmit + (b.transmit - a.transmit) * f};
}

}  // namespace

Pigment::Pigment(const PigmentDesc& desc)
    : solid_(desc.pattern == PatternKind::Solid),
      identity_(desc.transform.is_identity()),
      color_(desc.color),
      pattern_(make_pattern(desc.pattern)),
      transform_(desc.transform) {
  if (solid_) {
    opaque_ = color_.filter == 0.0 && color_.transmit == 0.0;
    return;
  }
  if (desc.map.empty()) throw Error(desc.loc, "pattern pigment without a colour or pigment map");
  for (const PigmentMapEntry& e : desc.map) {
    if (!e.pigment) throw Error(desc.loc, "pigment map entry without a pigment");
    values_.push_back(e.value);
    entries_.emplace_back(*e.pigment);
    opaque_ = opaque_ && entries_.back().opaque();
  }
  if (!std::is_sorted(values_.begin(), values_.end()))
    throw Error(desc.loc, "pigment map values must be in increasing order");
}

ColorFT Pigment::eval_local(const Vec3& p) const {
  if (solid_) return color_;
  double v = pattern_->value(p);
  if (pattern_->is_block()) {
    size_t i = std::min(entries_.size() - 1, size_t(std::max(0.0, v)));
    return entries_[i].eval(p);
  }
  // Continuous: clamp outside the map, blend linearly between its entries.
  if (v <= values_.front()) return entries_.front().eval(p);
  if (v >= values_.back()) return entries_.back().eval(p);
  size_t hi = size_t(std::upper_bound(values_.begin(), values_.end(), v) - values_.begin());
  size_t lo = hi - 1;
  double span = values_[hi] - values_[lo];
  double f = span > 0.0 ? (v - values_[lo]) / span : 0.0;
  return lerp(entries_[lo].eval(p), entries_[hi].eval(p), f);
}

}  // namespace lucent
