// Tessellation of POV-Ray shapes into outward-facing triangle meshes (see
// tessellate.h). Surfaces of revolution (sphere, cylinder, cone, disc, torus,
// lathe, sor) share one helper that revolves an (r, y) profile about the y
// axis; a profile traversed counter-clockwise in the (r, y) plane gives
// outward normals. Smooth parts share vertices (normals averaged over the
// faces around, weighted by area); flat parts get their own vertices.
#include "core/scene/tessellate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "core/base/error.h"
#include "core/geometry/blob.h"
#include "core/geometry/quadric.h"
#include "core/geometry/spline2d.h"
#include "core/scene/isosurface.h"
#include "core/scene/mesh_clip.h"

namespace lucent {

namespace {

using Profile = std::vector<Vec2>;  // (r, y) points

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON (sor's equal heights)

void add_triangle(TriMesh& m, uint32_t a, uint32_t b, uint32_t c) {
  if (a == b || b == c || a == c) return;  // collapsed at a pole
  m.indices.insert(m.indices.end(), {a, b, c});
}

// Area-weighted face normals summed into the vertices from `first_vertex` on,
// over the triangles from `first_index` on.
void compute_normals(TriMesh& m, size_t first_vertex, size_t first_index) {
  m.normals.resize(m.positions.size());
  for (size_t v = first_vertex; v < m.positions.size(); ++v) m.normals[v] = Vec3(0.0);
  for (size_t i = first_index; i + 2 < m.indices.size(); i += 3) {
    uint32_t a = m.indices[i], b = m.indices[i + 1], c = m.indices[i + 2];
    Vec3 n = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
    for (uint32_t v : {a, b, c})
      if (v >= first_vertex) m.normals[v] += n;
  }
  for (size_t v = first_vertex; v < m.positions.size(); ++v) {
    double len = glm::length(m.normals[v]);
    m.normals[v] = len > 0.0 ? m.normals[v] / len : Vec3(0.0, 1.0, 0.0);
  }
}

// A smooth surface over a grid: `cols` columns that wrap around, rows
// 0..rows-1 (row rows-1 joins row 0 when `wrap_rows`); f(i, j) gives the
// point, pole(j) says a row is one point. Quads (i, j)-(i+1, j+1) become
// triangles (a, c, b), (a, d, c).
void add_surface(TriMesh& m, int cols, int rows, bool wrap_rows, const std::function<Vec3(int, int)>& f,
                 const std::function<bool(int)>& pole) {
  size_t first_v = m.positions.size(), first_i = m.indices.size();
  m.positions.reserve(m.positions.size() + size_t(cols) * size_t(rows));
  m.indices.reserve(m.indices.size() + 6 * size_t(cols) * size_t(rows));
  std::vector<uint32_t> start(static_cast<size_t>(rows));
  std::vector<bool> is_pole(static_cast<size_t>(rows));
  for (int j = 0; j < rows; ++j) {
    start[size_t(j)] = uint32_t(m.positions.size());
    is_pole[size_t(j)] = pole(j);
    if (is_pole[size_t(j)]) {
      m.positions.push_back(f(0, j));
    } else {
      for (int i = 0; i < cols; ++i) m.positions.push_back(f(i, j));
    }
  }
  auto idx = [&](int i, int j) {
    j %= rows;
    return is_pole[size_t(j)] ? start[size_t(j)] : start[size_t(j)] + uint32_t(i % cols);
  };
  int last = wrap_rows ? rows : rows - 1;
  for (int j = 0; j < last; ++j)
    for (int i = 0; i < cols; ++i) {
      uint32_t a = idx(i, j), b = idx(i + 1, j), c = idx(i + 1, j + 1), d = idx(i, j + 1);
      add_triangle(m, a, c, b);
      add_triangle(m, a, d, c);
    }
  compute_normals(m, first_v, first_i);
}

// Revolves a profile about the y axis (x = r cos phi, z = r sin phi); r = 0
// points are poles; `closed` joins the last point to the first.
void revolve(TriMesh& m, const Profile& p, int segments, bool closed = false) {
  if (p.size() < 2) return;
  auto f = [&](int i, int j) {
    double phi = 2.0 * kPi * double(i) / double(segments);
    const Vec2& q = p[size_t(j)];
    if (q.x == 0.0) return Vec3(0.0, q.y, 0.0);
    return Vec3(q.x * std::cos(phi), q.y, q.x * std::sin(phi));
  };
  add_surface(m, segments, int(p.size()), closed, f, [&](int j) { return p[size_t(j)].x == 0.0; });
}

// A rotation and translation taking the y axis to `axis` at `origin`.
Transform frame_to(const Vec3& origin, const Vec3& axis) {
  Vec3 a = glm::normalize(axis);
  Vec3 helper = std::abs(a.x) < 0.9 ? Vec3(1.0, 0.0, 0.0) : Vec3(0.0, 0.0, 1.0);
  Vec3 u = glm::normalize(glm::cross(a, helper));
  Vec3 w = glm::cross(u, a);
  Mat4 mat(Vec4(u, 0.0), Vec4(a, 0.0), Vec4(w, 0.0), Vec4(origin, 1.0));
  return Transform::from_matrix(mat);
}

void append_moved(TriMesh& out, TriMesh part, const Transform& t) {
  part.transform(t);
  out.append(std::move(part));
}

// Flips a closed part built with an unknown orientation so it faces outward.
void orient_outward(TriMesh& m) {
  if (signed_volume(m) < 0.0) m.flip();
}

// A flat polygon with its own vertices, all with normal n.
void add_flat(TriMesh& m, const std::vector<Vec3>& pts, const Vec3& n) {
  uint32_t base = uint32_t(m.positions.size());
  std::vector<uint32_t> tri;
  triangulate_polygon(pts, n, tri);
  m.positions.insert(m.positions.end(), pts.begin(), pts.end());
  m.normals.resize(m.positions.size(), glm::normalize(n));
  for (uint32_t i : tri) m.indices.push_back(base + i);
}

// A flat n x n grid over the parallelogram origin + [0, 1] du + [0, 1] dv,
// facing du x dv.
void add_grid_face(TriMesh& m, const Vec3& origin, const Vec3& du, const Vec3& dv, int n) {
  uint32_t base = uint32_t(m.positions.size());
  Vec3 normal = glm::normalize(glm::cross(du, dv));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.positions.push_back(origin + du * (double(i) / n) + dv * (double(j) / n));
  m.normals.resize(m.positions.size(), normal);
  auto id = [&](int i, int j) { return base + uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      add_triangle(m, id(i, j), id(i + 1, j), id(i + 1, j + 1));
      add_triangle(m, id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
}

void tessellate_box(const BoxDesc& b, int n, TriMesh& m) {
  Vec3 lo = glm::min(b.corner1, b.corner2), hi = glm::max(b.corner1, b.corner2);
  Vec3 size = hi - lo;
  for (int axis = 0; axis < 3; ++axis) {
    int u = (axis + 1) % 3, v = (axis + 2) % 3;  // e_u x e_v = e_axis
    Vec3 du(0.0), dv(0.0), off(0.0);
    du[u] = size[u];
    dv[v] = size[v];
    off[axis] = size[axis];
    add_grid_face(m, lo + off, du, dv, n);  // facing +axis
    add_grid_face(m, lo, dv, du, n);        // facing -axis
  }
}

// The profile with n - 1 points inserted evenly between each pair.
Profile refine(const Profile& p, int n) {
  if (n <= 1 || p.size() < 2) return p;
  Profile out{p.front()};
  for (size_t k = 0; k + 1 < p.size(); ++k)
    for (int i = 1; i <= n; ++i) {
      Vec2 q = p[k] + (p[k + 1] - p[k]) * (double(i) / n);
      if (i == n) q = p[k + 1];  // exact ends keep poles at r = 0
      out.push_back(q);
    }
  return out;
}

// Cylinder and cone: a side along local y of length |cap - base| and flat caps.
void tessellate_cone(const Vec3& base, double r0, const Vec3& cap, double r1, bool open, int segs, int n,
                     TriMesh& m) {
  double len = glm::length(cap - base);
  TriMesh part;
  revolve(part, refine({{r0, 0.0}, {r1, len}}, n), segs);
  if (!open && r0 > 0.0) revolve(part, refine({{0.0, 0.0}, {r0, 0.0}}, n), segs);
  if (!open && r1 > 0.0) revolve(part, refine({{r1, len}, {0.0, len}}, n), segs);
  append_moved(m, std::move(part), frame_to(base, cap - base));
}

void tessellate_superellipsoid(const SuperellipsoidDesc& s, int segs, TriMesh& m) {
  if (!(s.e > 0.0) || !(s.n > 0.0)) throw Error("superellipsoid exponents must be positive");
  auto spow = [](double c, double p) { return std::copysign(std::pow(std::abs(c), p), c); };
  int rows = std::max(4, segs / 2) + 1;
  TriMesh part;
  auto f = [&](int i, int j) {
    double u = 2.0 * kPi * double(i) / double(segs);
    double v = -0.5 * kPi + kPi * double(j) / double(rows - 1);
    if (j == 0) return Vec3(0.0, 0.0, -1.0);
    if (j == rows - 1) return Vec3(0.0, 0.0, 1.0);
    double cv = spow(std::cos(v), s.n);
    return Vec3(cv * spow(std::cos(u), s.e), cv * spow(std::sin(u), s.e), spow(std::sin(v), s.n));
  };
  add_surface(part, segs, rows, false, f, [&](int j) { return j == 0 || j == rows - 1; });
  orient_outward(part);
  m.append(std::move(part));
}

bool in_loop(const std::vector<Vec2>& loop, const Vec2& q) {
  bool in = false;
  for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++)
    if ((loop[i].y > q.y) != (loop[j].y > q.y) &&
        q.x < (loop[j].x - loop[i].x) * (q.y - loop[i].y) / (loop[j].y - loop[i].y) + loop[i].x)
      in = !in;
  return in;
}

double loop_area(const std::vector<Vec2>& l) {
  double a = 0.0;
  for (size_t i = 0; i < l.size(); ++i) {
    const Vec2& p = l[i];
    const Vec2& q = l[(i + 1) % l.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

// Samples spline segments into continuous polylines (a new one wherever a
// segment does not start where the last one ended).
std::vector<std::vector<Vec2>> sample_runs(const std::vector<CubicSegment2>& segs, int steps) {
  std::vector<std::vector<Vec2>> runs;
  for (const CubicSegment2& s : segs) {
    Vec2 start = s.at(0.0);
    if (runs.empty() || glm::length(runs.back().back() - start) > 1e-9 * (1.0 + glm::length(start)))
      runs.push_back({start});
    for (int k = 1; k <= steps; ++k) runs.back().push_back(s.at(double(k) / double(steps)));
  }
  return runs;
}

// True when segments a-b and c-d cross at a point inside both (touching ends
// do not count).
bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (a == c || a == d || b == c || b == d) return false;
  auto orient = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
  };
  double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  return ((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0)) && o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0;
}

bool crosses_any(const Vec2& a, const Vec2& b, const std::vector<Vec2>& loop) {
  for (size_t i = 0; i < loop.size(); ++i)
    if (segments_cross(a, b, loop[i], loop[(i + 1) % loop.size()])) return true;
  return false;
}

// Joins hole loops (wound against `outer`) into `outer` by a bridge each, from
// the hole's vertex of largest x to the nearest outer vertex it sees, so that
// ear clipping fills the area between them (the bridge's ends are doubled).
std::vector<Vec2> bridge_holes(std::vector<Vec2> outer, std::vector<std::vector<Vec2>> holes) {
  auto max_x = [](const std::vector<Vec2>& l) {
    return size_t(std::max_element(l.begin(), l.end(), [](const Vec2& a, const Vec2& b) { return a.x < b.x; }) -
                  l.begin());
  };
  std::sort(holes.begin(), holes.end(), [&](const auto& a, const auto& b) { return a[max_x(a)].x > b[max_x(b)].x; });
  for (size_t k = 0; k < holes.size(); ++k) {
    const auto& h = holes[k];
    size_t hi = max_x(h);
    Vec2 hp = h[hi];
    std::vector<size_t> order(outer.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return glm::length(outer[a] - hp) < glm::length(outer[b] - hp); });
    size_t best = order.front();
    for (size_t i : order) {
      bool clear = !crosses_any(hp, outer[i], outer);
      for (size_t j = k; clear && j < holes.size(); ++j) clear = !crosses_any(hp, outer[i], holes[j]);
      if (clear) {
        best = i;
        break;
      }
    }
    std::vector<Vec2> merged(outer.begin(), outer.begin() + long(best) + 1);
    for (size_t i = 0; i <= h.size(); ++i) merged.push_back(h[(hi + i) % h.size()]);
    merged.insert(merged.end(), outer.begin() + long(best), outer.end());
    outer.swap(merged);
  }
  return outer;
}

bool self_intersects(const std::vector<Vec2>& l) {
  size_t n = l.size();
  if (n > 2000) return false;  // not checked (quadratic)
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      if (segments_cross(l[i], l[(i + 1) % n], l[j], l[(j + 1) % n])) return true;
    }
  return false;
}

// POV-Ray's polygon: sub-polygons (each closed by a copy of its first point)
// filled by the even-odd rule, so one inside another is a hole; an outline
// that crosses itself (a pentagram) is filled on a grid cut along it.
void tessellate_polygon(const PolygonDesc& p, int detail, TriMesh& m, std::string& note) {
  std::vector<std::vector<Vec3>> subs;
  for (size_t start = 0; start < p.points.size();) {
    size_t end = start + 1;
    while (end < p.points.size() && p.points[end] != p.points[start]) ++end;
    std::vector<Vec3> sub(p.points.begin() + long(start), p.points.begin() + long(std::min(end, p.points.size())));
    if (sub.size() >= 3) subs.push_back(std::move(sub));
    start = end + 1;
  }
  if (subs.empty()) throw Error("polygon needs at least three points");
  Vec3 n(0.0);  // Newell's normal of the first sub-polygon
  const auto& s0 = subs.front();
  for (size_t i = 0; i < s0.size(); ++i) {
    const Vec3& a = s0[i];
    const Vec3& b = s0[(i + 1) % s0.size()];
    n += Vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  if (!(glm::length(n) > 0.0)) throw Error("polygon points are collinear");
  n = glm::normalize(n);
  // In the plane's 2D frame: depths, windings, then each outer loop with its holes.
  Vec3 helper = std::abs(n.x) < 0.9 ? Vec3(1.0, 0.0, 0.0) : Vec3(0.0, 1.0, 0.0);
  Vec3 u = glm::normalize(glm::cross(helper, n)), v = glm::cross(n, u);
  double d = glm::dot(s0.front(), n);
  std::vector<std::vector<Vec2>> loops;
  bool crossing = false;
  for (const auto& sub : subs) {
    loops.emplace_back();
    for (const Vec3& q : sub) loops.back().push_back(Vec2(glm::dot(q, u), glm::dot(q, v)));
    crossing = crossing || self_intersects(loops.back());
  }
  if (crossing) {
    Vec2 lo(kInfinity), hi(-kInfinity);
    for (const auto& l : loops)
      for (const Vec2& q : l) {
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
      }
    int cells = std::min(1024, 64 * detail);
    TriMesh part;
    add_grid_face(part, u * lo.x + v * lo.y + n * d, u * (hi.x - lo.x), v * (hi.y - lo.y), cells);
    clip_mesh(part, [&](const Vec3& q) {
      Vec2 p2(glm::dot(q, u), glm::dot(q, v));
      bool in = false;
      for (const auto& l : loops) in = in != in_loop(l, p2);
      return in;
    });
    m.append(std::move(part));
    note = "polygon: its self-crossing outline filled on a " + std::to_string(cells) + " x " +
           std::to_string(cells) + " grid (corners rounded)";
    return;
  }
  if (subs.size() == 1) return add_flat(m, subs.front(), n);
  std::vector<int> depth(loops.size(), 0);
  for (size_t a = 0; a < loops.size(); ++a)
    for (size_t b = 0; b < loops.size(); ++b)
      if (a != b && in_loop(loops[b], loops[a].front())) ++depth[a];
  for (size_t a = 0; a < loops.size(); ++a)
    if ((loop_area(loops[a]) > 0.0) == (depth[a] % 2 == 1)) std::reverse(loops[a].begin(), loops[a].end());
  for (size_t a = 0; a < loops.size(); ++a) {
    if (depth[a] % 2 == 1) continue;
    std::vector<std::vector<Vec2>> inner;
    for (size_t b = 0; b < loops.size(); ++b)
      if (depth[b] == depth[a] + 1 && in_loop(loops[a], loops[b].front())) inner.push_back(loops[b]);
    std::vector<Vec3> pts;
    for (const Vec2& q : bridge_holes(loops[a], inner)) pts.push_back(u * q.x + v * q.y + n * d);
    add_flat(m, pts, n);
  }
}

void tessellate_prism(const PrismDesc& p, int detail, TriMesh& m) {
  int steps = p.spline == SplineKind::Linear ? 1 : 8 * detail;
  auto loops = sample_runs(prism_segments(p.spline, p.points), steps);
  for (auto& l : loops)
    if (l.size() > 1 && glm::length(l.back() - l.front()) <= 1e-9 * (1.0 + glm::length(l.front()))) l.pop_back();
  std::erase_if(loops, [](const std::vector<Vec2>& l) { return l.size() < 3; });
  double ylo = std::min(p.height1, p.height2), yhi = std::max(p.height1, p.height2);
  auto at = [&](const Vec2& q, double y) {
    return p.conic ? Vec3(q.x * y, y, q.y * y) : Vec3(q.x, y, q.y);
  };
  TriMesh part;
  std::vector<int> depth(loops.size(), 0);  // even-odd: loops inside an odd number of others are holes
  for (size_t li = 0; li < loops.size(); ++li)
    for (size_t o = 0; o < loops.size(); ++o)
      if (o != li && in_loop(loops[o], loops[li].front())) ++depth[li];
  for (size_t li = 0; li < loops.size(); ++li)
    if ((loop_area(loops[li]) > 0.0) == (depth[li] % 2 == 1)) std::reverse(loops[li].begin(), loops[li].end());
  for (size_t li = 0; li < loops.size(); ++li) {
    const auto& l = loops[li];
    bool hole = depth[li] % 2 == 1;
    size_t n = l.size();
    size_t first_v = part.positions.size(), first_i = part.indices.size();
    if (p.spline != SplineKind::Linear) {  // smooth sides: one shared ring, bottom then top
      for (size_t r = 0; r < n; ++r) part.positions.push_back(at(l[r], ylo));
      for (size_t r = 0; r < n; ++r) part.positions.push_back(at(l[r], yhi));
      for (size_t r = 0; r < n; ++r) {
        uint32_t b0 = uint32_t(first_v + r), b1 = uint32_t(first_v + (r + 1) % n);
        uint32_t t0 = b0 + uint32_t(n), t1 = b1 + uint32_t(n);
        add_triangle(part, b0, t1, b1);
        add_triangle(part, b0, t0, t1);
      }
      compute_normals(part, first_v, first_i);
    } else {  // flat sides: one quad of its own per edge
      for (size_t k = 0; k < n; ++k) {
        const Vec2& q0 = l[k];
        const Vec2& q1 = l[(k + 1) % n];
        uint32_t b = uint32_t(part.positions.size());
        part.positions.insert(part.positions.end(), {at(q0, ylo), at(q1, ylo), at(q1, yhi), at(q0, yhi)});
        size_t first = part.indices.size();
        add_triangle(part, b, b + 2, b + 1);
        add_triangle(part, b, b + 3, b + 2);
        compute_normals(part, b, first);
      }
    }
    if (p.open || hole) continue;
    std::vector<std::vector<Vec2>> inner;  // the holes directly inside this loop
    for (size_t o = 0; o < loops.size(); ++o)
      if (depth[o] == depth[li] + 1 && in_loop(l, loops[o].front())) inner.push_back(loops[o]);
    std::vector<Vec3> bottom, top;
    for (const Vec2& q : bridge_holes(l, inner)) {
      bottom.push_back(at(q, ylo));
      top.push_back(at(q, yhi));
    }
    add_flat(part, bottom, Vec3(0.0, -1.0, 0.0));
    add_flat(part, top, Vec3(0.0, 1.0, 0.0));
  }
  if (!p.open && signed_volume(part) < 0.0) part.flip();
  m.append(std::move(part));
}

void tessellate_lathe(const LatheDesc& l, int detail, int segs, TriMesh& m) {
  int steps = l.spline == SplineKind::Linear ? 1 : 8 * detail;
  TriMesh part;
  for (const auto& run : sample_runs(lathe_segments(l.spline, l.points), steps)) {
    Profile prof;
    for (const Vec2& q : run) prof.push_back(Vec2(std::abs(q.x), q.y));
    if (l.spline == SplineKind::Linear) {  // sharp corners: one band per segment
      for (size_t k = 0; k + 1 < prof.size(); ++k) revolve(part, {prof[k], prof[k + 1]}, segs);
    } else {
      revolve(part, prof, segs);
    }
  }
  orient_outward(part);
  m.append(std::move(part));
}

void tessellate_sor(const SorDesc& s, int detail, int segs, TriMesh& m) {
  const auto& p = s.points;
  if (p.size() < 4) throw Error("sor needs at least four points");
  Profile prof;
  int steps = 8 * detail;
  for (size_t i = 0; i + 3 < p.size(); ++i) {
    // r^2 as the cubic Hermite through (y1, r1^2), (y2, r2^2) with POV-Ray's slopes.
    double y1 = p[i + 1].y, y2 = p[i + 2].y, h = y2 - y1;
    if (std::abs(p[i + 2].y - p[i].y) < kEpsilon || std::abs(p[i + 3].y - p[i + 1].y) < kEpsilon || !(h > 0.0))
      throw Error("incorrect point in surface of revolution (heights must increase)");
    double k0 = p[i + 1].x * p[i + 1].x, k1 = p[i + 2].x * p[i + 2].x;
    double s0 = 2.0 * p[i + 1].x * (p[i + 2].x - p[i].x) / (p[i + 2].y - p[i].y);
    double s1 = 2.0 * p[i + 2].x * (p[i + 3].x - p[i + 1].x) / (p[i + 3].y - p[i + 1].y);
    for (int k = (i == 0 ? 0 : 1); k <= steps; ++k) {
      double t = double(k) / double(steps), t2 = t * t, t3 = t2 * t;
      double r2 = (2 * t3 - 3 * t2 + 1) * k0 + (t3 - 2 * t2 + t) * h * s0 + (-2 * t3 + 3 * t2) * k1 +
                  (t3 - t2) * h * s1;
      prof.push_back(Vec2(std::sqrt(std::max(0.0, r2)), y1 + t * h));
    }
  }
  TriMesh part;
  revolve(part, prof, segs);
  if (!s.open) {
    if (prof.front().x > 0.0) revolve(part, {{0.0, prof.front().y}, prof.front()}, segs);
    if (prof.back().x > 0.0) revolve(part, {prof.back(), {0.0, prof.back().y}}, segs);
  }
  m.append(std::move(part));
}

void tessellate_height_field(const HeightFieldDesc& hf, TriMesh& m) {
  int w = hf.width, d = hf.depth;
  if (w < 2 || d < 2 || hf.heights.size() != size_t(w) * size_t(d))
    throw Error("height_field needs at least 2 x 2 heights");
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
}

}  // namespace

void TriMesh::append(const TriMesh& o) {
  uint32_t base = uint32_t(positions.size());
  positions.insert(positions.end(), o.positions.begin(), o.positions.end());
  normals.insert(normals.end(), o.normals.begin(), o.normals.end());
  normals.resize(positions.size(), Vec3(0.0, 1.0, 0.0));
  for (uint32_t i : o.indices) indices.push_back(base + i);
}

void TriMesh::append(TriMesh&& o) {
  if (positions.empty() && indices.empty()) {
    *this = std::move(o);
    normals.resize(positions.size(), Vec3(0.0, 1.0, 0.0));
  } else {
    append(static_cast<const TriMesh&>(o));
  }
}

void TriMesh::transform(const Transform& t) {
  for (Vec3& p : positions) p = t.point(p);
  for (Vec3& n : normals) {
    Vec3 v = t.normal(n);
    double len = glm::length(v);
    n = len > 0.0 ? v / len : n;
  }
  if (glm::determinant(glm::dmat3(t.matrix())) < 0.0)
    for (size_t i = 0; i + 2 < indices.size(); i += 3) std::swap(indices[i + 1], indices[i + 2]);
}

void TriMesh::flip() {
  for (size_t i = 0; i + 2 < indices.size(); i += 3) std::swap(indices[i + 1], indices[i + 2]);
  for (Vec3& n : normals) n = -n;
}

void smooth_normals(TriMesh& m) { compute_normals(m, 0, 0); }

int circle_segments(int detail) { return std::clamp(32 * detail, 8, 4096); }

double signed_volume(const TriMesh& m) {
  double v = 0.0;
  for (size_t i = 0; i + 2 < m.indices.size(); i += 3)
    v += glm::dot(m.positions[m.indices[i]],
                  glm::cross(m.positions[m.indices[i + 1]], m.positions[m.indices[i + 2]]));
  return v / 6.0;
}

void triangulate_polygon(const std::vector<Vec3>& pts, const Vec3& normal, std::vector<uint32_t>& out) {
  size_t n = pts.size();
  if (n < 3) return;
  Vec3 nz = glm::normalize(normal);
  Vec3 helper = std::abs(nz.x) < 0.9 ? Vec3(1.0, 0.0, 0.0) : Vec3(0.0, 1.0, 0.0);
  Vec3 u = glm::normalize(glm::cross(helper, nz)), v = glm::cross(nz, u);  // u x v = nz
  std::vector<Vec2> q(n);
  for (size_t i = 0; i < n; ++i) q[i] = Vec2(glm::dot(pts[i], u), glm::dot(pts[i], v));
  std::vector<uint32_t> ring(n);
  for (size_t i = 0; i < n; ++i) ring[i] = uint32_t(i);
  if (loop_area(q) < 0.0) std::reverse(ring.begin(), ring.end());
  auto cross2 = [&](uint32_t a, uint32_t b, uint32_t c) {
    return (q[b].x - q[a].x) * (q[c].y - q[a].y) - (q[b].y - q[a].y) * (q[c].x - q[a].x);
  };
  if (n > 4096) {  // too big for ear clipping's quadratic cost: a fan
    for (size_t i = 1; i + 1 < n; ++i) out.insert(out.end(), {ring[0], ring[i], ring[i + 1]});
    return;
  }
  while (ring.size() > 3) {
    bool clipped = false;
    for (size_t i = 0; i < ring.size(); ++i) {
      uint32_t a = ring[(i + ring.size() - 1) % ring.size()], b = ring[i], c = ring[(i + 1) % ring.size()];
      if (cross2(a, b, c) <= 0.0) continue;  // reflex or flat corner
      bool empty = true;
      for (uint32_t o : ring) {
        if (o == a || o == b || o == c || q[o] == q[a] || q[o] == q[b] || q[o] == q[c]) continue;
        if (cross2(a, b, o) >= 0.0 && cross2(b, c, o) >= 0.0 && cross2(c, a, o) >= 0.0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.insert(out.end(), {a, b, c});
      ring.erase(ring.begin() + long(i));
      clipped = true;
      break;
    }
    if (!clipped) {  // degenerate (self-touching) outline: drop a corner
      uint32_t a = ring[ring.size() - 1], b = ring[0], c = ring[1];
      out.insert(out.end(), {a, b, c});
      ring.erase(ring.begin());
    }
  }
  out.insert(out.end(), {ring[0], ring[1], ring[2]});
}

bool tessellate_shape(const ShapeDesc& shape, const TessellateOptions& o, TriMesh& m, std::string& note) {
  int segs = circle_segments(o.detail);
  int fine = o.fine ? 16 * std::max(1, o.detail) : 1;  // splits of flat and straight parts
  auto positive = [](double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v)) throw Error(std::string(what) + " must be positive");
  };
  if (const auto* s = std::get_if<SphereDesc>(&shape)) {
    positive(s->radius, "sphere radius");
    int rows = segs / 2;
    Profile prof;
    for (int j = 0; j <= rows; ++j) {
      double th = kPi * double(j) / double(rows);
      double r = (j == 0 || j == rows) ? 0.0 : s->radius * std::sin(th);
      prof.push_back(Vec2(r, -s->radius * std::cos(th)));
    }
    append_moved(m, [&] { TriMesh p; revolve(p, prof, segs); return p; }(), Transform::translate(s->center));
  } else if (const auto* s = std::get_if<BoxDesc>(&shape)) {
    tessellate_box(*s, fine, m);
  } else if (const auto* s = std::get_if<CylinderDesc>(&shape)) {
    positive(s->radius, "cylinder radius");
    if (s->base == s->cap) throw Error("cylinder base and cap points coincide");
    tessellate_cone(s->base, s->radius, s->cap, s->radius, s->open, segs, fine, m);
  } else if (const auto* s = std::get_if<ConeDesc>(&shape)) {
    if (s->base == s->cap) throw Error("cone base and cap points coincide");
    if (s->base_radius < 0.0 || s->cap_radius < 0.0 || (s->base_radius == 0.0 && s->cap_radius == 0.0))
      throw Error("cone radii must be non-negative and not both zero");
    tessellate_cone(s->base, s->base_radius, s->cap, s->cap_radius, s->open, segs, fine, m);
  } else if (const auto* s = std::get_if<DiscDesc>(&shape)) {
    positive(s->radius, "disc radius");
    if (glm::length(s->normal) == 0.0) throw Error("disc normal must be non-zero");
    TriMesh part;
    revolve(part, refine({{s->radius, 0.0}, {std::max(0.0, s->hole_radius), 0.0}}, fine), segs);
    append_moved(m, std::move(part), frame_to(s->center, s->normal));
  } else if (const auto* s = std::get_if<TorusDesc>(&shape)) {
    positive(s->major, "torus major radius");
    positive(s->minor, "torus minor radius");
    int tube = std::max(8, segs / 2);
    Profile prof;
    for (int k = 0; k < tube; ++k) {
      double t = -kPi + 2.0 * kPi * double(k) / double(tube);
      prof.push_back(Vec2(s->major + s->minor * std::cos(t), s->minor * std::sin(t)));
    }
    revolve(m, prof, segs, true);
  } else if (const auto* s = std::get_if<PlaneDesc>(&shape)) {
    if (glm::length(s->normal) == 0.0) throw Error("plane normal must be non-zero");
    Vec3 n = glm::normalize(s->normal);
    double h = o.plane_half_size;
    Vec3 c = o.plane_center - n * (glm::dot(o.plane_center, n) - s->distance / glm::length(s->normal));
    int g = std::max(1, o.plane_grid);
    TriMesh part;
    for (int i = 0; i < g; ++i)
      for (int j = 0; j < g; ++j) {
        double x0 = -h + 2.0 * h * i / g, x1 = -h + 2.0 * h * (i + 1) / g;
        double z0 = -h + 2.0 * h * j / g, z1 = -h + 2.0 * h * (j + 1) / g;
        add_flat(part, {{x0, 0.0, z0}, {x0, 0.0, z1}, {x1, 0.0, z1}, {x1, 0.0, z0}}, Vec3(0.0, 1.0, 0.0));
      }
    append_moved(m, std::move(part), frame_to(c, n));
    char buf[64];
    std::snprintf(buf, sizeof buf, "plane: a finite square of half size %.4g", h);
    note = buf;
  } else if (const auto* s = std::get_if<TriangleDesc>(&shape)) {
    Vec3 n = glm::cross(s->p[1] - s->p[0], s->p[2] - s->p[0]);
    if (!(glm::length(n) > 0.0)) return note = "degenerate triangle skipped", false;
    uint32_t b = uint32_t(m.positions.size());
    m.positions.insert(m.positions.end(), {s->p[0], s->p[1], s->p[2]});
    m.normals.resize(m.positions.size(), glm::normalize(n));
    m.indices.insert(m.indices.end(), {b, b + 1, b + 2});
  } else if (const auto* s = std::get_if<SmoothTriangleDesc>(&shape)) {
    Vec3 fn = glm::cross(s->p[1] - s->p[0], s->p[2] - s->p[0]);
    if (!(glm::length(fn) > 0.0)) return note = "degenerate triangle skipped", false;
    uint32_t b = uint32_t(m.positions.size());
    for (int k = 0; k < 3; ++k) {
      m.positions.push_back(s->p[k]);
      double len = glm::length(s->n[k]);
      m.normals.push_back(len > 0.0 ? s->n[k] / len : glm::normalize(fn));
    }
    m.indices.insert(m.indices.end(), {b, b + 1, b + 2});
  } else if (const auto* s = std::get_if<PolygonDesc>(&shape)) {
    tessellate_polygon(*s, o.detail, m, note);
  } else if (const auto* s = std::get_if<PrismDesc>(&shape)) {
    tessellate_prism(*s, o.detail, m);
  } else if (const auto* s = std::get_if<LatheDesc>(&shape)) {
    tessellate_lathe(*s, o.detail, segs, m);
  } else if (const auto* s = std::get_if<SorDesc>(&shape)) {
    tessellate_sor(*s, o.detail, segs, m);
  } else if (const auto* s = std::get_if<SuperellipsoidDesc>(&shape)) {
    tessellate_superellipsoid(*s, segs, m);
  } else if (const auto* s = std::get_if<HeightFieldDesc>(&shape)) {
    tessellate_height_field(*s, m);
  } else if (const auto* s = std::get_if<BlobDesc>(&shape)) {
    std::vector<BlobComponent> parts;
    for (const BlobComponentDesc& c : s->components) parts.push_back({c.cylinder, c.a, c.b, c.radius, c.strength});
    Blob blob(parts, s->threshold);
    Bounds b = blob.bounds();
    if (!b.finite() || b.empty()) return note = "blob with no components skipped", false;
    Vec3 pad = 0.02 * (b.hi - b.lo) + Vec3(1e-9);
    polygonize([&](const Vec3& p) { return s->threshold - blob.field(p); }, Bounds{b.lo - pad, b.hi + pad},
               std::min(256, 48 * o.detail), m);
    note = "blob polygonized (marching tetrahedra)";
  } else if (const auto* s = std::get_if<QuadricDesc>(&shape)) {
    if (!o.region.finite() || o.region.empty()) return note = "quadric skipped (nothing bounds it)", false;
    Quadric q(s->square, s->mixed, s->linear, s->constant);
    polygonize([&](const Vec3& p) { return q.value(p); }, o.region, std::min(256, 64 * o.detail), m);
    note = "quadric polygonized within the scene's bounds";
  } else {
    note = "internal: shape kind handled by the caller";
    return false;
  }
  return true;
}

}  // namespace lucent
