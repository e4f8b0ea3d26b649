// Decoding image files and in-memory images: PNG with libpng (png_codec.h),
// everything else through the lazily loaded OpenImageIO plugin (oiio_plugin.h).
#include "core/image/decoded_image.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>

#include "core/base/error.h"
#include "core/base/input_files.h"
#include "core/base/limits.h"
#include "core/base/memory_budget.h"
#include "core/image/oiio_plugin.h"
#include "core/image/png_codec.h"

namespace lucent {

namespace {

namespace fs = std::filesystem;

std::string lower_ext(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

std::string needed_for(const std::string& ext) {
  return ext.empty() || ext == "*" ? std::string("for image formats other than PNG")
                     : "for " + ext + " files";
}

// The size check a plugin decoder runs on the header before allocating
// (LucentOiioCheck): the side limit and the memory budget. The error is kept
// whole (a MemoryLimitError stays one) and rethrown once the plugin returns.
struct HeaderCheck {
  std::exception_ptr refused;
};

// What is charged per value: the plugin's buffer and adopt()'s copy of it.
int check_header(void* ctx, int32_t width, int32_t height, int32_t channels, int32_t type, char* err,
                 size_t err_size) {
  try {
    check_decoded_size(uint64_t(std::max(width, 0)), uint64_t(std::max(height, 0)),
                       uint64_t(std::max(channels, 0)), type == LUCENT_OIIO_FLOAT ? 4 + 4 : 2 + 2);
    return 1;
  } catch (...) {
    static_cast<HeaderCheck*>(ctx)->refused = std::current_exception();
    if (err && err_size) std::snprintf(err, err_size, "refused by its size check");
    return 0;
  }
}

// Rethrows what check_header refused, its message after `prefix`.
void rethrow_refusal(const HeaderCheck& check, const std::string& prefix) {
  try {
    std::rethrow_exception(check.refused);
  } catch (const MemoryLimitError& e) {
    throw MemoryLimitError(prefix + e.what());
  } catch (const Error& e) {
    throw Error(prefix + e.what());
  }
}

// Takes the plugin's pixels over into a DecodedImage and releases them (their
// size was checked and charged by check_header).
DecodedImage adopt(const LucentOiioApi& api, LucentOiioPixels& px, bool keep_bytes) {
  struct Release {
    const LucentOiioApi& api;
    LucentOiioPixels& px;
    ~Release() { api.free_pixels(&px); }
  } release{api, px};
  DecodedImage img;
  img.width = px.width;
  img.height = px.height;
  img.channels = px.channels;
  img.alpha_channel = px.alpha_channel < px.channels ? px.alpha_channel : -1;
  size_t n = img.value_count();
  if (px.type == LUCENT_OIIO_UINT8) {
    img.bits = 8;
    const auto* p = static_cast<const uint8_t*>(px.data);
    if (keep_bytes)
      img.bytes.assign(p, p + n);
    else
      img.ints.assign(p, p + n);
  } else if (px.type == LUCENT_OIIO_UINT16) {
    img.bits = 16;
    const auto* p = static_cast<const uint16_t*>(px.data);
    img.ints.assign(p, p + n);
  } else {
    img.bits = 32;
    const auto* p = static_cast<const float*>(px.data);
    img.floats.assign(p, p + n);
  }
  return img;
}

std::vector<unsigned char> read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error("cannot read " + path + ": " + std::strerror(errno));
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(f)),
                                   std::istreambuf_iterator<char>());
  if (f.bad()) throw Error("cannot read " + path + ": read error");
  return bytes;
}

// The extension of the format whose signature `data` starts with, for the
// formats OpenImageIO reads that a misnamed ".png" most likely is; "" if none.
std::string sniffed_extension(const unsigned char* d, size_t n) {
  auto starts = [&](const char* sig, size_t len) { return n >= len && std::memcmp(d, sig, len) == 0; };
  if (starts("\xFF\xD8\xFF", 3)) return ".jpg";
  if (starts("\x76\x2F\x31\x01", 4)) return ".exr";
  if (starts("II*\0", 4) || starts("MM\0*", 4)) return ".tif";
  if (starts("#?RADIANCE", 10) || starts("#?RGBE", 6)) return ".hdr";
  if (starts("BM", 2)) return ".bmp";
  return "";
}

// Which decoder takes an image named `ext` that starts with `head`: libpng
// (returns "") or OpenImageIO's reader for the returned extension ("*": let
// OpenImageIO try them all). PNG by signature; a ".png" that is recognisably
// another format goes to OpenImageIO (it read those before), any other
// ".png" to libpng, which says what is wrong with it.
std::string route(const std::string& ext, const unsigned char* head, size_t n) {
  if (has_png_signature(head, n)) return "";
  std::string sniffed = sniffed_extension(head, n);
  if (ext == ".png") return sniffed;
  if (!ext.empty()) return ext;
  return sniffed.empty() ? "*" : sniffed;
}

