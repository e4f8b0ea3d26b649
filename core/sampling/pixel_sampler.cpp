// Pixel sampling for one render block: centre samples (POV-Ray -A), POV-Ray
// 3.7's adaptive supersampling methods 1 and 2, and stratified jittered
// sampling.
//
// Facts about POV-Ray 3.7 method 1 (read from its tracetask.cpp, tracepixel.cpp,
// view.cpp and colourspace.*; written here in our own words):
//
// Coordinates. POV-Ray samples at (px, py) where pixel (i, j) is the integer
//   point (i, j), and its camera adds 0.5 to px and subtracts 0.5 from py
//   before using x0 = px'/W - 0.5 and y0 = ((H - 1) - py')/H - 0.5, which is
//   y0 = 0.5 - (py + 0.5)/H. Our cameras use x0 = fx/W - 0.5, y0 = 0.5 - fy/H,
//   so every POV-Ray sample (px, py) is our film position (px + 0.5, py + 0.5).
//
// Settings. Threshold is a float clipped to 0..1; depth n is clipped to 1..9;
//   jitter amount is a float clipped to 0..1 and is 0 under -J. Method 1
//   divides the jitter amount by n once, before rendering.
//
// Blocks. Render blocks are block_size squares (at least 4) tiled from the
//   top-left corner of the render area. Each block first traces the centres
//   of the row just above it (its own columns only, not the corner) and,
//   before each of its rows, the centre of the pixel just left of that row.
//   These frame samples are marked as "already supersampled", so they are
//   compared against but never supersampled; at the image's top and left
//   edges they are still traced, at the off-image positions. The block's
//   pixels are then visited in row-major order.
//
// Decisions. At pixel (x, y), after tracing its centre, its value is compared
//   with the current values of its left and top neighbours. "Current" matters:
//   a neighbour that has already been supersampled is compared through its
//   supersampled average, not its centre sample. Let L and T say whether the
//   left or top distance is >= threshold. Then the left neighbour is
//   supersampled if L and it is not marked yet, the top neighbour if T and it
//   is not marked yet, and the current pixel if L or T; each one supersampled
//   is marked. (So a pixel can also be supersampled later, as the left
//   neighbour of the next pixel or the top neighbour of the one below.)
//
// Distance. Each colour is encoded channel by channel as max(c, 0)^(1/gamma),
//   in float, with no clipping at 1; transmit and filter are left as they are.
//   The distance is |dr| + |dg| + |db| + |dtransmit| of the encoded colours.
//   With gamma <= 0, or 1/gamma within 0.01 of 1, there is no encoding at all.
//
// Supersampling. A pixel gets an n x n grid: step s = 1/n, offsets start at
//   -(0.5 - s/2) and grow by repeated addition of s while <= (0.5 - s/2) + 1e-10.
//   With jitter scale j = amount/n > 0, the sample at (px + ox, py + oy) moves
//   by j times POV-Ray's hash jitter of that unjittered position (see
//   pov_jitter.cpp). The grid samples are added to the centre sample (the
//   pixel's colour is float; sums are float) and the total is divided by n^2 + 1.
//
// Gamma. POV-Ray builds the antialias curve as x^(1/g) for +AG g and folds a
//   non-linear working gamma G (assumed_gamma) into it, giving x^(G/g); we
//   take the folded value as AaSettings::gamma = g / G.
//
// Statistics. POV-Ray's "Pixels" counts every centre trace, frame included;
//   "Samples" counts the grid samples; "Smpls/Pxl" is Samples / Pixels.
//
// Method 2 (+AM2). Every pixel corner (px - 0.5, py - 0.5) is traced once per
//   block, the block's last row and column of corners included. A pixel's
//   square, centred on (px, py) with half-size d = 0.5, is split while levels
//   remain (depth - 1 of them; depth 1 never splits) and any two of its four
//   corner colours are >= threshold apart (the distance above): the midpoints
//   of its left, top, right and bottom edges and its centre are traced, in
//   that order, unless this pixel already has them, and the four quarters are
//   treated alike. A square that is not split is the float average of its four
//   corners; a split one the average of its quarters. Jitter moves each such
//   sample (not the corners) by POV-Ray's hash jitter of its unjittered
//   position times amount / (2^depth + 1).
//
// Lucent's own modes. None traces each pixel centre (x + 0.5, y + 0.5), which
//   is exactly POV-Ray's -A. Stratified rounds spp up to n x n, puts one
//   sample in each of the n x n strata of a pixel at the stratum centre moved
//   by (u - 0.5) * jitter_amount strata, where u comes from a counter-based
//   hash of (seed, x, y, sample index), and box-averages them.

#include "core/sampling/pixel_sampler.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/error.h"
#include "core/sampling/pov_jitter.h"
#include "core/sampling/sampler_common.h"
#include "core/sampling/contrast_sampler.h"

