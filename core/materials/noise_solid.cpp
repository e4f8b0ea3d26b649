// POV-Ray 3.7's third noise generator (`noise_generator 3`): a Perlin-style
// gradient noise with its own tables; see noise.h.
//
// Facts reproduced here (texture.cpp, InitSolidNoise / SolidNoise):
//  * 2048 unit gradients, drawn from the LCG r = r * 1812433253 + 12345
//    (32-bit wrap, seeded with 1): each component is
//    (((r >> 16) & 0x7FFF) % 4096 - 2048) / 2048, and a triple is redrawn
//    while its squared length is above 1 or below 1e-5, then scaled by
//    1 / sqrt(squared length).
//  * A permutation of 0..2047 (one more slot, initially 0) is shuffled by
//    the same LCG, continuing: for i = 2048, 2046, ..., 2 the entry at i
//    swaps with the one at ((r >> 16) & 0x7FFF) % 2048. Both tables are
//    then extended by copying entries 0..2049 to 2048..4097, in order.
//  * Each coordinate is offset by 10000000.023157213, floored to a cell
//    masked to 0..2047; corners hash as P[P[P[x] + y] + z], their gradients
//    are dotted with the offsets and blended by smooth-steps t^2 (3 - 2t)
//    with lerps a + t (b - a): x first, then y, then z.
//  * noise() maps it as 0.5 (1.59 n + 0.985), clamped to [0, 1].
#include <array>
#include <cmath>
#include <cstdint>

#include "core/materials/noise.h"

namespace lucent {

namespace {

constexpr int kEntries = 2048;

struct SolidTables {
  std::array<int, 2 * (kEntries + 1)> perm{};
  std::array<Vec3, 2 * (kEntries + 1)> grad{};

  SolidTables() {
    uint32_t r = 1;
    auto next = [&r] {
      r = r * 1812433253u + 12345u;
      return int((r >> 16) & 0x7FFFu);
    };
    for (int i = 0; i < kEntries; ++i) {
      Vec3 v;
      double s;
      do {
        for (int j = 0; j < 3; ++j) v[j] = double(next() % (kEntries * 2) - kEntries) / kEntries;
        s = v.x * v.x + v.y * v.y + v.z * v.z;
      } while (s > 1.0 || s < 1.0e-5);
      double inv = 1.0 / std::sqrt(s);
      grad[i] = Vec3(v.x * inv, v.y * inv, v.z * inv);
    }
    for (int i = 0; i < kEntries; ++i) perm[i] = i;
    for (int i = kEntries; i > 0; i -= 2) {
      int k = perm[i];
      int j = next() % kEntries;
      perm[i] = perm[j];
      perm[j] = k;
    }
    for (int i = 0; i < kEntries + 2; ++i) {
      perm[kEntries + i] = perm[i];
      grad[kEntries + i] = grad[i];
    }
  }
};

const SolidTables& solid_tables() {
  static const SolidTables tables;
  return tables;
}

struct SolidAxis {
  int b0, b1;
  double r0, r1;
};

SolidAxis solid_axis(double x) {
  double t = x + 10000000.023157213;
  int it = int(std::floor(t));
  SolidAxis a;
  a.b0 = it & (kEntries - 1);
  a.b1 = (a.b0 + 1) & (kEntries - 1);
  a.r0 = t - it;
  a.r1 = a.r0 - 1.0;
  return a;
}

inline double lerp(double t, double a, double b) {
  return a + t * (b - a);
}
inline double s_curve(double t) {
  return t * t * (3.0 - 2.0 * t);
}
inline double dot_offset(const Vec3& g, double rx, double ry, double rz) {
  return rx * g.x + ry * g.y + rz * g.z;
}

}  // namespace

double solid_noise(const Vec3& p) {
  const SolidTables& t = solid_tables();
  const SolidAxis x = solid_axis(p.x), y = solid_axis(p.y), z = solid_axis(p.z);
  const int i = t.perm[x.b0], j = t.perm[x.b1];
  const int b00 = t.perm[i + y.b0], b10 = t.perm[j + y.b0];
  const int b01 = t.perm[i + y.b1], b11 = t.perm[j + y.b1];
  const double sx = s_curve(x.r0), sy = s_curve(y.r0), sz = s_curve(z.r0);
  auto layer = [&](int bz, double rz) {
    double a = lerp(sx, dot_offset(t.grad[b00 + bz], x.r0, y.r0, rz),
                    dot_offset(t.grad[b10 + bz], x.r1, y.r0, rz));
    double b = lerp(sx, dot_offset(t.grad[b01 + bz], x.r0, y.r1, rz),
                    dot_offset(t.grad[b11 + bz], x.r1, y.r1, rz));
    return lerp(sy, a, b);
  };
  double c = layer(z.b0, z.r0);
  double d = layer(z.b1, z.r1);
  return lerp(sz, c, d);
}

}  // namespace lucent
