// Axis-aligned bounds in double precision. An infinite extent marks an
// unbounded shape (a plane, an inverse), which the accelerator handles apart.
#pragma once

#include <algorithm>

#include "core/math/types.h"

namespace lucent {

struct Bounds {
  Vec3 lo{kInfinity};
  Vec3 hi{-kInfinity};

  static Bounds infinite() { return {Vec3(-kInfinity), Vec3(kInfinity)}; }
  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
  bool finite() const { return !empty() && is_finite(lo) && is_finite(hi); }
  // Closed-box membership.
  bool contains(const Vec3& p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
  }
  void extend(const Vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void extend(const Bounds& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
  Bounds intersected(const Bounds& b) const { return {glm::max(lo, b.lo), glm::min(hi, b.hi)}; }
  Vec3 corner(int i) const {
    return {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z};
  }
};

}  // namespace lucent
