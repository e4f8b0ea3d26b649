// clip_mesh: per-vertex classification, then each straddling triangle split
// into the one or two triangles of its kept part (see mesh_clip.h).
#include "core/mesh/mesh_clip.h"

#include <unordered_map>
#include <vector>

namespace lucent {

void clip_mesh(TriMesh& m, const std::function<bool(const Vec3&)>& keep, int iterations) {
  const size_t nv = m.positions.size();
  m.normals.resize(nv, Vec3(0.0, 1.0, 0.0));
  std::vector<char> kept(nv);
  for (size_t v = 0; v < nv; ++v) kept[v] = keep(m.positions[v]) ? 1 : 0;
  std::unordered_map<uint64_t, uint32_t> crossing;  // edge (kept, dropped) -> new vertex
  auto cross = [&](uint32_t in, uint32_t out) {
    uint64_t key = (uint64_t(in) << 32) | out;
    auto it = crossing.find(key);
    if (it != crossing.end()) return it->second;
    Vec3 a = m.positions[in], b = m.positions[out];
    double lo = 0.0, hi = 1.0;  // keep(a + lo (b - a)) holds, keep(a + hi (b - a)) does not
    for (int i = 0; i < iterations; ++i) {
      double mid = 0.5 * (lo + hi);
      (keep(a + (b - a) * mid) ? lo : hi) = mid;
    }
    double t = 0.5 * (lo + hi);
    Vec3 n = m.normals[in] * (1.0 - t) + m.normals[out] * t;
    double len = glm::length(n);
    uint32_t v = uint32_t(m.positions.size());
    m.positions.push_back(a + (b - a) * t);
    m.normals.push_back(len > 0.0 ? n / len : m.normals[in]);
    crossing.emplace(key, v);
    return v;
  };
  std::vector<uint32_t> out;
  out.reserve(m.indices.size());
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    uint32_t v[3] = {m.indices[t], m.indices[t + 1], m.indices[t + 2]};
    int count = kept[v[0]] + kept[v[1]] + kept[v[2]];
    if (count == 3) {
      out.insert(out.end(), v, v + 3);
      continue;
    }
    if (count == 0) continue;
    // Rotate (keeping the winding) so that v[0] is the odd one out.
    bool odd_kept = count == 1;
    while (bool(kept[v[0]]) != odd_kept) {
      uint32_t first = v[0];
      v[0] = v[1];
      v[1] = v[2];
      v[2] = first;
    }
    if (odd_kept) {  // only v[0] kept: the corner at v[0]
      uint32_t p1 = cross(v[0], v[1]), p2 = cross(v[0], v[2]);
      out.insert(out.end(), {v[0], p1, p2});
    } else {  // v[0] dropped: the quad v[1], v[2], then the crossings back to v[0]
      uint32_t p2 = cross(v[2], v[0]), p1 = cross(v[1], v[0]);
      out.insert(out.end(), {v[1], v[2], p2});
      out.insert(out.end(), {v[1], p2, p1});
    }
  }
  m.indices.swap(out);
}

}  // namespace lucent
