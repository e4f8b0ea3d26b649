// The radiosity pretrace of radiosity_pretrace.h.
#include "core/render/radiosity_pretrace.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>

namespace lucent {

namespace {

// A number in [-1, 1) from a block, a pass and a ray index (the jitter).
double jitter_number(uint64_t pass, uint64_t serial, uint64_t index) {
  uint64_t x = pass * 0x9e3779b97f4a7c15ull ^
               (serial + 0x632be59bd9b4e019ull) * 0xbf58476d1ce4e5b9ull ^
               (index + 1) * 0x94d049bb133111ebull;
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  x ^= x >> 31;
  return double(x >> 11) * 0x1.0p-52 - 1.0;
}

struct SubBlock {
  int x, y;
};

// A block's progress through the passes (POV-Ray's RadiosityBlockInfo).
struct BlockState {
  bool done = false;
  int count_x = 1, count_y = 1;  // sub-blocks per side
  std::deque<SubBlock> incomplete{SubBlock{0, 0}};
};

// Interleaves the bits of x and y (x in the even bits).
uint32_t morton(uint32_t x, uint32_t y) {
  uint32_t m = 0;
  for (int i = 0; i < 16; ++i) m |= ((x >> i) & 1u) << (2 * i) | ((y >> i) & 1u) << (2 * i + 1);
  return m;
}

uint32_t reverse_bits(uint32_t v) {
  uint32_t r = 0;
  for (int i = 0; i < 32; ++i) r |= ((v >> i) & 1u) << (31 - i);
  return r;
}

}  // namespace

std::vector<std::vector<int>> radiosity_waves(const std::vector<BlockRect>& blocks,
                                              int block_size) {
  // The blocks in bit-reversed Morton order of their grid position: each
  // prefix of this order is spread evenly over the image.
  std::vector<std::pair<uint32_t, int>> order;
  for (size_t b = 0; b < blocks.size(); ++b) {
    uint32_t bx = uint32_t(blocks[b].x0 / block_size), by = uint32_t(blocks[b].y0 / block_size);
    order.push_back({reverse_bits(morton(bx, by)), int(b)});
  }
  std::sort(order.begin(), order.end());
  std::vector<std::vector<int>> waves;
  for (size_t first = 0, size = 1; first < order.size(); first += size, size = first) {
    waves.emplace_back();
    for (size_t i = first; i < std::min(order.size(), first + size); ++i)
      waves.back().push_back(order[i].second);
    std::sort(waves.back().begin(), waves.back().end());  // merged in block order
  }
  return waves;
}

RadiosityPasses radiosity_passes(const RadiositySettings& rs, int width, int height) {
  RadiosityPasses p;
  const double side = double(std::max(width, height));
  p.start = side * rs.pretrace_start;
  p.end = std::max(1.0, side * rs.pretrace_end);
  const double steps = std::floor(std::log(p.start / p.end) / std::log(2.0) + (1.0 - 1e-10)) + 1.0;
  p.steps = steps > 0.0 ? int(std::min(steps, 251.0)) : 0;
  if (p.steps == 251) p.start = p.end * std::ldexp(1.0, p.steps);
  return p;
}

RadiosityPretraceStats radiosity_pretrace(RadiosityCache& cache, int width, int height,
                                          const std::vector<BlockRect>& blocks, int block_size,
                                          const RadiosityTraceFn& trace, RayCounters& totals,
                                          const std::atomic<bool>* cancel) {
  RadiosityPretraceStats stats;
  const RadiosityPasses passes = radiosity_passes(cache.settings(), width, height);
  const int coverage = cache.settings().nearest_count_pretrace;
  std::vector<BlockState> state(blocks.size());
  const std::vector<std::vector<int>> waves = radiosity_waves(blocks, block_size);
  auto cancelled = [&] { return cancel && cancel->load(std::memory_order_relaxed); };

  for (int pass = 0; pass < passes.steps && !cancelled(); ++pass) {
    const double size = std::max(passes.start * std::ldexp(1.0, -pass), passes.end);
    const double next_size = std::max(passes.start * std::ldexp(1.0, -pass - 1), passes.end);
    const double jitter = std::min(1.0, size / 2.0);
    const double offset = (size - 1.0) / 2.0;
    ++stats.passes;

    for (size_t wave = 0; wave < waves.size() && !cancelled(); ++wave) {
      std::vector<int> members;
      for (int b : waves[wave])
        if (!state[size_t(b)].done) members.push_back(b);
      std::vector<std::unique_ptr<RadiosityTile>> tiles(members.size());
      std::vector<RayCounters> counters(members.size());
      std::vector<uint64_t> rays(members.size(), 0);

      tbb::parallel_for(
          tbb::blocked_range<size_t>(0, members.size(), 1),
          [&](const tbb::blocked_range<size_t>& range) {
            for (size_t m = range.begin(); m < range.end(); ++m) {
              if (cancelled()) return;
              const int serial = members[m];
              const BlockRect& rect = blocks[size_t(serial)];
              BlockState& bs = state[size_t(serial)];
              tiles[m] = std::make_unique<RadiosityTile>(cache, pass + 1, serial);
              RadiosityTile& tile = *tiles[m];
              const double left = rect.x0, top = rect.y0;
              const double w = rect.x1 - rect.x0, h = rect.y1 - rect.y0;
              const double start_x = std::ceil((left - 0.5) / size) * size;
              const double start_y = std::ceil((top - 0.5) / size) * size;
              // Sub-blocks for the next pass: as long as each keeps 4x4 rays.
              int divide_x = 1, divide_y = 1;
              if (coverage != 0) {
                double next_px = std::floor((w + next_size - 1.0) / next_size);
                double next_py = std::floor((h + next_size - 1.0) / next_size);
                divide_x = std::max(1, int(std::floor(next_px / double(bs.count_x * 4))));
                divide_y = std::max(1, int(std::floor(next_py / double(bs.count_y * 4))));
              }
              uint64_t index = 0;
              const size_t subs = bs.incomplete.size();
              for (size_t k = 0; k < subs; ++k) {
                SubBlock sub = bs.incomplete.front();
                bs.incomplete.pop_front();
                tile.top_queries = 0;
                tile.top_reuse = 0.0;
                int pixels = 0;
                const double sx0 = left + w * double(sub.x) / double(bs.count_x);
                const double sx1 = sx0 + w / double(bs.count_x);
                const double sy0 = top + h * double(sub.y) / double(bs.count_y);
                const double sy1 = sy0 + h / double(bs.count_y);
                for (int j = 0;; ++j) {
                  const double y = start_y + j * size;
                  if (!(y < sy1)) break;
                  if (y < sy0) continue;
                  for (int i = 0;; ++i) {
                    const double x = start_x + i * size;
                    if (!(x < sx1)) break;
                    if (x < sx0) continue;
                    const double jx =
                        jitter * jitter_number(uint64_t(pass), uint64_t(serial), index++);
                    const double jy =
                        jitter * jitter_number(uint64_t(pass), uint64_t(serial), index++);
                    // POV-Ray's pixel coordinates (x, y) are film position (x, y + 1).
                    trace(x + offset + jx, y + offset + jy + 1.0, tile, counters[m]);
                    ++pixels;
                  }
                }
                rays[m] += uint64_t(pixels);
                bool again;
                if (pixels < 9)
                  again = true;
                else if (tile.top_queries == 0)
                  again = false;
                else if (coverage != 0 &&
                         tile.top_reuse / double(tile.top_queries) >= double(coverage))
                  again = false;
                else
                  again = true;
                if (again)
                  for (int dy = 0; dy < divide_y; ++dy)
                    for (int dx = 0; dx < divide_x; ++dx)
                      bs.incomplete.push_back({sub.x * divide_x + dx, sub.y * divide_y + dy});
              }
              if (pass + 1 < passes.steps && !bs.incomplete.empty()) {
                bs.count_x *= divide_x;
                bs.count_y *= divide_y;
              } else {
                bs.done = true;
              }
            }
          });
      // The wave's samples join the cache in block order.
      for (size_t m = 0; m < members.size(); ++m) {
        // Pretrace camera rays are counted apart (POV-Ray's pixel statistics are the final
        // render's).
        RayCounters rc = counters[m];
        rc.camera = 0;
        totals += rc;
        stats.rays += rays[m];
        if (!tiles[m]) continue;
        for (const RadiositySample& s : tiles[m]->taken()) cache.add(s);
        stats.gathered += tiles[m]->gathered;
        stats.reused += tiles[m]->reused;
      }
    }
  }
  return stats;
}

RadiosityPretraceStats radiosity_final(RadiosityCache& cache, const std::vector<BlockRect>& blocks,
                                       int block_size, const RadiosityBlockFn& render,
                                       const std::atomic<bool>* cancel) {
  RadiosityPretraceStats stats;
  auto cancelled = [&] { return cancel && cancel->load(std::memory_order_relaxed); };
  for (const std::vector<int>& wave : radiosity_waves(blocks, block_size)) {
    if (cancelled()) break;
    std::vector<std::unique_ptr<RadiosityTile>> tiles(wave.size());
    tbb::parallel_for(tbb::blocked_range<size_t>(0, wave.size(), 1),
                      [&](const tbb::blocked_range<size_t>& range) {
                        for (size_t m = range.begin(); m < range.end(); ++m) {
                          if (cancelled()) return;
                          tiles[m] = std::make_unique<RadiosityTile>(cache, 0, wave[m]);
                          render(wave[m], *tiles[m]);
                        }
                      });
    for (const std::unique_ptr<RadiosityTile>& t : tiles) {
      if (!t) continue;
      for (const RadiositySample& s : t->taken()) cache.add(s);
      stats.gathered += t->gathered;
      stats.reused += t->reused;
    }
  }
  return stats;
}

}  // namespace lucent
