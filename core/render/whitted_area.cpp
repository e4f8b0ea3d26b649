// Area lights for the Whitted integrator, after POV-Ray 3.7's
// TraceAreaLightShadowRay / TraceAreaLightSubsetShadowRay and
// ComputeFullAreaDiffuseLight (facts re-derived, not copied):
// - The grid's four corners are shadow-tested (each grid point at most once
//   per shaded point); a region wider than one step is split into four
//   (halves rounded down and up, so they share the middle line when the span
//   is even) while the level is below `adaptive` (default 100: always) or any
//   two neighbouring corners differ by more than 0.1 (|dr|+|dg|+|db|). A
//   region's colour is the mean of its four corners' (or sub-regions').
// - Every shadow ray carries the light colour attenuated toward the centre.
// - `jitter` moves each grid point by up to half a step; here the offsets
//   come from a hash of the point, so renders repeat (POV-Ray's are random).
// - area_illumination: the shadowed colour, split evenly over the grid
//   points, lights the surface from each point's own direction with its own
//   spot and distance attenuation.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/render/whitted.h"

namespace lucent {

namespace {

constexpr double kEpsilon = 1e-10;

uint64_t mix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// A repeatable "random" number in [0, 1) for grid point (u, v) seen from p.
double hashed_uniform(const Vec3& p, int u, int v, int which) {
  uint64_t h = 0;
  for (int i = 0; i < 3; ++i) {
    uint64_t bits;
    std::memcpy(&bits, &p[i], sizeof bits);
    h = mix64(h ^ bits);
  }
  h = mix64(h ^ (uint64_t(uint32_t(u)) << 32 | uint32_t(v)));
  h = mix64(h ^ uint64_t(which));
  return double(h >> 11) * (1.0 / 9007199254740992.0);
}

double colour_distance(const Color& a, const Color& b) {
  return std::fabs(a.r - b.r) + std::fabs(a.g - b.g) + std::fabs(a.b - b.b);
}

// Grid coordinates of point (u, v), jittered when the light asks for it.
void grid_coords(const Light& light, const Vec3& p, int u, int v, double& ju, double& jv) {
  ju = double(u);
  jv = double(v);
  if (light.jitter()) {
    ju += hashed_uniform(p, u, v, 0) - 0.5;
    jv += hashed_uniform(p, u, v, 1) - 0.5;
  }
}

}  // namespace

Color WhittedIntegrator::area_shadow(const SurfacePoint& sp, const Ray& ray, const Light& light,
                                     const Color& color, const InteriorStack& interiors,
                                     RayCounters& c) const {
  const int n1 = light.size1(), n2 = light.size2();
  Vec3 axis1, axis2;
  light.area_axes(sp.point, axis1, axis2);
  // Per-thread scratch: a shading point must not cost two heap allocations.
  thread_local std::vector<Color> grid;
  thread_local std::vector<char> done;
  grid.resize(size_t(n1) * size_t(n2));
  done.assign(grid.size(), 0);

  auto corner = [&](int u, int v) -> Color {
    size_t i = size_t(u) * size_t(n2) + size_t(v);
    if (done[i]) return grid[i];
    double ju, jv;
    grid_coords(light, sp.point, u, v, ju, jv);
    LightSample ls = light.ray_to(sp.point, light.grid_offset(ju, jv, axis1, axis2));
    ls.color = color;
    grid[i] = shadow_filter(spawn_origin(sp, ls.direction, ray), ls, interiors, c);
    done[i] = 1;
    return grid[i];
  };

  // The mean colour of the region [u1, u2] x [v1, v2] at subdivision `level`.
  auto region = [&](auto& self, int u1, int v1, int u2, int v2, int level) -> Color {
    Color s[4] = {corner(u1, v1), corner(u2, v1), corner(u1, v2), corner(u2, v2)};
    if ((u2 - u1 > 1 || v2 - v1 > 1) &&
        (level < light.adaptive() || colour_distance(s[0], s[1]) > 0.1 ||
         colour_distance(s[1], s[3]) > 0.1 || colour_distance(s[3], s[2]) > 0.1 ||
         colour_distance(s[2], s[0]) > 0.1)) {
      int ul = (u1 + u2) / 2, uh = (u1 + u2 + 1) / 2;  // floor and ceil of the middle
      int vl = (v1 + v2) / 2, vh = (v1 + v2 + 1) / 2;
      s[0] = self(self, u1, v1, ul, vl, level + 1);
      s[1] = self(self, uh, v1, u2, vl, level + 1);
      s[2] = self(self, u1, vh, ul, v2, level + 1);
      s[3] = self(self, uh, vh, u2, v2, level + 1);
    }
    return (s[0] + s[1] + s[2] + s[3]) * 0.25;
  };
  return region(region, 0, 0, n1 - 1, n2 - 1, 0);
}

Color WhittedIntegrator::full_area_light(const SurfacePoint& sp, const TextureLayer& layer,
                                         const Vec3& n, const Ray& ray, const ColorFT& cp,
                                         double opacity, const Light& light, const Color& cl,
                                         bool double_illuminate, bool highlights) const {
  const int n1 = light.size1(), n2 = light.size2();
  const FinishDesc& f = layer.finish;
  Vec3 axis1, axis2;
  light.area_axes(sp.point, axis1, axis2);
  Color share = cl / double(n1 * n2);
  Color total(0.0);
  for (int v = 0; v < n2; ++v) {
    for (int u = 0; u < n1; ++u) {
      double ju, jv;
      grid_coords(light, sp.point, u, v, ju, jv);
      LightSample ls = light.ray_to(sp.point, light.grid_offset(ju, jv, axis1, axis2));
      Color lit = share * light.attenuation(ls.direction, ls.distance);
      bool backside = false;
      if (!double_illuminate && glm::dot(n, ls.direction) < kEpsilon) {
        if (f.diffuse_back == 0.0) continue;
        backside = true;
      }
      total += light_terms(layer, n, ray, cp, opacity, light, ls.direction, lit, backside,
                           highlights);
    }
  }
  return total;
}

}  // namespace lucent
