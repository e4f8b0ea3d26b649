// POV-Ray 3.7's deterministic supersampling jitter, re-derived from the facts
// below (read from POV-Ray's source, not copied from it).
//
// The hash permutation
//   POV-Ray starts from the identity permutation of 0..4095 and shuffles it
//   once, walking i from 4095 down to 0 and swapping entry i with entry j.
//   j comes from a 32-bit linear congruential generator that starts at 0 and
//   steps as state = state * 1812433253 + 12345 (mod 2^32) before each swap;
//   j is bits 16..30 of the new state, taken modulo 4096. (j is drawn from the
//   whole table, not only from 0..i.) The same table drives POV-Ray's noise.
//
// The jitter table
//   POV-Ray keeps 256 offsets in [-0.5, 0.5] as a literal table of floats
//   printed with six decimals. The table has a closed form, which is what we
//   compute: for entry i, let p be the parity of i (1 when i has an odd
//   number of set bits) and let h be the 9-bit code i XOR (i << 1) with its
//   top bit (bit 8) XORed with p. The exact value is
//       (64 h + p) / 32768 - 0.5,
//   i.e. a Gray-code-like ordering of 1/512 steps with the parity as the
//   lowest of 15 bits. The stored float is that value rounded to six
//   decimals, halves away from zero (so -0.3828125 is stored as -0.382813),
//   then converted to double and from there to float, which is how the
//   compiler turns the printed literal into a float.
//
// The 2-D jitter of a sample at POV-Ray position (x, y)
//   Two table look-ups through the permutation P (all indices wrap to 12 bits
//   as two's-complement integers, and the final one to 8 bits):
//       jx = T[ P[ (P[ trunc(1021 x) & 4095 ] ^ trunc(1019 y)) & 4095 ] & 255 ]
//       jy = T[ P[ (P[ trunc(1019 x) & 4095 ] ^ trunc(1021 y)) & 4095 ] & 255 ]
//   where trunc rounds toward zero (a C cast to int), so negative
//   coordinates wrap like two's-complement numbers.

#include "core/sampling/pov_jitter.h"

#include <cmath>
#include <utility>

namespace lucent {
namespace {

std::array<uint16_t, 4096> build_permutation() {
  std::array<uint16_t, 4096> perm{};
  for (int i = 0; i < 4096; ++i) perm[i] = static_cast<uint16_t>(i);
  uint32_t state = 0;
  for (int i = 4095; i >= 0; --i) {
    state = state * 1812433253u + 12345u;
    const uint32_t j = ((state >> 16) & 0x7fffu) % 4096u;
    std::swap(perm[i], perm[j]);
  }
  return perm;
}

int bit_parity(uint32_t v) {
  int parity = 0;
  for (; v != 0; v &= v - 1) parity ^= 1;
  return parity;
}

// Rounds an exact value to six decimals, halves away from zero, and returns
// the double nearest to that decimal, as a compiler would read its literal.
double round_to_six_decimals(double exact) {
  const double scaled = exact * 1e6;  // exact: the inputs are multiples of 2^-15
  const double rounded = std::copysign(std::floor(std::fabs(scaled) + 0.5), scaled);
  return rounded / 1e6;
}

std::array<float, 256> build_jitter_table() {
  std::array<float, 256> table{};
  for (uint32_t i = 0; i < 256; ++i) {
    const uint32_t p = static_cast<uint32_t>(bit_parity(i));
    const uint32_t h = (i ^ (i << 1)) ^ (p << 8);
    const double exact = (double(64 * h + p) - 16384.0) / 32768.0;
    table[i] = static_cast<float>(round_to_six_decimals(exact));
  }
  return table;
}

// A coordinate scaled by a prime and truncated toward zero, as raw bits.
uint32_t scaled_bits(double v, double prime) {
  return static_cast<uint32_t>(static_cast<int>(v * prime));
}

double lookup(uint32_t first, uint32_t second) {
  const auto& perm = pov_hash_permutation();
  const uint32_t inner = perm[first & 0xfffu];
  const uint32_t outer = perm[(inner ^ second) & 0xfffu];
  return double(pov_jitter_table()[outer & 0xffu]);
}

}  // namespace

const std::array<uint16_t, 4096>& pov_hash_permutation() {
  static const std::array<uint16_t, 4096> perm = build_permutation();
  return perm;
}

const std::array<float, 256>& pov_jitter_table() {
  static const std::array<float, 256> table = build_jitter_table();
  return table;
}

Vec2 pov_jitter_2d(double x, double y) {
  const double jx = lookup(scaled_bits(x, 1021.0), scaled_bits(y, 1019.0));
  const double jy = lookup(scaled_bits(x, 1019.0), scaled_bits(y, 1021.0));
  return Vec2(jx, jy);
}

}  // namespace lucent
