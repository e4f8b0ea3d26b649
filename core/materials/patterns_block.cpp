// Block patterns: checker, hexagon and brick, whose value is the index of
// the map entry to use.
//
// POV-Ray facts (pattern.cpp, parstxtr.cpp):
//  * checker: parity of floor(x + 1e-10) + floor(y + 1e-10) + floor(z + 1e-10).
//  * hexagon: in the x-z plane, |x| is used and a negative z is replaced by
//    5.196152424 - |z| (six rows of height sqrt(3)/2), so the tiling has
//    period 3 in x and 5.196... in z. The plane is cut into cells of
//    0.5 x 0.866025404, taken modulo a 6 x 6 block; columns 0/5 and 2/3 give
//    the entry from the row alone, columns 1/4 are split by the diagonal
//    (flipped when column + row is odd) into two entries.
//  * brick: size <8, 3, 4.5> and mortar 0.5 by default; the parser stores
//    mortar - 2e-10 and the pattern offsets the point by mortar + 1e-10.
//    Mortar (entry 0) is where the fractional brick coordinate, taken by
//    truncation and wrapped to [0, 1), is within mortar/size of a course
//    boundary (y), or of a brick end (x on even courses, x + 0.5 on odd
//    ones) or face (z + 0.5 on even courses, z on odd ones).
#include <cmath>

#include "core/materials/pattern.h"

namespace lucent {

namespace {

constexpr double kEpsilon = 1e-10;

class CheckerPattern final : public Pattern {
 public:
  double value(const Vec3& p) const override {
    long sum = long(std::floor(p.x + kEpsilon)) + long(std::floor(p.y + kEpsilon)) +
               long(std::floor(p.z + kEpsilon));
    return (sum & 1) ? 1.0 : 0.0;
  }
};

class HexagonPattern final : public Pattern {
 public:
  double value(const Vec3& p) const override {
    constexpr double kCellW = 0.5, kCellH = 0.866025404, kBlockH = 5.196152424;
    double x = std::fabs(p.x);
    double z = p.z < 0.0 ? kBlockH - std::fabs(p.z) : p.z;
    double xs = x / kCellW, zs = z / kCellH;
    xs -= std::floor(xs / 6.0) * 6.0;
    zs -= std::floor(zs / 6.0) * 6.0;
    int col = int(std::floor(xs)) % 6, row = int(std::floor(zs)) % 6;
    // Entry by row for the columns that hold no hexagon edge.
    static constexpr int kOuter[6] = {0, 1, 1, 2, 2, 0};  // columns 0 and 5
    static constexpr int kInner[6] = {2, 2, 0, 0, 1, 1};  // columns 2 and 3
    if (col == 0 || col == 5) return kOuter[row];
    if (col == 2 || col == 3) return kInner[row];
    // Columns 1 and 4: a diagonal edge splits the cell.
    double xl = xs - col, zl = zs - row;
    if ((col + row) % 2 == 1) xl = 1.0 - xl;
    if (xl == 0.0) xl = 0.0001;
    static constexpr int kBelow[6] = {0, 2, 1, 0, 2, 1};  // under the diagonal
    static constexpr int kAbove[6] = {2, 1, 0, 2, 1, 0};
    return (zl / xl) < 1.0 ? kBelow[row] : kAbove[row];
  }
};

// The fractional part POV-Ray's brick uses: truncate, then wrap negatives.
double brick_fraction(double v) {
  double f = v - double(int(v));
  return f < 0.0 ? f + 1.0 : f;
}

class BrickPattern final : public Pattern {
 public:
  explicit BrickPattern(const PatternParams& params)
      : size_(params.brick_size), mortar_(params.mortar - 2.0 * kEpsilon) {}

  double value(const Vec3& p) const override {
    double shift = kEpsilon + mortar_;
    double x = p.x + shift, y = p.y + shift, z = p.z + shift;
    double mw = mortar_ / size_.x, mh = mortar_ / size_.y, md = mortar_ / size_.z;
    if (brick_fraction(y / size_.y) <= mh) return 0.0;  // between courses
    bool even_course = brick_fraction((y / size_.y) * 0.5) <= 0.5;
    double end = brick_fraction(x / size_.x + (even_course ? 0.0 : 0.5));
    if (end <= mw) return 0.0;
    double face = brick_fraction(z / size_.z + (even_course ? 0.5 : 0.0));
    if (face <= md) return 0.0;
    return 1.0;
  }

 private:
  Vec3 size_;
  double mortar_;
};

}  // namespace

std::unique_ptr<Pattern> make_checker_pattern(const PatternParams& /*params*/) {
  return std::make_unique<CheckerPattern>();
}

std::unique_ptr<Pattern> make_hexagon_pattern(const PatternParams& /*params*/) {
  return std::make_unique<HexagonPattern>();
}

std::unique_ptr<Pattern> make_brick_pattern(const PatternParams& params) {
  return std::make_unique<BrickPattern>(params);
}


}  // namespace lucent
