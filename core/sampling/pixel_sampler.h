// Pixel sampling: which camera samples each pixel gets and how they combine.
// Modes: one sample at the pixel centre (POV-Ray -A); POV-Ray's adaptive
// supersampling method 1, with the same sample decisions as POV-Ray 3.7; and
// stratified N samples per pixel. Work is split into blocks (POV-Ray's render
// blocks) whose result does not depend on which thread renders them, so the
// image is identical for any thread count.
#pragma once

#include <cstdint>
#include <functional>

#include "core/math/types.h"
#include "core/sampling/film.h"

namespace lucent {

struct AaSettings {
  enum class Mode { None, Adaptive, Stratified };
  Mode mode = Mode::None;
  double threshold = 0.3;    // POV-Ray +A<t>
  int depth = 3;             // POV-Ray +R<n>, 1..9
  bool jitter = false;       // POV-Ray +J / -J
  double jitter_amount = 1.0;
  double gamma = 2.5;        // POV-Ray +AG<g>: colour distance on gamma-encoded values
  int spp = 1;               // Stratified: samples per pixel (rounded up to a square grid)
  uint64_t seed = 0;         // Stratified: the jitter seed
  int block_size = 32;       // POV-Ray +BS<n>
};

// A traced camera sample: linear rgb in xyz, transmit (background see-through) in w.
using SampleColor = Vec4;

// Traces one camera sample at continuous film position (fx, fy) in pixels:
// (0, 0) is the top-left corner of the image and pixel (x, y) has its centre at
// (x + 0.5, y + 0.5). Must be safe to call from several threads at once.
using TraceSampleFn = std::function<SampleColor(double fx, double fy)>;

struct BlockRect {
  int x0, y0, x1, y1;  // half-open: x0 <= x < x1, y0 <= y < y1
};

struct SamplerCounts {
  uint64_t camera_samples = 0;      // samples traced (all of them)
  uint64_t supersampled_pixels = 0;  // pixels that got more than the centre sample
};

// Renders one block into `film` (only pixels inside the block are written).
// The resulting pixels depend only on the settings, the image size and the
// block, never on the order blocks are rendered in.
void render_block(const AaSettings& settings, const BlockRect& block, const TraceSampleFn& trace,
                  Film& film, SamplerCounts& counts);

}  // namespace lucent
