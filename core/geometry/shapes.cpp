// The dispatch of shapes.h: std::visit over ShapeDesc into each shape
// module's overloads.
#include "core/geometry/shapes.h"

#include <algorithm>
#include <type_traits>
#include <variant>

#include "core/base/error.h"

namespace lucent {

namespace {

template <class D>
constexpr bool kHoldsObjects = std::is_same_v<D, CsgDesc> || std::is_same_v<D, MeshRefDesc>;

}  // namespace

std::unique_ptr<Shape> build_shape(const ShapeDesc& shape) {
  return std::visit(
      [](const auto& d) -> std::unique_ptr<Shape> {
        using D = std::decay_t<decltype(d)>;
        if constexpr (kHoldsObjects<D>) {
          throw Error("internal: CSG and mesh references are built by the scene builder");
        } else {
          return make_shape(d);
        }
      },
      shape);
}

bool tessellate_shape(const ShapeDesc& shape, const TessellateOptions& o, TriMesh& m,
                      std::string& note) {
  return std::visit(
      [&](const auto& d) -> bool {
        using D = std::decay_t<decltype(d)>;
        if constexpr (kHoldsObjects<D>) {
          note = "internal: shape kind handled by the caller";
          return false;
        } else {
          return tessellate(d, o, m, note);
        }
      },
      shape);
}

int shape_crossing_bound(const ShapeDesc& shape) {
  return std::visit(
      [](const auto& d) -> int {
        using D = std::decay_t<decltype(d)>;
        if constexpr (std::is_same_v<D, CsgDesc>) {
          int sum = 0;
          for (const ObjectDesc& c : d.children)
            sum = std::min(kUnknownCrossings, sum + shape_crossing_bound(c.shape));
          return sum;
        } else if constexpr (std::is_same_v<D, MeshRefDesc>) {
          return kUnknownCrossings;
        } else {
          return crossing_bound(d);
        }
      },
      shape);
}

}  // namespace lucent
