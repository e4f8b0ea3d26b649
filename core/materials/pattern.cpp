// Pattern implementations; see pattern.h.
#include "core/materials/pattern.h"

#include <cmath>

namespace lucent {

double CheckerPattern::value(const Vec3& p) const {
  constexpr double kBias = 1e-10;
  long sum = long(std::floor(p.x + kBias)) + long(std::floor(p.y + kBias)) +
             long(std::floor(p.z + kBias));
  return (sum & 1) ? 1.0 : 0.0;
}

std::unique_ptr<Pattern> make_pattern(PatternKind kind) {
  switch (kind) {
    case PatternKind::Solid: return nullptr;
    case PatternKind::Checker: return std::make_unique<CheckerPattern>();
  }
  return nullptr;
}

}  // namespace lucent
