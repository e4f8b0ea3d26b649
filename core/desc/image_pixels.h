// ImagePixels: an image's interleaved values in the precision its source
// gave them (8-bit and 16-bit integers as stored, floats as floats), held in
// one immutable buffer that copies share. ImageDesc holds one; the textures
// and the environment built from it share the same buffer instead of
// converting it, so a 2048x2048 8-bit RGB image costs 12 MiB however many
// texture slots and scene snapshots use it.
//
// Half floats are not offered: their largest value (65504) clips the sun of
// many HDR skies, and their 11-bit mantissa would change the environment's
// importance-sampling weights; HDR maps are few per scene, so they stay float.
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <vector>

namespace lucent {

enum class PixelType : uint8_t { U8, U16, F32 };

class ImagePixels {
 public:
  ImagePixels() = default;
  // Takes the values over (no copy). Integers are normalised when read:
  // v * (1 / 255) or v * (1 / 65535) in single precision, as OpenImageIO does.
  ImagePixels(std::vector<uint8_t> values);   // NOLINT: a vector is its pixels
  ImagePixels(std::vector<uint16_t> values);  // NOLINT
  ImagePixels(std::vector<float> values);     // NOLINT
  ImagePixels(std::initializer_list<float> values);

  // Floats that are all exactly v / 255 for an integer v in 0..255 (bit for
  // bit, as an 8-bit image read as floats is) become U8, losing nothing;
  // other values stay F32.
  static ImagePixels narrowed(std::vector<float> values);

  PixelType type() const { return type_; }
  size_t size() const { return size_; }  // values (width * height * channels)
  bool empty() const { return size_ == 0; }
  size_t bytes() const;  // what the values take in memory
  // Value `i` normalised to a float (integers as above, floats as stored).
  float operator[](size_t i) const;

  // The stored values; null unless the type matches.
  const uint8_t* u8() const {
    return type_ == PixelType::U8 ? static_cast<const uint8_t*>(data_) : nullptr;
  }
  const uint16_t* u16() const {
    return type_ == PixelType::U16 ? static_cast<const uint16_t*>(data_) : nullptr;
  }
  const float* f32() const {
    return type_ == PixelType::F32 ? static_cast<const float*>(data_) : nullptr;
  }

  // True when both hold the very same buffer (a copy shares it).
  bool shares_buffer_with(const ImagePixels& other) const {
    return data_ != nullptr && data_ == other.data_;
  }

 private:
  template <class T>
  void adopt(std::vector<T>&& values, PixelType type);

  std::shared_ptr<const void> owner_;  // keeps the buffer alive
  const void* data_ = nullptr;
  size_t size_ = 0;
  PixelType type_ = PixelType::F32;
};

}  // namespace lucent
