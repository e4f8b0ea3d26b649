// BoxHierarchy: median-split build over the boxes' centres, and the ray and
// point queries (an explicit stack, no recursion, no allocation).
#include "core/geometry/box_hierarchy.h"

#include <algorithm>

#include "core/geometry/solid.h"

namespace lucent {

namespace {

constexpr uint32_t kLeafSize = 4;
constexpr int kStackSize = 64;  // a median split of < 2^32 boxes is at most 32 deep

}  // namespace

BoxHierarchy::BoxHierarchy(const std::vector<Bounds>& boxes) : boxes_(boxes) {
  std::vector<Vec3> centres(boxes.size());
  for (uint32_t i = 0; i < boxes.size(); ++i) {
    const Bounds& b = boxes[i];
    if (b.empty()) continue;
    if (!b.finite()) {
      always_.push_back(i);
      continue;
    }
    order_.push_back(i);
    centres[i] = (b.lo + b.hi) * 0.5;
  }
  if (order_.empty()) return;
  nodes_.reserve(2 * (order_.size() / kLeafSize + 1));
  nodes_.emplace_back();
  build(0, 0, uint32_t(order_.size()), centres);
}

void BoxHierarchy::build(uint32_t node, uint32_t begin, uint32_t end,
                         const std::vector<Vec3>& centres) {
  Bounds box, centre_box;
  for (uint32_t k = begin; k < end; ++k) {
    box.extend(boxes_[order_[k]]);
    centre_box.extend(centres[order_[k]]);
  }
  nodes_[node].box = box;
  if (end - begin <= kLeafSize) {
    nodes_[node].first = begin;
    nodes_[node].count = end - begin;
    return;
  }
  Vec3 extent = centre_box.hi - centre_box.lo;
  int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](uint32_t a, uint32_t b) { return centres[a][axis] < centres[b][axis]; });
  uint32_t left = uint32_t(nodes_.size());
  nodes_[node].first = left;
  nodes_[node].count = 0;
  nodes_.emplace_back();
  nodes_.emplace_back();
  build(left, begin, mid, centres);
  build(left + 1, mid, end, centres);
}

template <typename Meets>
void BoxHierarchy::collect(const Meets& meets, std::vector<uint32_t>& out) const {
  const size_t start = out.size();
  out.insert(out.end(), always_.begin(), always_.end());
  if (!nodes_.empty()) {
    uint32_t stack[kStackSize];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[stack[--top]];
      if (!meets(n.box)) continue;
      if (n.count == 0) {
        stack[top++] = n.first;
        stack[top++] = n.first + 1;
        continue;
      }
      for (uint32_t k = n.first; k < n.first + n.count; ++k)
        if (meets(boxes_[order_[k]])) out.push_back(order_[k]);
    }
  }
  std::sort(out.begin() + std::ptrdiff_t(start), out.end());
}

void BoxHierarchy::ray_query(const Ray& ray, double tmin, double tmax,
                             std::vector<uint32_t>& out) const {
  collect([&](const Bounds& b) { return ray_meets_bounds(b, ray, tmin, tmax); }, out);
}

void BoxHierarchy::point_query(const Vec3& p, std::vector<uint32_t>& out) const {
  collect([&](const Bounds& b) { return b.contains(p); }, out);
}

}  // namespace lucent
