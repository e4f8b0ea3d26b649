// BoxHierarchy: a small static bounding-volume hierarchy over a list of boxes
// (a CSG node's children), so a ray or a point finds the boxes it meets in
// O(log n + k) instead of testing all n. Built once, read by any thread; a
// query allocates nothing once the caller's output vector has grown.
#pragma once

#include <cstdint>
#include <vector>

#include "core/math/bounds.h"
#include "core/math/ray.h"

namespace lucent {

class BoxHierarchy {
 public:
  BoxHierarchy() = default;
  // Boxes are indexed by their position in `boxes`; empty boxes are never
  // reported, infinite ones (along any axis) always are, by both queries.
  explicit BoxHierarchy(const std::vector<Bounds>& boxes);

  // Appends, in increasing order, the index of every box the segment
  // tmin..tmax of the ray meets (as ray_meets_bounds decides).
  void ray_query(const Ray& ray, double tmin, double tmax, std::vector<uint32_t>& out) const;
  // Appends, in increasing order, the index of every box that contains p
  // (closed boxes).
  void point_query(const Vec3& p, std::vector<uint32_t>& out) const;

  bool empty() const { return nodes_.empty() && always_.empty(); }

 private:
  struct Node {
    Bounds box;
    uint32_t first = 0;  // leaf: into order_; inner: index of the left child (right = left + 1)
    uint32_t count = 0;  // boxes in a leaf; 0 for an inner node
  };
  // Fills node `node` over order_[begin, end), appending its subtree.
  void build(uint32_t node, uint32_t begin, uint32_t end, const std::vector<Vec3>& centres);
  // Appends, in increasing order, every box index for which `meets(box)`
  // holds, descending only into nodes whose box it holds for.
  template <typename Meets>
  void collect(const Meets& meets, std::vector<uint32_t>& out) const;

  std::vector<Node> nodes_;
  std::vector<uint32_t> order_;   // box indices, grouped by leaf
  std::vector<Bounds> boxes_;     // by box index
  std::vector<uint32_t> always_;  // infinite boxes (reported by every query)
};

}  // namespace lucent
