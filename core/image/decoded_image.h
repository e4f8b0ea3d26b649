// Decoded image files: the pixels as the file stores them (8- or 16-bit
// integers, or floats), and the readers that produce them. PNG is decoded by
// libpng in-process (png_codec.h); every other format goes through the
// OpenImageIO plugin, loaded on first use (oiio_plugin.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace lucent {

struct DecodedImage {
  int width = 0;
  int height = 0;
  int channels = 0;
  int alpha_channel = -1;  // the channel holding alpha, -1: none
  // 8 or 16: integer values as stored, in `ints` (8 bits decoded with
  // `keep_bytes`: in `bytes`, one byte each); 32: floats, in `floats`.
  int bits = 8;
  std::vector<uint16_t> ints;
  std::vector<uint8_t> bytes;
  std::vector<float> floats;

  size_t value_count() const { return size_t(width) * size_t(height) * size_t(channels); }
  // Value `i` as a float; integers are normalised as OpenImageIO does it,
  // v * (1 / max) in single precision.
  float normalized(size_t i) const {
    if (bits == 32) return floats[i];
    if (bits == 8 && !bytes.empty()) return float(bytes[i]) * (1.0f / 255.0f);
    return float(ints[i]) * (bits == 8 ? 1.0f / 255.0f : 1.0f / 65535.0f);
  }
};

// Keeps the first `channels` channels of each pixel (in place; nothing
// happens when the image has no more than that).
void keep_channels(DecodedImage& img, int channels);

// All values as floats (normalized()), keeping the first `channels` channels
// of each pixel (at most the image's own count).
std::vector<float> normalized_pixels(const DecodedImage& img, int channels);

// Reads the first subimage of an image file. PNG (by signature or extension)
// is read with libpng and always straight; for other formats
// `unassociated_alpha` false keeps OpenImageIO's default (premultiplied).
// `keep_bytes`: 8-bit values go to `bytes` (textures keep them so) instead
// of being widened into `ints`.
// Throws lucent::Error ("cannot read <path>: <reason>").
DecodedImage decode_image_file(const std::string& path, bool unassociated_alpha = true,
                               bool keep_bytes = false);

// Decodes an encoded image held in memory; `ext` (".jpg") picks the reader
// when the bytes are not PNG. Throws lucent::Error with the bare reason.
DecodedImage decode_image_memory(const unsigned char* data, size_t size, const std::string& ext,
                                 bool unassociated_alpha = true, bool keep_bytes = false);

// True when `data` starts with the 8-byte PNG signature.
bool has_png_signature(const unsigned char* data, size_t size);

// What every decoder runs on a header before allocating its pixels: throws
// when a side is over kMaxTextureSide, and charges the memory budget for
// width x height x channels values of `bytes_per_value` each.
void check_decoded_size(uint64_t width, uint64_t height, uint64_t channels,
                        uint64_t bytes_per_value);

}  // namespace lucent
