// HeightField: the cell walk, the two triangles of a cell, smooth and flat
// normals and the inside test; see height_field.h.
#include "core/geometry/height_field.h"

#include <algorithm>
#include <cmath>

#include "core/base/error.h"
#include "core/geometry/shape_checks.h"
#include "core/mesh/mesh_builders.h"

namespace lucent {

namespace {

constexpr double kOffset = 0.001;    // POV-Ray's HFIELD_OFFSET
constexpr double kYScale = 65536.0;  // height units per unit of y
constexpr double kEdge = 1e-4;       // POV-Ray's triangle margin, in cells

}  // namespace

HeightField::HeightField(int width, int depth, const std::vector<double>& heights, bool smooth,
                         double water_level)
    : w_(width), h_(depth), smooth_(smooth) {
  require_height_field_size(w_, h_, heights.size());
  map_.resize(heights.size());
  double lo = kInfinity, hi = -kInfinity;
  for (int z = 0; z < h_; ++z) {
    for (int x = 0; x < w_; ++x) {
      double v = heights[size_t(h_ - 1 - z) * size_t(w_) + size_t(x)];
      map_[size_t(z) * size_t(w_) + size_t(x)] = v;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  water_ = kYScale * water_level;
  ylo_ = std::max(lo, water_) - kOffset;
  yhi_ = hi + kOffset;
  if (smooth_) {
    normals_.resize(map_.size());
    for (int z = 0; z < h_; ++z)
      for (int x = 0; x < w_; ++x)
        normals_[size_t(z) * size_t(w_) + size_t(x)] = vertex_normal(x, z);
  }
}

// POV-Ray's smoothing: the sum of the unit normals of the four triangles
// around the vertex that lie on the grid (each turned upwards), normalised and
// stored as 16-bit fixed point.
Vec3 HeightField::vertex_normal(int x, int z) const {
  const int nb[4][4] = {{1, 0, 0, 1}, {0, 1, -1, 0}, {-1, 0, 0, -1}, {0, -1, 1, 0}};
  Vec3 sum(0.0);
  for (const auto& k : nb) {
    int x1 = x + k[0], z1 = z + k[1], x2 = x + k[2], z2 = z + k[3];
    if (x1 < 0 || z1 < 0 || x2 < 0 || z2 < 0 || x1 >= w_ || z1 >= h_ || x2 >= w_ || z2 >= h_)
      continue;
    Vec3 v0(x, at(x, z), z), v1(x1, at(x1, z1), z1), v2(x2, at(x2, z2), z2);
    Vec3 n = glm::cross(v2 - v0, v1 - v0);
    double l = glm::length(n);
    n = l > 1e-10 ? n / l : Vec3(0, 1, 0);
    if (n.y < 0.0) n = -n;
    sum += n;
  }
  double l = glm::length(sum);
  sum = l > 1e-10 ? sum / l : Vec3(0, 1, 0);
  return {std::trunc(32767.0 * sum.x), std::trunc(32767.0 * sum.y), std::trunc(32767.0 * sum.z)};
}

void HeightField::cell_crossings(int x, int z, const Vec3& o, const Vec3& d, double s0, double s1,
                                 double tmin_, double tmax_, LocalCrossings& out) const {
  double y1 = at(x, z), y2 = at(x + 1, z), y3 = at(x, z + 1), y4 = at(x + 1, z + 1);
  // The ray's height range within the cell.
  double ya = o.y + s0 * d.y, yb = o.y + s1 * d.y;
  double rlo = std::min(ya, yb), rhi = std::max(ya, yb);
  auto tri = [&](const Vec3& p, const Vec3& n, bool lower, int face) {
    double dot = glm::dot(n, d);
    if (std::abs(dot) <= 1e-10 * glm::length(d)) return;
    double s = glm::dot(n, p - o) / dot;
    // The cell's own stretch of the ray, widened against rounding at its ends.
    double pad = 1e-9 * (std::abs(s0) + std::abs(s1)) + 1e-12;
    if (!(s >= s0 - pad && s <= s1 + pad) || !(s > tmin_ && s < tmax_)) return;
    double a = o.x + s * d.x - x, b = o.z + s * d.z - z;
    // POV-Ray's margin of 1e-4 cell around each triangle (no cracks between them).
    bool in = lower ? (a >= -kEdge && b >= -kEdge && a + b <= 1.0 + kEdge)
                    : (a <= 1.0 + kEdge && b <= 1.0 + kEdge && a + b >= 1.0 - kEdge);
    if (!in) return;
    double y = o.y + s * d.y;
    if (y < ylo_ || y > yhi_) return;
    out.push_back({s, face, double(x), double(z)});
  };
  double m23 = std::min(y2, y3), M23 = std::max(y2, y3);
  if (std::max(y1, M23) >= rlo && std::min(y1, m23) <= rhi)
    tri(Vec3(x, y1, z), Vec3(y1 - y2, 1.0, y1 - y3), true, 0);
  if (std::max(y4, M23) >= rlo && std::min(y4, m23) <= rhi)
    tri(Vec3(x + 1, y4, z + 1), Vec3(y3 - y4, 1.0, y2 - y4), false, 1);
}

void HeightField::intersect_all(const Ray& ray, double tmin, double tmax,
                                LocalCrossings& out) const {
  // Into cell space: x in 0..w-1, y in height units, z in 0..h-1 (t unchanged).
  const Vec3 scale(w_ - 1, kYScale, h_ - 1);
  const Vec3 o = ray.origin * scale, d = ray.direction * scale;
  const Vec3 lo(0.0, ylo_, 0.0), hi(w_ - 1, yhi_, h_ - 1);
  double s0 = tmin, s1 = tmax;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < lo[a] || o[a] > hi[a]) return;
      continue;
    }
    double n = (lo[a] - o[a]) / d[a], f = (hi[a] - o[a]) / d[a];
    if (n > f) std::swap(n, f);
    s0 = std::max(s0, n);
    s1 = std::min(s1, f);
  }
  if (!(s0 <= s1)) return;
  const size_t first = out.size();
  // Walk the cells from s0 to s1 (Amanatides and Woo's traversal in x-z).
  Vec3 p = o + s0 * d;
  int cx = std::clamp(int(std::floor(p.x)), 0, w_ - 2),
      cz = std::clamp(int(std::floor(p.z)), 0, h_ - 2);
  const int stepx = d.x > 0 ? 1 : -1, stepz = d.z > 0 ? 1 : -1;
  auto next_boundary = [&](int c, int step, double oc, double dc) {
    if (dc == 0.0) return kInfinity;
    double b = step > 0 ? c + 1 : c;
    return (b - oc) / dc;
  };
  double sx = next_boundary(cx, stepx, o.x, d.x), sz = next_boundary(cz, stepz, o.z, d.z);
  const double dsx = d.x != 0.0 ? std::abs(1.0 / d.x) : kInfinity;
  const double dsz = d.z != 0.0 ? std::abs(1.0 / d.z) : kInfinity;
  double s = s0;
  for (;;) {
    double s_exit = std::min({sx, sz, s1});
    cell_crossings(cx, cz, o, d, s, s_exit, tmin, tmax, out);
    if (s_exit >= s1) break;
    if (sx <= sz) {
      cx += stepx;
      sx += dsx;
    } else {
      cz += stepz;
      sz += dsz;
    }
    if (cx < 0 || cz < 0 || cx > w_ - 2 || cz > h_ - 2) break;
    s = s_exit;
  }
  std::sort(out.begin() + std::ptrdiff_t(first), out.end(),
            [](const LocalCrossing& a, const LocalCrossing& b) { return a.t < b.t; });
  // A crossing on a shared edge is found by both cells or triangles: keep one.
  out.erase(std::unique(out.begin() + std::ptrdiff_t(first), out.end(),
                        [](const LocalCrossing& a, const LocalCrossing& b) {
                          return std::abs(a.t - b.t) <= 1e-9 * (std::abs(a.t) + std::abs(b.t));
                        }),
            out.end());
}

