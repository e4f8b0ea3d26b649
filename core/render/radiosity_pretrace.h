// POV-Ray 3.7's radiosity pretrace, made deterministic: the passes that fill
// the irradiance cache before the final render (radiosity_cache.h).
//
// As POV-Ray: the pretrace starts with one camera ray every pretrace_start x
// max(width, height) pixels and halves the spacing each pass down to
// pretrace_end x max(width, height) (at least one pixel); the rays sit on
// a grid common to the whole image, jittered by up to half the spacing (at
// most a pixel), and are traced per render block with low_error_factor
// scaling the error bound. A block whose pass met at least 9 rays and no
// radiosity query stops there; with nearest_count's second value (adaptive
// pretrace) a block is split into sub-blocks of at least 4x4 rays of the
// next pass, and a sub-block stops once its first-level queries reuse that
// many samples on average.
//
// Unlike POV-Ray, each pass runs in waves: the blocks, taken in an order
// that spreads every prefix evenly over the image (bit-reversed Morton
// order), in waves of 1, 1, 2, 4, 8, ... blocks. The blocks of a wave run in
// parallel, each reading the cache as it was at the start of the wave plus
// its own samples, and the wave's samples join the cache in block order
// afterwards. So the first blocks of the first pass fill the deeper bounces'
// cache (whose samples lie anywhere in the scene, not near the block) for
// all the rest, most blocks see their neighbours' samples, and the result
// does not depend on the thread count.
#pragma once

#include <atomic>
#include <functional>
#include <vector>

#include "core/render/radiosity_cache.h"
#include "core/render/ray_counters.h"
#include "core/sampling/pixel_sampler.h"

namespace lucent {

struct RadiosityPretraceStats {
  int passes = 0;
  uint64_t rays = 0;      // pretrace camera rays
  uint64_t gathered = 0;  // samples gathered
  uint64_t reused = 0;    // queries answered from the cache
};

// Traces the camera ray through film position (fx, fy) (pixels, as
// Camera::ray) with the given block state.
using RadiosityTraceFn =
    std::function<void(double fx, double fy, RadiosityTile& tile, RayCounters& counters)>;

// The waves of a pass: block indices, each wave in block order.
std::vector<std::vector<int>> radiosity_waves(const std::vector<BlockRect>& blocks, int block_size);

// The number of pretrace passes and the first and last spacing in pixels.
struct RadiosityPasses {
  int steps = 0;
  double start = 1.0, end = 1.0;
};
RadiosityPasses radiosity_passes(const RadiositySettings& rs, int width, int height);

// Fills `cache` by the pretrace passes over `blocks` (make_blocks with
// `block_size`). Runs its parallel loops in the caller's task arena; stops
// early when `cancel` is set.
RadiosityPretraceStats radiosity_pretrace(RadiosityCache& cache, int width, int height,
                                          const std::vector<BlockRect>& blocks, int block_size,
                                          const RadiosityTraceFn& trace, RayCounters& totals,
                                          const std::atomic<bool>* cancel);

// The final render in waves, as the pretrace passes: `render` draws block b
// with its state (pass 0), and each wave's new samples join the cache after
// it, so the blocks of later waves reuse them (POV-Ray's final render also
// adds samples where it finds none to reuse).
using RadiosityBlockFn = std::function<void(int block, RadiosityTile& tile)>;
RadiosityPretraceStats radiosity_final(RadiosityCache& cache, const std::vector<BlockRect>& blocks,
                                       int block_size, const RadiosityBlockFn& render,
                                       const std::atomic<bool>* cancel);

}  // namespace lucent
