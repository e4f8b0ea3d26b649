// ImagePixels: shared, immutable image values in their source precision
// (see image_pixels.h).
#include "core/desc/image_pixels.h"

#include <cmath>
#include <cstring>

namespace lucent {

template <class T>
void ImagePixels::adopt(std::vector<T>&& values, PixelType type) {
  type_ = type;
  size_ = values.size();
  if (values.empty()) return;
  auto owned = std::make_shared<const std::vector<T>>(std::move(values));
  data_ = owned->data();
  owner_ = std::move(owned);
}

ImagePixels::ImagePixels(std::vector<uint8_t> values) {
  adopt(std::move(values), PixelType::U8);
}
ImagePixels::ImagePixels(std::vector<uint16_t> values) {
  adopt(std::move(values), PixelType::U16);
}
ImagePixels::ImagePixels(std::vector<float> values) {
  adopt(std::move(values), PixelType::F32);
}
ImagePixels::ImagePixels(std::initializer_list<float> values)
    : ImagePixels(std::vector<float>(values)) {}

ImagePixels ImagePixels::narrowed(std::vector<float> values) {
  std::vector<uint8_t> bytes(values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    float v = values[i];
    if (!(v >= 0.0f && v <= 1.0f)) return ImagePixels(std::move(values));
    auto k = uint8_t(std::lround(v * 255.0f));
    float back = float(k) * (1.0f / 255.0f);
    if (std::memcmp(&back, &v, sizeof(float)) != 0) return ImagePixels(std::move(values));
    bytes[i] = k;
  }
  return ImagePixels(std::move(bytes));
}

size_t ImagePixels::bytes() const {
  switch (type_) {
    case PixelType::U8:
      return size_;
    case PixelType::U16:
      return size_ * sizeof(uint16_t);
    case PixelType::F32:
    default:
      return size_ * sizeof(float);
  }
}

float ImagePixels::operator[](size_t i) const {
  switch (type_) {
    case PixelType::U8:
      return float(u8()[i]) * (1.0f / 255.0f);
    case PixelType::U16:
      return float(u16()[i]) * (1.0f / 65535.0f);
    case PixelType::F32:
    default:
      return f32()[i];
  }
}

}  // namespace lucent