bool HeightField::inside(const Vec3& q) const {
  Vec3 p = q * Vec3(w_ - 1, kYScale, h_ - 1);
  if (p.x < 0.0 || p.x >= w_ - 1 || p.z < 0.0 || p.z >= h_ - 1) return false;
  if (p.y >= yhi_) return false;
  if (p.y < ylo_) return true;
  int px = int(p.x), pz = int(p.z);
  double fx = p.x - px, fz = p.z - pz;
  Vec3 origin, n;
  if (fx + fz < 1.0) {
    double y1 = std::max(at(px, pz), water_), y2 = std::max(at(px + 1, pz), water_),
           y3 = std::max(at(px, pz + 1), water_);
    origin = Vec3(px, y1, pz);
    n = Vec3(y1 - y2, 1.0, y1 - y3);
  } else {
    px = int(std::ceil(p.x));
    pz = int(std::ceil(p.z));
    double y1 = std::max(at(px, pz), water_), y2 = std::max(at(px - 1, pz), water_),
           y3 = std::max(at(px, pz - 1), water_);
    origin = Vec3(px, y1, pz);
    n = Vec3(y2 - y1, 1.0, y3 - y1);
  }
  return glm::dot(p, n) < glm::dot(origin, n);
}

Vec3 HeightField::normal(const Vec3& q, const LocalCrossing& c) const {
  const Vec3 scale(w_ - 1, kYScale, h_ - 1);  // cell space -> unit space for normals
  int px = std::clamp(int(c.u), 0, w_ - 2), pz = std::clamp(int(c.v), 0, h_ - 2);
  Vec3 p = q * scale;
  double fx = std::clamp(p.x - px, 0.0, 1.0), fz = std::clamp(p.z - pz, 0.0, 1.0);
  Vec3 n;
  if (smooth_) {
    auto vn = [&](int x, int z) {
      Vec3 v = normals_[size_t(z) * size_t(w_) + size_t(x)] * scale;
      double l = glm::length(v);
      return l > 0.0 ? v / l : Vec3(0, 1, 0);
    };
    n = (1.0 - fz) * ((1.0 - fx) * vn(px, pz) + fx * vn(px + 1, pz)) +
        fz * ((1.0 - fx) * vn(px, pz + 1) + fx * vn(px + 1, pz + 1));
  } else if (c.face == 0) {
    n = Vec3(at(px, pz) - at(px + 1, pz), 1.0, at(px, pz) - at(px, pz + 1)) * scale;
  } else {
    double y1 = at(px + 1, pz + 1), y2 = at(px, pz + 1), y3 = at(px + 1, pz);
    n = Vec3(y2 - y1, 1.0, y3 - y1) * scale;
  }
  double l = glm::length(n);
  return l > 0.0 ? n / l : Vec3(0, 1, 0);
}