namespace lucent {
using namespace sampler_detail;
namespace {

void check_block(const BlockRect& b, const Film& film) {
  if (b.x0 < 0 || b.y0 < 0 || b.x1 > film.width() || b.y1 > film.height()) {
    throw Error("pixel sampler: block [" + std::to_string(b.x0) + "," + std::to_string(b.x1) +
                ")x[" + std::to_string(b.y0) + "," + std::to_string(b.y1) + ") lies outside the " +
                std::to_string(film.width()) + "x" + std::to_string(film.height()) + " film");
  }
}

void render_centres(const BlockRect& b, const TraceSampleFn& trace, Film& film,
                    SamplerCounts& counts) {
  for (int y = b.y0; y < b.y1; ++y) {
    for (int x = b.x0; x < b.x1; ++x) {
      film.set(x, y, film_pixel(to_float(trace(x + 0.5, y + 0.5))));
      ++counts.camera_samples;
    }
  }
}

// One block of POV-Ray method 1. Cells cover the block plus the frame row
// above and column to the left; (x, y) are image pixel indices.
class AdaptiveBlock {
 public:
  AdaptiveBlock(const AaSettings& s, const BlockRect& b, const TraceSampleFn& trace,
                SamplerCounts& counts)
      : block_(b),
        trace_(trace),
        counts_(counts),
        curve_(s.gamma),
        threshold_(double(std::clamp(static_cast<float>(s.threshold), 0.0f, 1.0f))),
        depth_(std::clamp(s.depth, 1, 9)),
        stride_(b.x1 - b.x0 + 1),
        colour_(size_t(stride_) * (b.y1 - b.y0 + 1)),
        marked_(colour_.size(), 0) {
    const float amount =
        s.jitter ? std::clamp(static_cast<float>(s.jitter_amount), 0.0f, 1.0f) : 0.0f;
    jitter_scale_ = double(amount) / double(depth_);
  }

  void render(Film& film) {
    for (int x = block_.x0; x < block_.x1; ++x) trace_frame(x, block_.y0 - 1);
    for (int y = block_.y0; y < block_.y1; ++y) {
      trace_frame(block_.x0 - 1, y);
      for (int x = block_.x0; x < block_.x1; ++x) visit(x, y);
    }
    for (int y = block_.y0; y < block_.y1; ++y)
      for (int x = block_.x0; x < block_.x1; ++x) film.set(x, y, film_pixel(cell(x, y)));
  }

 private:
  size_t index(int x, int y) const {
    return size_t(y - block_.y0 + 1) * stride_ + size_t(x - block_.x0 + 1);
  }
  glm::vec4& cell(int x, int y) { return colour_[index(x, y)]; }
  bool marked(int x, int y) const { return marked_[index(x, y)] != 0; }
  void mark(int x, int y) { marked_[index(x, y)] = 1; }

  glm::vec4 trace_at(double px, double py) {
    ++counts_.camera_samples;
    return to_float(trace_(px + 0.5, py + 0.5));
  }

  void trace_frame(int x, int y) {
    cell(x, y) = trace_at(x, y);
    mark(x, y);  // never supersampled: it belongs to a neighbouring block
  }

  void visit(int x, int y) {
    cell(x, y) = trace_at(x, y);
    const glm::vec4 here = curve_.encode(cell(x, y));
    const bool left_differs = colour_distance(curve_.encode(cell(x - 1, y)), here) >= threshold_;
    const bool top_differs = colour_distance(curve_.encode(cell(x, y - 1)), here) >= threshold_;
    if (left_differs && !marked(x - 1, y)) supersample(x - 1, y);
    if (top_differs && !marked(x, y - 1)) supersample(x, y - 1);
    if (left_differs || top_differs) supersample(x, y);
  }

  // Adds the n x n grid to the pixel's centre sample and averages.
  void supersample(int x, int y) {
    const double step = 1.0 / double(depth_);
    const double range = 0.5 - step * 0.5;
    glm::vec4& sum = cell(x, y);
    for (double oy = -range; oy <= range + 1e-10; oy += step) {
      for (double ox = -range; ox <= range + 1e-10; ox += step) {
        const double px = x + ox;
        const double py = y + oy;
        glm::vec4 sample;
        if (jitter_scale_ > 0.0) {
          const Vec2 j = pov_jitter_2d(px, py);
          sample = trace_at(px + j.x * jitter_scale_, py + j.y * jitter_scale_);
        } else {
          sample = trace_at(px, py);
        }
        sum += sample;
        ++counts_.aa_samples;
      }
    }
    const double divisor = double(depth_ * depth_ + 1);
    sum = glm::vec4(glm::dvec4(sum) / divisor);
    mark(x, y);
    ++counts_.supersampled_pixels;
  }

