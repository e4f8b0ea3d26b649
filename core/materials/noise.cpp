// POV-Ray 3.7 noise, turbulence and their tables; see noise.h.
//
// Facts reproduced here (from reading POV-Ray's texture.cpp):
//  * The lattice hash is a 4096-entry permutation, shuffled from the
//    identity by a Fisher-Yates pass from index 4095 down to 0 that swaps
//    with ((r >> 16) & 0x7FFF) % 4096, r being the LCG r = r * 1812433253 +
//    12345 (32-bit wrap) seeded with 0; the permutation is stored twice so
//    that a hashed index XORed with a 13-bit value stays in range.
//  * A lattice cell is found with an integer conversion that truncates for
//    x >= 0 and, for negative x, truncates x - (1 - 1e-10); the cell index is
//    (cell + 10000) & 0xFFF and the fractional offset is x - cell.
//  * A corner (cx, cy, cz) picks j = H[H[H[cx] ^ cy] ^ cz] & 0xFF in a
//    267-value table V and contributes w * (V[j]/2 + V[j+1] dx + V[j+2] dy +
//    V[j+3] dz), where (dx, dy, dz) is the offset from that corner and w the
//    product of the smooth-step weights t^2 (3 - 2t) or their complements.
//    The vector noise uses j, j + 4 and j + 8 for its x, y and z.
//  * The scalar sum is mapped to [0, 1] by +0.5 (generator 1) or by
//    (sum + 1.05242) * 0.48985582 (generator 2), then clamped.
#include "core/materials/noise.h"

#include <algorithm>
#include <array>
#include <cstdint>

namespace lucent {

namespace {

// The 267 ramp coefficients (POV-Ray's RTable, without its interleaved
// halves: the constant term of a ramp is half of the coefficient before it).
constexpr std::array<double, 267> kRamps = {
    -1.0,      0.604974,  -0.937102,  0.414115,  0.576226,   -0.0161593, 0.432334,    0.103685,
    0.590539,  0.0286412, 0.46981,    -0.84622,  -0.0734112, -0.304097,  -0.40206,    -0.210132,
    -0.919127, 0.652033,  -0.83151,   -0.183948, -0.671107,  0.852476,   0.043595,    -0.404532,
    0.75494,   -0.335653, 0.618433,   0.605707,  0.708583,   -0.477195,  0.899474,    0.490623,
    0.221729,  -0.400381, -0.853727,  -0.932586, 0.659113,   0.961303,   0.325948,    -0.750851,
    0.842466,  0.734401,  -0.649866,  0.394491,  -0.466056,  -0.434073,  0.109026,    0.0847028,
    -0.738857, 0.241505,  0.16228,    -0.71426,  -0.883665,  -0.150408,  -0.90396,    -0.686549,
    -0.785214, 0.488548,  0.0246433,  0.142473,  -0.602136,  0.375845,   -0.00779736, 0.498955,
    -0.268147, 0.856382,  -0.386007,  -0.596094, -0.867735,  -0.570977,  -0.914366,   0.28896,
    0.672206,  -0.233783, 0.94815,    0.895262,  0.343252,   -0.173388,  -0.767971,   -0.314748,
    0.824308,  -0.342092, 0.721431,   -0.24004,  -0.63653,   0.553277,   0.376272,    0.158984,
    -0.452659, 0.396323,  -0.420676,  -0.454154, 0.122179,   0.295857,   0.0664225,   -0.202075,
    -0.724788, 0.453513,  0.224567,   -0.908812, 0.176349,   -0.320516,  -0.697139,   0.742702,
    -0.900786, 0.471489,  -0.133532,  0.119127,  -0.889769,  -0.23183,   -0.669673,   -0.046891,
    -0.803433, -0.966735, 0.475578,   -0.652644, 0.0112459,  -0.730007,  0.128283,    0.145647,
    -0.619318, 0.272023,  0.392966,   0.646418,  -0.0207675, -0.315908,  0.480797,    0.535668,
    -0.250172, -0.83093,  -0.653773,  -0.443809, 0.119982,   -0.897642,  0.89453,     0.165789,
    0.633875,  -0.886839, 0.930877,   -0.537194, 0.587732,   0.722011,   -0.209461,   -0.0424659,
    -0.814267, -0.919432, 0.280262,   -0.66302,  -0.558099,  -0.537469,  -0.598779,   0.929656,
    -0.170794, -0.537163, 0.312581,   0.959442,  0.722652,   0.499931,   0.175616,    -0.534874,
    -0.685115, 0.444999,  0.17171,    0.108202,  -0.768704,  -0.463828,  0.254231,    0.546014,
    0.869474,  0.875212,  -0.944427,  0.130724,  -0.110185,  0.312184,   -0.33138,    -0.629206,
    0.0606546, 0.722866,  -0.0979477, 0.821561,  0.0931258,  -0.972808,  0.0318151,   -0.867033,
    -0.387228, 0.280995,  -0.218189,  -0.539178, -0.427359,  -0.602075,  0.311971,    0.277974,
    0.773159,  0.592493,  -0.0331884, -0.630854, -0.269947,  0.339132,   0.581079,    0.209461,
    -0.317433, -0.284993, 0.181323,   0.341634,  0.804959,   -0.229572,  -0.758907,   -0.336721,
    0.605463,  -0.991272, -0.0188754, -0.300191, 0.368307,   -0.176135,  -0.3832,     -0.749569,
    0.62356,   -0.573938, 0.278309,   -0.971313, 0.839994,   -0.830686,  0.439078,    0.66128,
    0.694514,  0.0565042, 0.54342,    -0.438804, -0.0228428, -0.687068,  0.857267,    0.301991,
    -0.494255, -0.941039, 0.775509,   0.410575,  -0.362081,  -0.671534,  -0.348379,   0.932433,
    0.886442,  0.868681,  -0.225666,  -0.062211, -0.0976425, -0.641444,  -0.848112,   0.724697,
    0.473503,  0.998749,  0.174701,   0.559625,  -0.029099,  -0.337392,  -0.958129,   -0.659785,
    0.236042,  -0.246937, 0.659449,   -0.027512, 0.821897,   -0.226215,  0.0181735,   0.500481,
    -0.420127, -0.427878, 0.566186,
};

// The permutation, stored twice (see the file comment).
struct HashTable {
  std::array<uint16_t, 8192> h{};

