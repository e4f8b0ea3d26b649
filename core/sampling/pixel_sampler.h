// Pixel sampling: which camera samples each pixel gets and how they combine.
// Modes: one sample at the pixel centre (POV-Ray -A); POV-Ray's adaptive
// supersampling method 1, with the same sample decisions as POV-Ray 3.7; and
// stratified N samples per pixel. Work is split into blocks (POV-Ray's render
// blocks) whose result does not depend on which thread renders them, so the
// image is identical for any thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/math/types.h"
#include "core/sampling/film.h"

namespace lucent {

struct AaSettings {
  // Contrast: Lucent's own adaptive sampler (contrast_sampler.h): centres,
  // then stratified rounds where a pixel differs from a neighbour by more
  // than `threshold`, until its samples agree; `depth` rounds at most.
  enum class Mode { None, Adaptive, Stratified, Contrast };
  Mode mode = Mode::None;
  int method = 1;          // Adaptive: POV-Ray +AM1 or +AM2
  double threshold = 0.3;  // POV-Ray +A<t>, clipped to 0..1
  int depth = 3;           // POV-Ray +R<n>, clipped to 1..9: an n x n grid per supersampled pixel
  bool jitter = false;     // POV-Ray +J / -J (Adaptive only)
  double jitter_amount = 1.0;  // POV-Ray +J<amount>, clipped to 0..1; Stratified uses it too
  // POV-Ray +AG<g>: colours are compared after encoding with x^(1/gamma). For a
  // scene whose assumed_gamma G is not 1, pass g / G (POV-Ray folds the two
  // curves into one power law). gamma <= 0 or within 1% of 1: no encoding.
  double gamma = 2.5;
  int spp = 1;          // Stratified: samples per pixel (rounded up to a square grid)
  uint64_t seed = 0;    // Stratified: the jitter seed
  int block_size = 32;  // POV-Ray +BS<n>: the size make_blocks() uses
};

// A traced camera sample: linear rgb in xyz, transmit (background see-through) in w.
using SampleColor = Vec4;

// Traces one camera sample at continuous film position (fx, fy) in pixels:
// (0, 0) is the top-left corner of the image and pixel (x, y) has its centre at
// (x + 0.5, y + 0.5). Must be safe to call from several threads at once.
// Adaptive mode also asks for the centres of the pixels just outside the image
// (fx or fy = -0.5), because POV-Ray traces the row above and the column left
// of every block, including the blocks on the image's top and left edges.
using TraceSampleFn = std::function<SampleColor(double fx, double fy)>;

struct BlockRect {
  int x0, y0, x1, y1;  // half-open: x0 <= x < x1, y0 <= y < y1
};

struct SamplerCounts {
  uint64_t camera_samples = 0;       // samples traced (all of them)
  uint64_t supersampled_pixels = 0;  // pixels that got more than the centre sample
  // Adaptive: the supersampling grid samples, POV-Ray's "Samples" statistic.
  // POV-Ray's "Pixels" is camera_samples - aa_samples (centre samples, counting
  // the re-traced row and column around each block); its "Smpls/Pxl" is the
  // ratio of the two. Zero in the other modes.
  uint64_t aa_samples = 0;

  SamplerCounts& operator+=(const SamplerCounts& o) {
    camera_samples += o.camera_samples;
    supersampled_pixels += o.supersampled_pixels;
    aa_samples += o.aa_samples;
    return *this;
  }
};

// POV-Ray's render blocks for a width x height image: block_size squares
// aligned at the top-left corner (the last column and row may be narrower), in
// row-major order. As in POV-Ray, block sizes below 4 are raised to 4.
std::vector<BlockRect> make_blocks(int width, int height, int block_size);

// Renders one block into `film` (only pixels inside the block are written).
// The block must lie inside the film (throws lucent::Error otherwise). Film
// pixels are (r, g, b, alpha = 1 - clamp(transmit, 0, 1)).
// The resulting pixels depend only on the settings, the image size and the
// block, never on the order blocks are rendered in.
void render_block(const AaSettings& settings, const BlockRect& block, const TraceSampleFn& trace,
                  Film& film, SamplerCounts& counts);

}  // namespace lucent
