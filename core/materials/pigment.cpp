// Pigment evaluation; see pigment.h.
//
// The map lookup follows POV-Ray's Search_Blend_Map: a value at or above the
// last entry takes the last entry; otherwise the first entry whose value is
// not below it is the upper one and the entry before it the lower one (a
// value below the first entry, or equal to an entry, takes that entry alone),
// and the colour is lower + (value - lower) / (upper - lower) * (upper -
// lower). Block patterns index their entries directly.
//
// POV-Ray 3.7's default colour maps, for a pattern pigment without a map
// (its pigment.cpp default blend maps, as values and colours):
//   checker: blue at 0, green at 1; hexagon: blue, green, red at 0, 1, 2;
//   brick: mortar grey 0.5 at 0, brick <0.6, 0.15, 0.15> at 1;
//   bozo: white to 0.4, green 0.4-0.6, blue 0.6-0.8, red from 0.8 (hard steps);
//   wood: <0.666, 0.312, 0.2> below 0.6, <0.4, 0.1333, 0.066> above;
//   marble: <0.9, 0.8, 0.8> at 0 to <0.9, 0.08, 0.08> at 0.9, black above;
//   agate: six entries of browns and creams; radial: cyan, yellow, magenta,
//   cyan at 0, 0.333, 0.666, 1; everything else: black at 0 to white at 1.
#include "core/materials/pigment.h"

#include <algorithm>

#include "core/base/error.h"
#include "core/materials/pattern_table.h"

namespace lucent {

namespace {

ColorFT lerp(const ColorFT& a, const ColorFT& b, double f) {
  return {a.rgb + f * (b.rgb - a.rgb), a.filter + f * (b.filter - a.filter),
          a.transmit + f * (b.transmit - a.transmit)};
}

}  // namespace

std::vector<PigmentMapEntry> default_pigment_map(PatternKind kind) {
  std::vector<PigmentMapEntry> map;
  for (const auto& [value, rgb] : pattern_info(kind).default_map)
    map.push_back({value, std::make_shared<PigmentDesc>(PigmentDesc::solid(rgb))});
  return map;
}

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
  // Values need not increase: woods.inc has one map that steps back, and
  // POV-Ray's Search_Blend_Map (search_blend_map) takes the first entry at
  // or above the value, which stays well defined.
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
  search_blend_map(values_, v, prev, cur);
  ColorFT c = entries_[cur].eval(tp);
  if (prev == cur) return c;
  double f = (v - values_[prev]) / (values_[cur] - values_[prev]);
  return lerp(entries_[prev].eval(tp), c, f);
}

}  // namespace lucent
