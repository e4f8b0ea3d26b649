// POV-Ray 3.7's solid noise, re-derived from its documented behaviour and
// tables so that patterns built on it (bozo, marble, granite, ...) give the
// same values POV-Ray does: a lattice noise with a smooth-step blend of
// per-corner linear ramps, a vector variant, and octave-summed turbulence.
#pragma once

#include "core/math/types.h"

namespace lucent {

// Scalar noise at p in [0, 1]. generator 1 is POV-Ray's original mapping
// (raw sum + 0.5), 2 its range-corrected one (the 3.7 default), 3 its
// Perlin-style solid noise mapped as 0.5 (1.59 n + 0.985); all clamp.
double noise(const Vec3& p, int generator = 2);

// POV-Ray's Perlin-style gradient noise (generator 3), unmapped: roughly
// [-0.62, 0.62] (noise_solid.cpp).
double solid_noise(const Vec3& p);

// Vector noise at p (POV-Ray's DNoise): three unclamped lattice sums, each
// roughly in [-1, 1], from three consecutive ramps of the same table.
Vec3 vector_noise(const Vec3& p);

// Octave parameters of POV-Ray's classic turbulence.
struct OctaveParams {
  int octaves = 6;
  double omega = 0.5;   // amplitude factor per octave
  double lambda = 2.0;  // frequency factor per octave
};

// Scalar turbulence (POV-Ray's Turbulence): the first octave, then octaves
// 2..N at points scaled by lambda^k, weighted by omega^k. With generator > 1
// each octave's noise n enters as 2n - 0.5 (only the first is clamped).
double turbulence(const Vec3& p, const OctaveParams& o, int generator = 2);

// Vector turbulence (POV-Ray's DTurbulence): vector_noise summed the same way.
Vec3 vector_turbulence(const Vec3& p, const OctaveParams& o);

}  // namespace lucent