  BlockRect block_;
  const TraceSampleFn& trace_;
  SamplerCounts& counts_;
  AaGammaCurve curve_;
  double threshold_;
  int depth_;
  double jitter_scale_ = 0.0;
  int stride_;
  std::vector<glm::vec4> colour_;
  std::vector<uint8_t> marked_;
};

// One block of POV-Ray method 2. Every pixel corner is traced first (the
// block's (w+1) x (h+1) corners, shared by neighbouring pixels); each pixel
// then subdivides its square recursively while any two of a square's four
// corners differ, down to depth - 1 levels, tracing the edge midpoints and
// the centre it still lacks. Sub-samples are kept per pixel only.
class AdaptiveBlockM2 {
 public:
  AdaptiveBlockM2(const AaSettings& s, const BlockRect& b, const TraceSampleFn& trace,
                  SamplerCounts& counts)
      : block_(b),
        trace_(trace),
        counts_(counts),
        curve_(s.gamma),
        threshold_(double(std::clamp(static_cast<float>(s.threshold), 0.0f, 1.0f))),
        depth_(std::clamp(s.depth, 1, 9)),
        sub_(1 << depth_),
        stride_(b.x1 - b.x0 + 1),
        corners_(size_t(stride_) * size_t(b.y1 - b.y0 + 1)),
        corners_encoded_(corners_.size()),
        buffer_(size_t(sub_ + 1) * size_t(sub_ + 1)),
        encoded_(buffer_.size()),
        sampled_(buffer_.size(), 0) {
    const float amount =
        s.jitter ? std::clamp(static_cast<float>(s.jitter_amount), 0.0f, 1.0f) : 0.0f;
    jitter_scale_ = double(amount) / double(sub_ + 1);
  }

  void render(Film& film) {
    for (int y = block_.y0; y <= block_.y1; ++y)
      for (int x = block_.x0; x <= block_.x1; ++x) {
        corner(x, y) = trace_at(x - 0.5, y - 0.5);
        corners_encoded_[corner_index(x, y)] = curve_.encode(corner(x, y));
      }
    for (int y = block_.y0; y < block_.y1; ++y) {
      for (int x = block_.x0; x < block_.x1; ++x) {
        std::fill(sampled_.begin(), sampled_.end(), uint8_t(0));
        set_corner(0, 0, x, y);
        set_corner(0, sub_, x, y + 1);
        set_corner(sub_, 0, x + 1, y);
        set_corner(sub_, sub_, x + 1, y + 1);
        const uint64_t before = counts_.aa_samples;
        glm::vec4 c = subdivide(x, y, 0.5, 0, 0, sub_, depth_ - 1);
        if (counts_.aa_samples != before) ++counts_.supersampled_pixels;
        film.set(x, y, film_pixel(c));
      }
    }
  }

 private:
  size_t corner_index(int x, int y) const {
    return size_t(y - block_.y0) * size_t(stride_) + size_t(x - block_.x0);
  }
  glm::vec4& corner(int x, int y) { return corners_[corner_index(x, y)]; }
  size_t at(int bx, int by) const { return size_t(by) * size_t(sub_ + 1) + size_t(bx); }
  // Each sample's gamma-encoded colour is computed once, when it is stored,
  // not again by every square that compares it (a pow per channel).
  void set(int bx, int by, const glm::vec4& c) {
    buffer_[at(bx, by)] = c;
    encoded_[at(bx, by)] = curve_.encode(c);
    sampled_[at(bx, by)] = 1;
  }
  void set_corner(int bx, int by, int x, int y) {
    buffer_[at(bx, by)] = corner(x, y);
    encoded_[at(bx, by)] = corners_encoded_[corner_index(x, y)];
    sampled_[at(bx, by)] = 1;
  }

  glm::vec4 trace_at(double px, double py) {
    ++counts_.camera_samples;
    return to_float(trace_(px + 0.5, py + 0.5));
  }

  // Traces buffer point (bx, by) at POV-Ray position (px, py) unless it has it.
  void fill(int bx, int by, double px, double py) {
    if (sampled_[at(bx, by)]) return;
    glm::vec4 c;
    if (jitter_scale_ > 0.0) {
      const Vec2 j = pov_jitter_2d(px, py);
      c = trace_at(px + j.x * jitter_scale_, py + j.y * jitter_scale_);
    } else {
      c = trace_at(px, py);
    }
    ++counts_.aa_samples;
    set(bx, by, c);
  }

