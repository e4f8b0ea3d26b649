// Plane outlines for flat caps and polygons (outline2d.h): point in loop,
// signed area, segment crossings, self-intersection and hole bridging.
#include "core/mesh/outline2d.h"

#include <algorithm>

namespace lucent {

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

std::vector<int> orient_by_nesting(std::vector<std::vector<Vec2>>& loops) {
  std::vector<int> depth(loops.size(), 0);
  for (size_t a = 0; a < loops.size(); ++a)
    for (size_t b = 0; b < loops.size(); ++b)
      if (a != b && in_loop(loops[b], loops[a].front())) ++depth[a];
  for (size_t a = 0; a < loops.size(); ++a)
    if ((loop_area(loops[a]) > 0.0) == (depth[a] % 2 == 1)) std::reverse(loops[a].begin(), loops[a].end());
  return depth;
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

}  // namespace lucent
