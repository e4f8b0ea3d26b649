// A ray in double precision: origin plus direction (not necessarily unit
// length in object space, where t stays the world-space parameter).
#pragma once

#include "core/math/types.h"

namespace lucent {

struct Ray {
  Vec3 origin{0.0};
  Vec3 direction{0.0, 0.0, 1.0};

  Vec3 at(double t) const { return origin + t * direction; }
};

}  // namespace lucent
