// Film: the linear float RGBA image a render accumulates into. Row 0 is the
// top row (POV-Ray's order); image writers and the C ABI flip where needed.
#pragma once

#include <glm/glm.hpp>
#include <vector>

namespace lucent {

class Film {
 public:
  Film(int width, int height) : width_(width), height_(height), pixels_(size_t(width) * height) {}

  int width() const { return width_; }
  int height() const { return height_; }
  void set(int x, int y, const glm::vec4& rgba) { pixels_[size_t(y) * width_ + x] = rgba; }
  const glm::vec4& get(int x, int y) const { return pixels_[size_t(y) * width_ + x]; }
  const std::vector<glm::vec4>& pixels() const { return pixels_; }

 private:
  int width_;
  int height_;
  std::vector<glm::vec4> pixels_;
};

}  // namespace lucent
