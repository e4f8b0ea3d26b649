// PNG through libpng, in-process (no OpenImageIO): decoding as OpenImageIO's
// PNG reader presents files (palette expanded to RGB, gray below 8 bits
// expanded to 8, tRNS turned into an alpha channel, interlacing undone, 16-bit
// values native, no gamma applied, alpha straight) and encoding sRGB-labelled
// 8- or 16-bit files. libpng's longjmp errors are caught inside this module
// and come out as lucent::Error.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/image/decoded_image.h"

namespace lucent {

// Decodes a whole PNG file held in memory. Throws lucent::Error with the bare
// reason ("not a PNG file", "IHDR: CRC error", "truncated file", ...).
// `keep_bytes`: 8-bit values stay bytes (DecodedImage::bytes).
DecodedImage png_decode(const unsigned char* data, size_t size, bool keep_bytes = false);

struct PngEncodeInput {
  int width = 0;
  int height = 0;
  int channels = 0;  // 1 gray, 2 gray + alpha, 3 RGB, 4 RGBA
  int bits = 8;      // 8: `data8`; 16: `data16`
  const uint8_t* data8 = nullptr;
  const uint16_t* data16 = nullptr;
  // Write the sRGB chunk with its gAMA and cHRM companions (the values are
  // sRGB-encoded), as POV-Ray and OpenImageIO do.
  bool srgb = true;
  const char* software = "Lucent";  // a tEXt Software chunk; null: none
};

// Encodes into memory. Throws lucent::Error with the bare reason.
std::vector<unsigned char> png_encode(const PngEncodeInput& in);

}  // namespace lucent
