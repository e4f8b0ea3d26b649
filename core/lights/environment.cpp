// Environment light: constant or equirectangular map, with importance sampling.
#include "core/lights/environment.h"

#include <algorithm>
#include <cmath>

namespace lucent {

namespace {

Color texel(const ImageDesc& im, int x, int y) {
  x = (x % im.width + im.width) % im.width;  // wraps around in u
  y = std::clamp(y, 0, im.height - 1);
  const size_t first = (size_t(y) * size_t(im.width) + size_t(x)) * size_t(im.channels);
  const ImagePixels& p = im.pixels;  // read in its own precision, as floats
  if (im.channels >= 3) return {p[first], p[first + 1], p[first + 2]};
  return Color(p[first]);
}
}  // namespace

Vec2 Environment::direction_to_uv(const Vec3& d) {
  double u = 0.5 + std::atan2(d.z, d.x) / (2.0 * kPi);
  double v = 0.5 - std::asin(std::clamp(d.y, -1.0, 1.0)) / kPi;
  return {u - std::floor(u), v};
}

Vec3 Environment::uv_to_direction(const Vec2& uv) {
  double phi = (uv.x - 0.5) * 2.0 * kPi;
  double theta = (0.5 - uv.y) * kPi;  // elevation
  double c = std::cos(theta);
  return {c * std::cos(phi), std::sin(theta), c * std::sin(phi)};
}

Environment::Environment(const EnvironmentDesc& desc, const ImageDesc* image)
    : scale_(desc.color * desc.strength), transform_(desc.transform) {
  if (!image || image->width < 1 || image->height < 1 || image->channels < 1 ||
      image->pixels.size() !=
          size_t(image->width) * size_t(image->height) * size_t(image->channels)) {
    power_ = luminance(scale_) * 4.0 * kPi;
    return;
  }
  image_ = std::make_unique<ImageDesc>(*image);  // shares the pixels
  // Weights at the texel centres, times sin(theta) for the solid angle.
  const int w = image_->width, h = image_->height;
  std::vector<double> weights(size_t(w) * size_t(h));
  double sum = 0.0;
  for (int y = 0; y < h; ++y) {
    double sin_theta = std::sin(kPi * (y + 0.5) / h);
    for (int x = 0; x < w; ++x) {
      double l = std::max(luminance(texel(*image_, x, y) * scale_), 0.0);
      weights[size_t(y) * size_t(w) + size_t(x)] = l * sin_theta;
      sum += l * sin_theta;
    }
  }
  // A floor keeps every direction samplable (bilinear lookups spread light
  // half a texel beyond the texel that holds it).
  double mean = sum / double(weights.size());
  for (double& wt : weights) wt += mean * 1e-3;
  distribution_ = Distribution2D(weights, w, h);
  power_ = mean * 2.0 * kPi * kPi;  // the integral of luminance over the sphere
}

Color Environment::lookup(const Vec2& uv) const {
  if (!image_) return scale_;
  const ImageDesc& im = *image_;
  double x = uv.x * im.width - 0.5, y = uv.y * im.height - 0.5;
  int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  double fx = x - x0, fy = y - y0;
  Color c = (1 - fx) * (1 - fy) * texel(im, x0, y0) + fx * (1 - fy) * texel(im, x0 + 1, y0) +
            (1 - fx) * fy * texel(im, x0, y0 + 1) + fx * fy * texel(im, x0 + 1, y0 + 1);
  return c * scale_;
}

Color Environment::radiance(const Vec3& world_dir) const {
  if (!image_) return scale_;
  Vec3 d = glm::normalize(transform_.inverse_vector(world_dir));
  return lookup(direction_to_uv(d));
}

Vec3 Environment::sample(const Vec2& u, double& pdf, Color& radiance) const {
  if (!image_) {  // uniform over the sphere
    double z = 1.0 - 2.0 * u.x, r = std::sqrt(std::max(0.0, 1.0 - z * z)), phi = 2.0 * kPi * u.y;
    pdf = 1.0 / (4.0 * kPi);
    radiance = scale_;
    return {r * std::cos(phi), z, r * std::sin(phi)};
  }
  double map_pdf;
  Vec2 uv = distribution_.sample(u, map_pdf);
  Vec3 local = uv_to_direction(uv);
  double sin_theta = std::sqrt(std::max(0.0, 1.0 - local.y * local.y));
  pdf = sin_theta > 0.0 ? map_pdf / (2.0 * kPi * kPi * sin_theta) : 0.0;
  radiance = lookup(uv);
  return glm::normalize(transform_.vector(local));
}

double Environment::pdf(const Vec3& world_dir) const {
  if (!image_) return 1.0 / (4.0 * kPi);
  Vec3 d = glm::normalize(transform_.inverse_vector(world_dir));
  double sin_theta = std::sqrt(std::max(0.0, 1.0 - d.y * d.y));
  if (sin_theta <= 0.0) return 0.0;
  return distribution_.pdf(direction_to_uv(d)) / (2.0 * kPi * kPi * sin_theta);
}

}  // namespace lucent