std::string file_route(const std::string& path, const std::string& ext) {
  std::ifstream f(path, std::ios::binary);
  unsigned char head[16] = {};
  size_t n = 0;
  if (f) {
    f.read(reinterpret_cast<char*>(head), sizeof(head));
    n = size_t(f.gcount());
  }
  return route(ext, head, n);
}

}  // namespace

bool has_png_signature(const unsigned char* data, size_t size) {
  static const unsigned char kSig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  return size >= 8 && std::memcmp(data, kSig, 8) == 0;
}

std::vector<float> normalized_pixels(const DecodedImage& img, int channels) {
  int keep = std::min(channels, img.channels);
  size_t pixels = size_t(img.width) * size_t(img.height);
  std::vector<float> out(pixels * size_t(keep));
  for (size_t i = 0; i < pixels; ++i)
    for (int c = 0; c < keep; ++c)
      out[i * size_t(keep) + size_t(c)] = img.normalized(i * size_t(img.channels) + size_t(c));
  return out;
}

void keep_channels(DecodedImage& img, int channels) {
  if (channels < 1 || channels >= img.channels) return;
  const size_t pixels = size_t(img.width) * size_t(img.height), from = size_t(img.channels);
  auto compact = [&](auto& values) {
    if (values.empty()) return;
    for (size_t i = 0; i < pixels; ++i)
      for (size_t c = 0; c < size_t(channels); ++c)
        values[i * size_t(channels) + c] = values[i * from + c];
    values.resize(pixels * size_t(channels));
    values.shrink_to_fit();
  };
  compact(img.ints);
  compact(img.bytes);
  compact(img.floats);
  img.channels = channels;
  if (img.alpha_channel >= channels) img.alpha_channel = -1;
}

void check_decoded_size(uint64_t width, uint64_t height, uint64_t channels,
                        uint64_t bytes_per_value) {
  if (width > uint64_t(kMaxTextureSide) || height > uint64_t(kMaxTextureSide))
    throw Error("the image is " + std::to_string(width) + "x" + std::to_string(height) +
                ", more than the limit of " + std::to_string(kMaxTextureSide) +
                " pixels per side (kMaxTextureSide)");
  charge_memory(width * height * channels, bytes_per_value,
                "a " + std::to_string(width) + "x" + std::to_string(height) + " image");
}

DecodedImage decode_image_file(const std::string& path, bool unassociated_alpha, bool keep_bytes) {
  record_input_file(path);
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error("cannot read " + path + ": no such file");
  if (fs::is_directory(path, ec)) throw Error("cannot read " + path + ": is a directory");
  std::string ext = lower_ext(path);
  std::string reader = file_route(path, ext);
  if (reader.empty()) {
    std::vector<unsigned char> bytes = read_file(path);
    try {
      return png_decode(bytes.data(), bytes.size(), keep_bytes);
    } catch (const Error& e) {
      throw Error("cannot read " + path + ": " + e.what());
    }
  }
  const LucentOiioApi* api = nullptr;
  try {
    api = &oiio_plugin(needed_for(reader));
  } catch (const Error& e) {
    throw Error("cannot read " + path + ": " + e.what());
  }
  LucentOiioPixels px{};
  char err[1024] = "";
  HeaderCheck check;
  if (!api->decode_file(path.c_str(), unassociated_alpha ? 1 : 0, check_header, &check, &px, err,
                        sizeof(err))) {
    if (check.refused) rethrow_refusal(check, "cannot read " + path + ": ");
    throw Error("cannot read " + path + ": " + (err[0] ? err : "unknown format"));
  }
  return adopt(*api, px, keep_bytes);
}

DecodedImage decode_image_memory(const unsigned char* data, size_t size, const std::string& ext,
                                 bool unassociated_alpha, bool keep_bytes) {
  if (size == 0) throw Error("empty image");
  std::string e = ext.empty() ? std::string() : (ext[0] == '.' ? ext : "." + ext);
  for (char& ch : e) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  std::string reader = route(e, data, size);
  if (reader.empty() || reader == "*")
    return png_decode(data, size, keep_bytes);  // unknown: as PNG
  const LucentOiioApi& api = oiio_plugin(needed_for(reader));
  std::string name = "memory" + reader;
  LucentOiioPixels px{};
  char err[1024] = "";
  HeaderCheck check;
  if (!api.decode_memory(data, size, name.c_str(), unassociated_alpha ? 1 : 0, check_header,
                         &check, &px, err, sizeof(err))) {
    if (check.refused) rethrow_refusal(check, "");
    throw Error(err[0] ? err : "unknown format");
  }
  return adopt(api, px, keep_bytes);
}

}  // namespace lucent
