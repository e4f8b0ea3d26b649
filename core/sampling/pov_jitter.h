// POV-Ray 3.7's deterministic antialiasing jitter, rebuilt from the facts of
// how it is made (see pov_jitter.cpp): a 4096-entry permutation shuffled by a
// fixed linear congruential generator, and a 256-entry table of offsets in
// [-0.5, 0.5]. The jitter of a sample is a pure function of its position, so
// renders repeat exactly and do not depend on thread count or block order.
#pragma once

#include <array>
#include <cstdint>

#include "core/math/types.h"

namespace lucent {

// POV-Ray's hash permutation of 0..4095 (the table its noise functions use too).
const std::array<uint16_t, 4096>& pov_hash_permutation();

// POV-Ray's 256 jitter offsets, each in [-0.5, 0.5], as the floats POV-Ray holds.
const std::array<float, 256>& pov_jitter_table();

// The (x, y) jitter POV-Ray's supersampling applies to a sample at position
// (x, y) in POV-Ray's pixel coordinates (pixel (i, j) is centred at (i, j)).
// Each component lies in [-0.5, 0.5]; the caller scales it.
Vec2 pov_jitter_2d(double x, double y);

}  // namespace lucent
