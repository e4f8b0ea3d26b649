// Blob: the field's pieces along a ray, the quartic of each stretch, the
// field, inside test and gradient normal; see blob.h.
#include "core/geometry/blob.h"

#include <algorithm>
#include <cmath>

#include "core/math/polynomial.h"
#include "core/geometry/shape_checks.h"
#include "core/mesh/mesh_builders.h"
#include <algorithm>
#include "core/base/error.h"
#include "core/mesh/polygonize.h"

namespace lucent {

Blob::Blob(const std::vector<BlobComponent>& components, double threshold) : threshold_(threshold) {
  for (const BlobComponent& c : components) {
    if (!(c.radius > 0.0) || !std::isfinite(c.radius)) continue;
    double r2 = c.radius * c.radius;
    Piece q{};
    q.r2 = r2;
    q.c0 = c.strength / (r2 * r2);
    q.c1 = -2.0 * c.strength / r2;
    q.c2 = c.strength;
    Vec3 rv(c.radius);
    double len = c.cylinder ? glm::length(c.b - c.a) : 0.0;
    if (!(len > 0.0)) {
      q.kind = 0;
      q.side = 0;
      q.centre = c.a;
      pieces_.push_back(q);
      bounds_.extend(Bounds{c.a - rv, c.a + rv});
      continue;
    }
    Vec3 axis = (c.b - c.a) / len;
    q.axis = axis;
    q.kind = 1;
    q.centre = c.a;
    q.length = len;
    pieces_.push_back(q);
    q.kind = 0;
    q.side = -1;  // the base hemisphere
    pieces_.push_back(q);
    q.side = 1;  // the apex hemisphere
    q.centre = c.b;
    pieces_.push_back(q);
    bounds_.extend(Bounds{glm::min(c.a, c.b) - rv, glm::max(c.a, c.b) + rv});
  }
}

double Blob::distance2(const Piece& q, const Vec3& p) const {
  Vec3 v = p - q.centre;
  if (q.kind == 1) {
    double z = glm::dot(v, q.axis);
    if (z < 0.0 || z > q.length) return -1.0;
    Vec3 perp = v - z * q.axis;
    return glm::dot(perp, perp);
  }
  if (q.side == -1 && glm::dot(v, q.axis) > 0.0) return -1.0;
  if (q.side == 1 && glm::dot(v, q.axis) < 0.0) return -1.0;
  return glm::dot(v, v);
}

double Blob::field(const Vec3& p) const {
  double sum = 0.0;
  for (const Piece& q : pieces_) {
    double d2 = distance2(q, p);
    if (d2 >= 0.0 && d2 < q.r2) sum += (q.c0 * d2 + q.c1) * d2 + q.c2;
  }
  return sum;
}

void Blob::intersect_all(const Ray& ray, double tmin, double tmax, LocalCrossings& out) const {
  double len = glm::length(ray.direction);
  if (!(len > 0.0) || !std::isfinite(len) || pieces_.empty()) return;
  const Vec3 d = ray.direction / len;
  // Re-centre on the closest approach to the bounds' centre.
  Vec3 centre = 0.5 * (bounds_.lo + bounds_.hi);
  double k0 = glm::dot(centre - ray.origin, d);
  const Vec3 o = ray.origin + k0 * d;

  // Each piece along the ray: d^2(s) = e2 s^2 + e1 s + e0 on [s0, s1].
  struct Span {
    double s0, s1;
    double poly[5];
  };
  thread_local std::vector<Span> spans;
  thread_local std::vector<double> cuts;
  spans.clear();
  cuts.clear();
  const double lo_s = tmin * len - k0, hi_s = tmax * len - k0;
  for (const Piece& q : pieces_) {
    Vec3 v = o - q.centre;
    double e2, e1, e0;
    double s0 = -kInfinity, s1 = kInfinity;
    if (q.kind == 1) {
      double vz = glm::dot(v, q.axis), dz = glm::dot(d, q.axis);
      Vec3 vp = v - vz * q.axis, dp = d - dz * q.axis;
      e2 = glm::dot(dp, dp);
      e1 = 2.0 * glm::dot(vp, dp);
      e0 = glm::dot(vp, vp);
      if (dz != 0.0) {
        double a = -vz / dz, b = (q.length - vz) / dz;
        s0 = std::min(a, b);
        s1 = std::max(a, b);
      } else if (vz < 0.0 || vz > q.length) {
        continue;
      }
    } else {
      e2 = 1.0;
      e1 = 2.0 * glm::dot(v, d);
      e0 = glm::dot(v, v);
      if (q.side != 0) {
        double vz = glm::dot(v, q.axis), dz = glm::dot(d, q.axis);
        if (dz != 0.0) {
          double s = -vz / dz;  // where the ray crosses the hemisphere's flat side
          bool forward_in = (q.side == 1) == (dz > 0.0);
          if (forward_in)
            s0 = s;
          else
            s1 = s;
        } else if ((q.side == 1) != (vz >= 0.0)) {
          continue;
        }
      }
    }
    // Where d^2 < r^2.
    if (e2 <= 0.0) {
      if (e0 >= q.r2) continue;
    } else {
      double mid = -e1 / (2.0 * e2);
      double m = e0 - e1 * e1 / (4.0 * e2);  // minimum of d^2
      if (m >= q.r2) continue;
      double h = std::sqrt((q.r2 - m) / e2);
      s0 = std::max(s0, mid - h);
      s1 = std::min(s1, mid + h);
    }
    s0 = std::max(s0, lo_s);
    s1 = std::min(s1, hi_s);
    if (!(s0 < s1)) continue;
    Span sp{s0, s1, {}};
    // (c0 D + c1) D + c2 with D = e2 s^2 + e1 s + e0.
    double dd[5] = {e0 * e0, 2.0 * e0 * e1, e1 * e1 + 2.0 * e0 * e2, 2.0 * e1 * e2, e2 * e2};
    double dl[3] = {e0, e1, e2};
    for (int i = 0; i < 5; ++i) sp.poly[i] = q.c0 * dd[i] + (i < 3 ? q.c1 * dl[i] : 0.0);
    sp.poly[0] += q.c2;
    spans.push_back(sp);
    cuts.push_back(s0);
    cuts.push_back(s1);
  }
  if (spans.empty()) return;
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    double a = cuts[i], b = cuts[i + 1];
    double mid = 0.5 * (a + b);
    double c[5] = {-threshold_, 0.0, 0.0, 0.0, 0.0};
    bool any = false;
    for (const Span& sp : spans) {
      if (sp.s0 <= mid && sp.s1 >= mid) {
        for (int k = 0; k < 5; ++k) c[k] += sp.poly[k];
        any = true;
      }
    }
    if (!any) continue;
    double roots[4];
    int n = solve_polynomial(c, 4, a, b, roots);
    for (int r = 0; r < n; ++r) {
      double t = (k0 + roots[r]) / len;
      if (!(t > tmin && t < tmax)) continue;
      if (!out.empty() && out.back().t == t) continue;  // a root on a shared end
      out.push_back({t, 0, 0.0, 0.0});
    }
  }
}

