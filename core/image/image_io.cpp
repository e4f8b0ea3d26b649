// Image file I/O. PNG goes through libpng in-process (png_codec.h); every
// other format through the OpenImageIO plugin, loaded on first use
// (oiio_plugin.h), so no process links OpenImageIO at start-up. Integer
// formats are quantised here, the way POV-Ray 3.7 does it, so the encoders
// only store the bytes they are given; writes go to a temporary file next to
// the target and are renamed over it at the end (temp_file.h).
#include "core/image/image_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <vector>

#include "core/image/decoded_image.h"
#include "core/image/oiio_plugin.h"
#include "core/image/png_codec.h"
#include "core/image/temp_file.h"

namespace lucent {

namespace {

namespace fs = std::filesystem;

enum class Storage { Encoded8, Encoded8Or16, LinearFloat, LinearRgbe };

struct FormatInfo {
  const char* ext;
  Storage storage;
  bool via_memory;  // encode into memory first (OIIO 2.4's TIFF writer breaks that way)
};

// What each known extension holds.
constexpr FormatInfo kFormats[] = {
    {".png", Storage::Encoded8Or16, true},   {".tif", Storage::Encoded8Or16, false},
    {".tiff", Storage::Encoded8Or16, false}, {".ppm", Storage::Encoded8Or16, true},
    {".pnm", Storage::Encoded8Or16, true},   {".jpg", Storage::Encoded8, true},
    {".jpeg", Storage::Encoded8, true},      {".bmp", Storage::Encoded8, true},
    {".tga", Storage::Encoded8, true},       {".exr", Storage::LinearFloat, true},
    {".hdr", Storage::LinearRgbe, true},
};

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

const FormatInfo* find_format(const std::string& path) {
  std::string ext = lower_extension(path);
  for (const FormatInfo& f : kFormats)
    if (ext == f.ext) return &f;
  return nullptr;
}

float finite_or_zero(float v) {
  return std::isfinite(v) ? v : 0.0f;
}

// Which channels of `img` go to the file: RGB, plus alpha when asked and possible.
int output_channels(const Image& img, bool want_alpha, bool format_has_alpha) {
  if (img.channels <= 2) return want_alpha && format_has_alpha && img.has_alpha() ? 2 : 1;
  return want_alpha && format_has_alpha ? 4 : 3;
}

// The value of output channel `c` at pixel `i` of `img`.
float source_value(const Image& img, size_t i, int c) {
  const float* p = img.pixels.data() + i * size_t(img.channels);
  if (img.channels <= 2) return c == 0 ? p[0] : (img.channels == 2 ? p[1] : 1.0f);
  if (c < 3) return p[c];
  return img.channels >= 4 ? p[3] : 1.0f;
}

bool is_alpha(int c, int nch) {
  return (nch == 4 && c == 3) || (nch == 2 && c == 1);
}

template <typename T>
std::vector<T> quantized_buffer(const Image& img, int nch, uint32_t max_value) {
  std::vector<T> out(img.pixel_count() * size_t(nch));
  for (size_t i = 0; i < img.pixel_count(); ++i)
    for (int c = 0; c < nch; ++c) {
      float v = finite_or_zero(source_value(img, i, c));
      if (!is_alpha(c, nch)) v = srgb_encode(v);
      out[i * size_t(nch) + size_t(c)] = T(quantize(v, max_value));
    }
  return out;
}

// Linear values; `limit` keeps them finite in the file (half floats top out at 65504).
std::vector<float> float_buffer(const Image& img, int nch, float limit) {
  std::vector<float> out(img.pixel_count() * size_t(nch));
  for (size_t i = 0; i < img.pixel_count(); ++i)
    for (int c = 0; c < nch; ++c)
      out[i * size_t(nch) + size_t(c)] =
          std::clamp(finite_or_zero(source_value(img, i, c)), -limit, limit);
  return out;
}


// The plugin's table, or a "cannot write" error naming the missing plugin.
const LucentOiioApi& plugin_for_writing(const std::string& path) {
  try {
    return oiio_plugin("for " + lower_extension(path) + " files");
  } catch (const Error& e) {
    throw Error("cannot write " + path + ": " + e.what());
  }
}

// Writes an already quantised PNG; `data` holds uint8_t or uint16_t values.
void write_png(const std::string& path, int width, int height, int nch, int bits,
               const void* data) {
  PngEncodeInput in;
  in.width = width;
  in.height = height;
  in.channels = nch;
  in.bits = bits;
  in.data8 = bits == 8 ? static_cast<const uint8_t*>(data) : nullptr;
  in.data16 = bits == 16 ? static_cast<const uint16_t*>(data) : nullptr;
  std::vector<unsigned char> encoded;
  try {
    encoded = png_encode(in);
  } catch (const Error& e) {
    throw Error("cannot write " + path + ": " + e.what());
  }
  TempFile temp(path);
  temp.write_all(encoded.data(), encoded.size());
  temp.commit();
}

// Writes through the plugin: into memory and then the file (checked writes)
// where the writer can, else straight into the temporary file, read back
// before it replaces anything.
void write_with_plugin(const std::string& path, const FormatInfo& format,
                       const LucentOiioApi& api, const LucentOiioEncode& enc) {
  TempFile temp(path);
  char err[1024] = "";
  bool in_memory = format.via_memory && api.supports(path.c_str(), "ioproxy") == 1;
  if (in_memory) {
    unsigned char* bytes = nullptr;
    size_t size = 0;
    if (!api.encode_memory(path.c_str(), &enc, &bytes, &size, err, sizeof(err)))
      temp.fail(err[0] ? err : "encoding failed");
    std::unique_ptr<unsigned char, void (*)(unsigned char*)> owned(bytes, api.free_bytes);
    temp.write_all(bytes, size);
  } else {
    temp.release_fd();
    if (!api.encode_file(temp.path().c_str(), &enc, err, sizeof(err)))
      temp.fail(err[0] ? err : "encoding failed");
    LucentOiioPixels check{};
    if (!api.decode_file(temp.path().c_str(), 1, nullptr, nullptr, &check, err, sizeof(err)))
      temp.fail(std::string("the written file does not read back (") + err + ")");
    api.free_pixels(&check);
  }
  temp.commit();
}

}  // namespace

float srgb_encode(float linear) {
  if (linear <= 0.0031308f) return linear * 12.92f;
  return 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

float srgb_decode(float encoded) {
  if (encoded < 0.04045f) return encoded / 12.92f;
  return std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

uint32_t quantize(float encoded, uint32_t max_value) {
  if (!(encoded > 0.0f)) return 0;  // also NaN
  float v = std::min(encoded, 1.0f);
  return uint32_t(std::floor(v * float(max_value) + 0.5f));
}

Image encode_srgb(const Image& linear) {
  Image out = linear;
  for (size_t i = 0; i < out.pixel_count(); ++i)
    for (int c = 0; c < out.channels; ++c) {
      float& v = out.pixels[i * size_t(out.channels) + size_t(c)];
      v = finite_or_zero(v);
      if (!is_alpha(c, out.channels)) v = srgb_encode(v);
    }
  return out;
}

bool is_writable_image_path(const std::string& path) {
  return find_format(path) != nullptr;
}

// The format of `path`, or the "unknown image format" error.
static const FormatInfo& format_for_writing(const std::string& path) {
  const FormatInfo* format = find_format(path);
  if (!format) {
    std::string ext = fs::path(path).extension().string();
    throw Error("cannot write " + path + ": unknown image format '" + ext +
                "' (use .png, .exr, .tif, .tiff, .jpg, .jpeg, .bmp, .tga, .ppm, .pnm or .hdr)");
  }
  return *format;
}

void check_image_writable(const std::string& path) {
  format_for_writing(path);
  if (lower_extension(path) != ".png") plugin_for_writing(path);
}

void write_image(const std::string& path, const Image& linear, const ImageWriteOptions& opts) {
  const FormatInfo* format = &format_for_writing(path);
  if (linear.empty() || linear.pixels.size() != linear.pixel_count() * size_t(linear.channels))
    throw Error("cannot write " + path + ": image is empty or malformed (" + linear.size_str() +
                ")");
  if (opts.bits != 8 && opts.bits != 16)
    throw Error("cannot write " + path + ": bits must be 8 or 16, not " +
                std::to_string(opts.bits));

  const bool png = lower_extension(path) == ".png";
  const LucentOiioApi* api = png ? nullptr : &plugin_for_writing(path);
  bool alpha_ok = format->storage != Storage::LinearRgbe &&
                  (png || api->supports(path.c_str(), "alpha") == 1);
  int nch = output_channels(linear, opts.alpha, alpha_ok);
  if (format->storage == Storage::LinearRgbe) nch = 3;
  if (nch == 1 && format->storage != Storage::Encoded8Or16)
    nch = 3;  // keep to RGB outside PNG/TIFF

  // Gray images widened to RGB above read their one value three times.
  Image widened;
  if (nch >= 3 && linear.channels <= 2) widened = linear.to_rgba();
  const Image& src = widened.empty() ? linear : widened;

  int32_t file_type = LUCENT_OIIO_UINT8;
  if (format->storage == Storage::Encoded8Or16 && opts.bits == 16) file_type = LUCENT_OIIO_UINT16;
  if (format->storage == Storage::LinearFloat)
    file_type = opts.half_float ? LUCENT_OIIO_HALF : LUCENT_OIIO_FLOAT;
  if (format->storage == Storage::LinearRgbe) file_type = LUCENT_OIIO_FLOAT;
  const bool linear_data =
      format->storage == Storage::LinearFloat || format->storage == Storage::LinearRgbe;

  std::vector<uint8_t> data8;
  std::vector<uint16_t> data16;
  std::vector<float> dataf;
  const void* data = nullptr;
  int32_t data_type = LUCENT_OIIO_FLOAT;
  if (linear_data) {
    bool half = file_type == LUCENT_OIIO_HALF;
    dataf = float_buffer(src, nch, half ? 65504.0f : std::numeric_limits<float>::max());
    data = dataf.data();
  } else if (file_type == LUCENT_OIIO_UINT16) {
    data16 = quantized_buffer<uint16_t>(src, nch, 65535);
    data = data16.data();
    data_type = LUCENT_OIIO_UINT16;
  } else {
    data8 = quantized_buffer<uint8_t>(src, nch, 255);
    data = data8.data();
    data_type = LUCENT_OIIO_UINT8;
  }

  if (png) {
    write_png(path, src.width, src.height, nch, data_type == LUCENT_OIIO_UINT16 ? 16 : 8, data);
    return;
  }
  LucentOiioEncode enc{};
  enc.width = src.width;
  enc.height = src.height;
  enc.channels = nch;
  enc.data_type = data_type;
  enc.file_type = file_type;
  enc.linear = linear_data ? 1 : 0;
  std::string ext = lower_extension(path);
  enc.quality = ext == ".jpg" || ext == ".jpeg" ? 95 : 0;
  enc.data = data;
  write_with_plugin(path, *format, *api, enc);
}

Image read_image(const std::string& path) {
  DecodedImage d = decode_image_file(path, true);  // values as stored, not premultiplied
  int nch = d.channels;
  // Which stored channel is alpha: the reader's, or the second of two (gray + alpha).
  int alpha = d.alpha_channel;
  if (alpha < 0 && nch == 2) alpha = 1;
  if (alpha < 0 && nch >= 4) alpha = 3;

  Image img(d.width, d.height, 4);
  for (size_t i = 0; i < img.pixel_count(); ++i) {
    size_t s = i * size_t(nch);
    float* dst = img.pixels.data() + i * 4;
    if (nch < 3) {
      dst[0] = dst[1] = dst[2] = d.normalized(s);
    } else {
      dst[0] = d.normalized(s);
      dst[1] = d.normalized(s + 1);
      dst[2] = d.normalized(s + 2);
    }
    dst[3] = alpha >= 0 && alpha < nch ? d.normalized(s + size_t(alpha)) : 1.0f;
  }
  return img;
}

}  // namespace lucent