  // The square centred on (x, y) with half-size d, whose corners are buffer
  // points (bx, by) .. (bx + step, by + step).
  glm::vec4 subdivide(double x, double y, double d, int bx, int by, int step, int level) {
    const glm::vec4 c00 = buffer_[at(bx, by)], c02 = buffer_[at(bx, by + step)];
    const glm::vec4 c20 = buffer_[at(bx + step, by)], c22 = buffer_[at(bx + step, by + step)];
    const glm::vec4 g00 = encoded_[at(bx, by)], g02 = encoded_[at(bx, by + step)];
    const glm::vec4 g20 = encoded_[at(bx + step, by)], g22 = encoded_[at(bx + step, by + step)];
    const bool differ = colour_distance(g00, g02) >= threshold_ || colour_distance(g00, g20) >= threshold_ ||
                        colour_distance(g00, g22) >= threshold_ || colour_distance(g02, g20) >= threshold_ ||
                        colour_distance(g02, g22) >= threshold_ || colour_distance(g20, g22) >= threshold_;
    if (level <= 0 || !differ) return glm::vec4(glm::dvec4(c00 + c02 + c20 + c22) / 4.0);
    const int half = step / 2;
    fill(bx, by + half, x - d, y);
    fill(bx + half, by, x, y - d);
    fill(bx + step, by + half, x + d, y);
    fill(bx + half, by + step, x, y + d);
    fill(bx + half, by + half, x, y);
    const double d2 = d * 0.5;
    const glm::vec4 a = subdivide(x - d2, y - d2, d2, bx, by, half, level - 1);
    const glm::vec4 b = subdivide(x - d2, y + d2, d2, bx, by + half, half, level - 1);
    const glm::vec4 c = subdivide(x + d2, y - d2, d2, bx + half, by, half, level - 1);
    const glm::vec4 e = subdivide(x + d2, y + d2, d2, bx + half, by + half, half, level - 1);
    return glm::vec4(glm::dvec4(a + b + c + e) / 4.0);
  }

  BlockRect block_;
  const TraceSampleFn& trace_;
  SamplerCounts& counts_;
  AaGammaCurve curve_;
  double threshold_;
  int depth_, sub_;
  double jitter_scale_ = 0.0;
  int stride_;
  std::vector<glm::vec4> corners_;
  std::vector<glm::vec4> corners_encoded_;  // curve_.encode of corners_
  std::vector<glm::vec4> buffer_;
  std::vector<glm::vec4> encoded_;  // curve_.encode of buffer_
  std::vector<uint8_t> sampled_;
};

int stratified_grid_size(int spp) {
  int n = 1;
  while (n * n < spp) ++n;
  return n;
}

void render_stratified(const AaSettings& s, const BlockRect& b, const TraceSampleFn& trace,
                       Film& film, SamplerCounts& counts) {
  const int n = stratified_grid_size(std::max(s.spp, 1));
  const double amount = std::clamp(s.jitter_amount, 0.0, 1.0);
  for (int y = b.y0; y < b.y1; ++y) {
    for (int x = b.x0; x < b.x1; ++x) {
      SampleColor sum(0.0);
      for (int sy = 0; sy < n; ++sy) {
        for (int sx = 0; sx < n; ++sx) {
          const Vec2 u = stratified_offset(s.seed, x, y, sy * n + sx);
          const double fx = x + (sx + 0.5 + (u.x - 0.5) * amount) / n;
          const double fy = y + (sy + 0.5 + (u.y - 0.5) * amount) / n;
          sum += trace(fx, fy);
        }
      }
      film.set(x, y, film_pixel(to_float(sum / double(n * n))));
      counts.camera_samples += uint64_t(n) * n;
      if (n > 1) ++counts.supersampled_pixels;
    }
  }
}

}  // namespace

std::vector<BlockRect> make_blocks(int width, int height, int block_size) {
  const int bs = std::max(block_size, 4);
  std::vector<BlockRect> blocks;
  for (int y = 0; y < height; y += bs)
    for (int x = 0; x < width; x += bs)
      blocks.push_back(BlockRect{x, y, std::min(x + bs, width), std::min(y + bs, height)});
  return blocks;
}

void render_block(const AaSettings& settings, const BlockRect& block, const TraceSampleFn& trace,
                  Film& film, SamplerCounts& counts) {
  if (block.x1 <= block.x0 || block.y1 <= block.y0) return;
  check_block(block, film);
  switch (settings.mode) {
    case AaSettings::Mode::None:
      render_centres(block, trace, film, counts);
      break;
    case AaSettings::Mode::Adaptive:
      if (settings.method == 2) AdaptiveBlockM2(settings, block, trace, counts).render(film);
      else AdaptiveBlock(settings, block, trace, counts).render(film);
      break;
    case AaSettings::Mode::Stratified:
      render_stratified(settings, block, trace, film, counts);
      break;
    case AaSettings::Mode::Contrast:
      render_contrast_block(settings, block, trace, film, counts);
      break;
  }
}

}  // namespace lucent