  HashTable() {
    for (int i = 0; i < 4096; ++i) h[i] = uint16_t(i);
    uint32_t r = 0;
    for (int i = 4095; i >= 0; --i) {
      r = r * 1812433253u + 12345u;
      int j = int((r >> 16) & 0x7FFFu) % 4096;
      std::swap(h[i], h[j]);
    }
    for (int i = 0; i < 4096; ++i) h[4096 + i] = h[i];
  }
};

const HashTable& hash_table() {
  static const HashTable table;
  return table;
}

// One axis of the lattice: cell index, offset within the cell, and the
// smooth-step weight of the far corner.
struct Axis {
  int cell;
  double d0;  // offset from the near corner
  double d1;  // offset from the far corner (d0 - 1)
  double s;   // weight of the far corner
  double t;   // weight of the near corner (1 - s)
};

Axis lattice_axis(double x) {
  constexpr double kEpsilon = 1e-10;
  constexpr int kShift = 10000;  // POV-Ray's MINX is -10000
  int base = x >= 0.0 ? int(x) : int(x - (1.0 - kEpsilon));
  Axis a;
  a.cell = (base + kShift) & 0xFFF;
  a.d0 = x - base;
  a.d1 = a.d0 - 1.0;
  a.s = a.d0 * a.d0 * (3.0 - 2.0 * a.d0);
  a.t = 1.0 - a.s;
  return a;
}

// The lattice sample shared by noise() and vector_noise().
struct Lattice {
  Axis x, y, z;
  int h00, h10, h01, h11;  // hashes of the (x, y) column corners

