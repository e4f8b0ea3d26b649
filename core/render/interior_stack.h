// The interiors a ray is travelling through, innermost last, with POV-Ray
// 3.7's rules for which index-of-refraction ratio a crossing uses. An
// interior is identified by its object and material (CSG children that
// inherit their parent's material share its interior, as in POV-Ray).
#pragma once

#include "core/materials/material.h"

namespace lucent {

struct InteriorRef {
  int object = -1;
  const Material* material = nullptr;
  bool operator==(const InteriorRef& o) const { return object == o.object && material == o.material; }
  double ior() const { return material->interior.ior; }
};

class InteriorStack {
 public:
  static constexpr int kCapacity = 32;

  // Copies move only the entries in use: every traced ray copies its path's
  // stack, which is almost always empty or one or two deep.
  InteriorStack() {}
  InteriorStack(const InteriorStack& o) : size_(o.size_) {
    for (int i = 0; i < size_; ++i) items_[i] = o.items_[i];
  }
  InteriorStack& operator=(const InteriorStack& o) {
    size_ = o.size_;
    for (int i = 0; i < size_; ++i) items_[i] = o.items_[i];
    return *this;
  }

  bool empty() const { return size_ == 0; }
  int size() const { return size_; }
  const InteriorRef& back() const { return items_[size_ - 1]; }
  const InteriorRef& at(int i) const { return items_[i]; }
  bool contains(const InteriorRef& r) const {
    for (int i = 0; i < size_; ++i)
      if (items_[i] == r) return true;
    return false;
  }
  // Deeper nesting than kCapacity is ignored (the ray is treated as outside).
  void push(const InteriorRef& r) {
    if (size_ < kCapacity) items_[size_++] = r;
  }
  bool remove(const InteriorRef& r) {
    for (int i = size_ - 1; i >= 0; --i) {
      if (items_[i] == r) {
        for (int j = i; j + 1 < size_; ++j) items_[j] = items_[j + 1];
        --size_;
        return true;
      }
    }
    return false;
  }

  // Crossing the surface of `r`: updates the stack and returns the relative
  // IOR n_from / n_to. Nested objects count as outside their container, and
  // an overlap belongs to the object entered last (POV-Ray's rules).
  double cross(const InteriorRef& r) {
    if (empty()) {
      push(r);
      return 1.0 / r.ior();
    }
    if (back() == r) {
      remove(r);
      return empty() ? r.ior() : r.ior() / back().ior();
    }
    if (remove(r)) return 1.0;
    double from = back().ior();
    push(r);
    return from / r.ior();
  }

  // The IOR ratio POV-Ray's fresnel reflection uses at a crossing of `r`
  // (its ComputeRelativeIOR, which differs from the refraction ratio above).
  double fresnel_ior(const InteriorRef& r) const {
    if (empty()) return r.ior();
    if (contains(r)) return size_ == 1 ? 1.0 / r.ior() : back().ior() / r.ior();
    return r.ior() / back().ior();
  }

 private:
  int size_ = 0;
  // Only items_[0, size_) is ever read; the rest stays unconstructed (a
  // union member), so a new stack costs one store.
  union {
    InteriorRef items_[kCapacity];
  };
};

}  // namespace lucent