Bounds HeightField::bounds() const {
  return {Vec3(0.0, ylo_ / kYScale, 0.0), Vec3(1.0, yhi_ / kYScale, 1.0)};
}

void check(const HeightFieldDesc& d) {
  require_height_field_size(d.width, d.depth, d.heights.size());
}

std::unique_ptr<Shape> make_shape(const HeightFieldDesc& d) {
  return std::make_unique<HeightField>(d.width, d.depth, d.heights, d.smooth, d.water_level);
}

bool tessellate(const HeightFieldDesc& hf, const TessellateOptions& /*o*/, TriMesh& m, std::string& /*note*/) {
  check(hf);
  int w = hf.width, d = hf.depth;
  size_t first_v = m.positions.size(), first_i = m.indices.size();
  auto h_at = [&](int x, int z) { return hf.heights[size_t(d - 1 - z) * size_t(w) + size_t(x)]; };
  for (int z = 0; z < d; ++z)
    for (int x = 0; x < w; ++x)
      m.positions.push_back(Vec3(double(x) / (w - 1), h_at(x, z) / 65536.0, double(z) / (d - 1)));
  double water = hf.water_level;
  auto id = [&](int x, int z) { return uint32_t(first_v + size_t(z) * size_t(w) + size_t(x)); };
  auto dry = [&](uint32_t a, uint32_t b, uint32_t c) {
    return water <= 0.0 || m.positions[a].y >= water || m.positions[b].y >= water || m.positions[c].y >= water;
  };
  for (int z = 0; z + 1 < d; ++z)
    for (int x = 0; x + 1 < w; ++x) {
      uint32_t a = id(x, z), b = id(x + 1, z), c = id(x, z + 1), e = id(x + 1, z + 1);
      if (dry(a, b, c)) add_triangle(m, a, c, b);
      if (dry(b, e, c)) add_triangle(m, b, c, e);
    }
  compute_normals(m, first_v, first_i);
  return true;
}

int crossing_bound(const HeightFieldDesc&) { return kUnknownCrossings; }

}  // namespace lucent
