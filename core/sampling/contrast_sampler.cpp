// The contrast-driven adaptive sampler; see contrast_sampler.h.
#include "core/sampling/contrast_sampler.h"

#include <algorithm>
#include <vector>

#include "core/sampling/sampler_common.h"

namespace lucent {

using namespace sampler_detail;

namespace {

// Centres of the block and of the pixels in a one-pixel frame around it
// (those inside the image), as traced and as encoded for comparisons.
struct CentreGrid {
  int x0, y0, w, h;  // the frame's top-left pixel and size
  std::vector<glm::vec4> traced, encoded;

  const glm::vec4& enc(int x, int y) const { return encoded[size_t((y - y0) * w + (x - x0))]; }
  bool has(int x, int y) const { return x >= x0 && y >= y0 && x < x0 + w && y < y0 + h; }
};

// The largest colour distance from pixel (x, y) to one of its neighbours.
double neighbour_contrast(const CentreGrid& g, int x, int y) {
  double most = 0.0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if ((dx == 0 && dy == 0) || !g.has(x + dx, y + dy)) continue;
      most = std::max(most, colour_distance(g.enc(x, y), g.enc(x + dx, y + dy)));
    }
  return most;
}

// The estimated error of the mean of the samples, in the units of
// colour_distance: the sum over r, g, b and transmit of each channel's
// standard error (sample standard deviation / sqrt(count)).
double standard_error(const std::vector<glm::vec4>& samples) {
  const double n = double(samples.size());
  glm::dvec4 sum(0.0), sum2(0.0);
  for (const glm::vec4& e : samples) {
    glm::dvec4 d(e);
    sum += d;
    sum2 += d * d;
  }
  glm::dvec4 mean = sum / n;
  glm::dvec4 var = glm::max(sum2 / n - mean * mean, glm::dvec4(0.0)) * (n / (n - 1.0));
  return std::sqrt(var.x / n) + std::sqrt(var.y / n) + std::sqrt(var.z / n) + std::sqrt(var.w / n);
}

}  // namespace

void render_contrast_block(const AaSettings& s, const BlockRect& b, const TraceSampleFn& trace,
                           Film& film, SamplerCounts& counts) {
  const AaGammaCurve curve(s.gamma);
  const double threshold = std::clamp(s.threshold, 0.0, 1.0);
  const double amount = std::clamp(s.jitter_amount, 0.0, 1.0);
  const int rounds = std::clamp(s.depth, 1, 9) - 1;

  CentreGrid g;
  g.x0 = std::max(b.x0 - 1, 0);
  g.y0 = std::max(b.y0 - 1, 0);
  g.w = std::min(b.x1 + 1, film.width()) - g.x0;
  g.h = std::min(b.y1 + 1, film.height()) - g.y0;
  const size_t n = size_t(g.w) * size_t(g.h);
  g.traced.resize(n);
  g.encoded.resize(n);
  for (int y = g.y0; y < g.y0 + g.h; ++y)
    for (int x = g.x0; x < g.x0 + g.w; ++x) {
      const size_t i = size_t((y - g.y0) * g.w + (x - g.x0));
      g.traced[i] = to_float(trace(x + 0.5, y + 0.5));
      g.encoded[i] = curve.encode(g.traced[i]);
      ++counts.camera_samples;
    }

  std::vector<glm::vec4> encoded;  // this pixel's samples, encoded
  for (int y = b.y0; y < b.y1; ++y) {
    for (int x = b.x0; x < b.x1; ++x) {
      const glm::vec4 centre = g.traced[size_t((y - g.y0) * g.w + (x - g.x0))];
      const double contrast = neighbour_contrast(g, x, y);
      if (rounds == 0 || contrast <= threshold) {
        film.set(x, y, film_pixel(centre));
        continue;
      }
      ++counts.supersampled_pixels;
      SampleColor sum = SampleColor(centre);
      int taken = 1;
      encoded.assign(1, curve.encode(centre));
      int index = 0;  // the sample counter for stratified_offset, across rounds
      for (int round = 1; round <= rounds; ++round) {
        const int k = 1 << round;  // a k x k grid of strata
        for (int sy = 0; sy < k; ++sy)
          for (int sx = 0; sx < k; ++sx) {
            const Vec2 u = stratified_offset(s.seed, x, y, index++);
            const double fx = x + (sx + 0.5 + (u.x - 0.5) * amount) / k;
            const double fy = y + (sy + 0.5 + (u.y - 0.5) * amount) / k;
            const SampleColor c = trace(fx, fy);
            sum += c;
            encoded.push_back(curve.encode(to_float(c)));
          }
        taken += k * k;
        counts.camera_samples += uint64_t(k) * k;
        counts.aa_samples += uint64_t(k) * k;
        // Five samples that agree next to a strong edge may all have missed
        // a sliver of it: such a pixel takes a second round before it stops.
        const bool strong = contrast > 2.0 * threshold;
        if ((round >= 2 || !strong) && standard_error(encoded) <= 0.5 * threshold) break;
      }
      film.set(x, y, film_pixel(to_float(sum / double(taken))));
    }
  }
}

}  // namespace lucent
