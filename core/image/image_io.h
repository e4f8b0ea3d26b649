// Reading and writing image files. PNG output is encoded the way POV-Ray 3.7
// encodes its default (File_Gamma = sRGB) output, value for value; writes are
// atomic (temporary file in the target's folder, then rename).
#pragma once

#include <cstdint>
#include <string>

#include "core/image/image.h"

namespace lucent {

struct ImageWriteOptions {
  // Bits per channel for integer formats that offer a choice (PNG, TIFF, PNM):
  // 8 or 16. Formats that only hold 8 bits (JPEG, BMP, TGA) ignore it.
  int bits = 8;
  // OpenEXR: half floats (true) or 32-bit floats (false).
  bool half_float = true;
  // Write the alpha channel, where the format can hold one. POV-Ray writes no
  // alpha unless +UA is given, so the default is RGB only.
  bool alpha = false;
};

// The sRGB transfer function as POV-Ray 3.7 evaluates it (single precision,
// linear segment up to and including 0.0031308). Not clipped.
float srgb_encode(float linear);
// Its inverse (linear segment below 0.04045).
float srgb_decode(float encoded);

// POV-Ray's quantiser: floor(clip(v, 0, 1) * max + 0.5) in single precision.
// NaN quantises to 0.
uint32_t quantize(float encoded, uint32_t max_value);

// sRGB-encodes the colour channels of a linear image (alpha stays linear),
// still as floats; non-finite values become 0. Values are not clipped.
Image encode_srgb(const Image& linear);

// Writes `linear` to `path`; the format follows the extension (case ignored):
//   .png                         8 or 16 bit, sRGB-encoded, sRGB + gAMA chunks
//   .tif .tiff .ppm .pnm         8 or 16 bit, sRGB-encoded
//   .jpg .jpeg .bmp .tga         8 bit, sRGB-encoded
//   .exr                         linear half or float, ZIP compressed
//   .hdr                         linear RGBE
// NaN and infinities are written as 0 (half floats clamp to +-65504). Throws lucent::Error
// ("cannot write <path>: <reason>") and leaves any existing file untouched.
void write_image(const std::string& path, const Image& linear, const ImageWriteOptions& opts = {});

// Reads the first subimage of any file OpenImageIO reads. Values come back as
// stored (no linearisation; integer formats normalised to 0..1, alpha not
// premultiplied), always as 4 channels: gray becomes RGB, missing alpha is 1.
// Throws lucent::Error ("cannot read <path>: <reason>").
Image read_image(const std::string& path);

// True when write_image knows the extension of `path`.
bool is_writable_image_path(const std::string& path);

// Throws the error write_image would throw for the format of `path` (an
// unknown extension, or the OpenImageIO plugin missing for a format other
// than PNG), so that a caller can fail before it spends a render.
void check_image_writable(const std::string& path);

}  // namespace lucent