bool Blob::inside(const Vec3& p) const {
  return field(p) > threshold_ - 1e-6;
}

Vec3 Blob::normal(const Vec3& p, const LocalCrossing& /*c*/) const {
  Vec3 g(0.0);
  for (const Piece& q : pieces_) {
    double d2 = distance2(q, p);
    if (!(d2 >= 0.0 && d2 < q.r2)) continue;
    Vec3 v = p - q.centre;
    if (q.kind == 1) v -= glm::dot(v, q.axis) * q.axis;
    // d(field)/d(d^2) = 2 c0 d^2 + c1; d(d^2)/dp = 2 v.
    g += (2.0 * q.c0 * d2 + q.c1) * 2.0 * v;
  }
  double l = glm::length(g);
  return l > 0.0 ? -g / l : Vec3(0.0, 1.0, 0.0);
}

Bounds Blob::bounds() const {
  return bounds_;
}

namespace {

std::vector<BlobComponent> components_of(const BlobDesc& d) {
  std::vector<BlobComponent> parts;
  for (const BlobComponentDesc& c : d.components) parts.push_back({c.cylinder, c.a, c.b, c.radius, c.strength});
  return parts;
}

}  // namespace

void check(const BlobDesc& d) {
  for (const BlobComponentDesc& c : d.components)
    if (!is_finite(c.a) || !is_finite(c.b) || !std::isfinite(c.radius) || !std::isfinite(c.strength))
      throw Error("blob component is not finite");
}

std::unique_ptr<Shape> make_shape(const BlobDesc& d) {
  check(d);
  return std::make_unique<Blob>(components_of(d), d.threshold);
}

bool tessellate(const BlobDesc& d, const TessellateOptions& o, TriMesh& m, std::string& note) {
  check(d);
  Blob blob(components_of(d), d.threshold);
  Bounds b = blob.bounds();
  if (!b.finite() || b.empty()) return note = "blob with no components skipped", false;
  Vec3 pad = 0.02 * (b.hi - b.lo) + Vec3(1e-9);
  polygonize([&](const Vec3& p) { return d.threshold - blob.field(p); }, Bounds{b.lo - pad, b.hi + pad},
             std::min(256, 48 * o.detail), m);
  note = "blob polygonized (marching tetrahedra)";
  return true;
}

int crossing_bound(const BlobDesc&) { return kUnknownCrossings; }

}  // namespace lucent
