// PixelSequence: the path tracer's sample generator. Each pair of dimensions
// is the (0,2)-sequence in base 2 (van der Corput and Sobol's second
// dimension), Owen-scrambled with a hash of (seed, pixel, dimension pair) and
// with the sample order shuffled per pixel and pair, so every pixel's first N
// samples are stratified in each 2D projection without correlation between
// pixels or dimensions (pbrt-v4's "padded Sobol" idea). Everything is a pure
// function of (seed, pixel, sample index, dimension), so renders repeat
// exactly for a seed on any number of threads and progressive passes continue
// the same sequence.
#pragma once

#include <cstdint>

#include "core/math/types.h"

namespace lucent {

namespace seq {

inline uint32_t hash32(uint32_t x) {  // a good 32-bit integer mix (lowbias32)
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

inline uint32_t hash_combine(uint32_t a, uint32_t b) { return hash32(a ^ (b * 0x9e3779b9U + 0x632be5abU)); }

inline uint32_t reverse_bits(uint32_t x) {
  x = ((x >> 1) & 0x55555555U) | ((x & 0x55555555U) << 1);
  x = ((x >> 2) & 0x33333333U) | ((x & 0x33333333U) << 2);
  x = ((x >> 4) & 0x0f0f0f0fU) | ((x & 0x0f0f0f0fU) << 4);
  x = ((x >> 8) & 0x00ff00ffU) | ((x & 0x00ff00ffU) << 8);
  return (x >> 16) | (x << 16);
}

// Owen scrambling of a bit-reversed value (Laine and Karras 2011, with
// Burley's 2020 constants): each bit flips by a hash of the higher bits.
inline uint32_t owen_scramble_reversed(uint32_t x, uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cU;
  x ^= x * 0xb82f1e52U;
  x ^= x * 0xc7afe638U;
  x ^= x * 0x8d22f6e6U;
  return x;
}

inline uint32_t owen_scramble(uint32_t x, uint32_t seed) {
  return reverse_bits(owen_scramble_reversed(reverse_bits(x), seed));
}

// The i-th point of the (0,2)-sequence: van der Corput and Sobol dim 1.
inline void sobol02(uint32_t i, uint32_t& a, uint32_t& b) {
  a = reverse_bits(i);
  uint32_t v = 1U << 31, s = 0;
  for (uint32_t k = i; k; k >>= 1, v ^= v >> 1)
    if (k & 1U) s ^= v;
  b = s;
}

inline double to_unit(uint32_t x) {
  double u = double(x) * (1.0 / 4294967296.0);
  return u < 1.0 ? u : 0x1.fffffffffffffp-1;
}

}  // namespace seq

class PixelSequence {
 public:
  PixelSequence(uint64_t seed, int px, int py, uint32_t sample)
      : pixel_key_(seq::hash_combine(seq::hash_combine(uint32_t(seed) ^ uint32_t(seed >> 32), uint32_t(px)),
                                     uint32_t(py))),
        sample_(sample) {}

  // The next two dimensions, stratified together.
  Vec2 next_2d() {
    uint32_t key = seq::hash_combine(pixel_key_, pair_++);
    // Shuffling the sample index with an Owen scramble of its bits keeps
    // every aligned power-of-two block of samples a (0,2)-net.
    uint32_t index = seq::owen_scramble(sample_, key);
    uint32_t a, b;
    seq::sobol02(index, a, b);
    return {seq::to_unit(seq::owen_scramble(a, seq::hash32(key ^ 0xa511e9b3U))),
            seq::to_unit(seq::owen_scramble(b, seq::hash32(key ^ 0x63d83595U)))};
  }
  double next_1d() { return next_2d().x; }

 private:
  uint32_t pixel_key_;
  uint32_t sample_;
  uint32_t pair_ = 0;
};

}  // namespace lucent