  explicit Lattice(const Vec3& p)
      : x(lattice_axis(p.x)), y(lattice_axis(p.y)), z(lattice_axis(p.z)) {
    const auto& h = hash_table().h;
    h00 = h[h[x.cell] ^ y.cell];
    h10 = h[h[x.cell + 1] ^ y.cell];
    h01 = h[h[x.cell] ^ (y.cell + 1)];
    h11 = h[h[x.cell + 1] ^ (y.cell + 1)];
  }
  // Offset into kRamps for column hash c at z cell zc.
  static int ramp(int c, int zc) { return hash_table().h[c ^ zc] & 0xFF; }
};

// One corner's ramp j evaluated at offset (dx, dy, dz), scaled by weight w.
inline double ramp_term(int j, double w, double dx, double dy, double dz) {
  return w * (kRamps[j] * 0.5 + kRamps[j + 1] * dx + kRamps[j + 2] * dy + kRamps[j + 3] * dz);
}

}  // namespace

double noise(const Vec3& p, int generator) {
  if (generator == 3) return std::clamp(0.5 * (1.59 * solid_noise(p) + 0.985), 0.0, 1.0);
  const Lattice l(p);
  const Axis &x = l.x, &y = l.y, &z = l.z;
  const double tt = x.t * y.t, st = x.s * y.t, ts = x.t * y.s, ss = x.s * y.s;
  const int z0 = z.cell, z1 = z.cell + 1;
  // Near z layer, then far z layer; in each, corners (0,0) (1,0) (0,1) (1,1).
  double sum = ramp_term(Lattice::ramp(l.h00, z0), tt * z.t, x.d0, y.d0, z.d0);
  sum += ramp_term(Lattice::ramp(l.h10, z0), st * z.t, x.d1, y.d0, z.d0);
  sum += ramp_term(Lattice::ramp(l.h01, z0), ts * z.t, x.d0, y.d1, z.d0);
  sum += ramp_term(Lattice::ramp(l.h11, z0), ss * z.t, x.d1, y.d1, z.d0);
  sum += ramp_term(Lattice::ramp(l.h00, z1), tt * z.s, x.d0, y.d0, z.d1);
  sum += ramp_term(Lattice::ramp(l.h10, z1), st * z.s, x.d1, y.d0, z.d1);
  sum += ramp_term(Lattice::ramp(l.h01, z1), ts * z.s, x.d0, y.d1, z.d1);
  sum += ramp_term(Lattice::ramp(l.h11, z1), ss * z.s, x.d1, y.d1, z.d1);
  if (generator >= 2) {
    sum += 1.05242;
    sum *= 0.48985582;
  } else {
    sum += 0.5;
  }
  return std::clamp(sum, 0.0, 1.0);
}

Vec3 vector_noise(const Vec3& p) {
  const Lattice l(p);
  const Axis &x = l.x, &y = l.y, &z = l.z;
  const double tt = x.t * y.t, st = x.s * y.t, ts = x.t * y.s, ss = x.s * y.s;
  const int z0 = z.cell, z1 = z.cell + 1;
  Vec3 r(0.0);
  bool first = true;
  // POV-Ray visits the corners in this order (it matters for rounding).
  auto corner = [&](int column, int zc, double w, double dx, double dy, double dz) {
    int j = Lattice::ramp(column, zc);
    Vec3 c(ramp_term(j, w, dx, dy, dz), ramp_term(j + 4, w, dx, dy, dz),
           ramp_term(j + 8, w, dx, dy, dz));
    r = first ? c : r + c;
    first = false;
  };
  corner(l.h00, z0, tt * z.t, x.d0, y.d0, z.d0);
  corner(l.h10, z0, st * z.t, x.d1, y.d0, z.d0);
  corner(l.h11, z0, ss * z.t, x.d1, y.d1, z.d0);
  corner(l.h01, z0, ts * z.t, x.d0, y.d1, z.d0);
  corner(l.h01, z1, ts * z.s, x.d0, y.d1, z.d1);
  corner(l.h11, z1, ss * z.s, x.d1, y.d1, z.d1);
  corner(l.h10, z1, st * z.s, x.d1, y.d0, z.d1);
  corner(l.h00, z1, tt * z.s, x.d0, y.d0, z.d1);
  return r;
}

double turbulence(const Vec3& p, const OctaveParams& o, int generator) {
  const bool corrected = generator > 1;
  double value =
      corrected ? std::clamp(2.0 * noise(p, generator) - 0.5, 0.0, 1.0) : noise(p, generator);
  double scale = o.lambda, weight = o.omega;
  for (int i = 2; i <= o.octaves; ++i) {
    double n = noise(p * scale, generator);
    value += weight * (corrected ? 2.0 * n - 0.5 : n);
    if (i < o.octaves) {
      scale *= o.lambda;
      weight *= o.omega;
    }
  }
  return value;
}

Vec3 vector_turbulence(const Vec3& p, const OctaveParams& o) {
  Vec3 result = vector_noise(p);
  double scale = o.lambda, weight = o.omega;
  for (int i = 2; i <= o.octaves; ++i) {
    Vec3 n = vector_noise(p * scale);
    result += weight * n;
    if (i < o.octaves) {
      scale *= o.lambda;
      weight *= o.omega;
    }
  }
  return result;
}

}  // namespace lucent
