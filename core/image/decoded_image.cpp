// Decoding image files and in-memory images: PNG with libpng (png_codec.h),
// everything else through the lazily loaded OpenImageIO plugin (oiio_plugin.h).
#include "core/image/decoded_image.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/base/error.h"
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
  return ext.empty() ? std::string("for image formats other than PNG")
                     : "for " + ext + " files";
}

// Takes the plugin's pixels over into a DecodedImage and releases them.
DecodedImage adopt(const LucentOiioApi& api, LucentOiioPixels& px) {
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

// True when the file begins with the PNG signature (or cannot be opened:
// the PNG path then reports why).
bool file_is_png(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  unsigned char sig[8] = {};
  if (!f) return false;
  f.read(reinterpret_cast<char*>(sig), 8);
  return has_png_signature(sig, size_t(f.gcount()));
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

DecodedImage decode_image_file(const std::string& path, bool unassociated_alpha) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error("cannot read " + path + ": no such file");
  if (fs::is_directory(path, ec)) throw Error("cannot read " + path + ": is a directory");
  std::string ext = lower_ext(path);
  if (ext == ".png" || file_is_png(path)) {
    std::vector<unsigned char> bytes = read_file(path);
    try {
      return png_decode(bytes.data(), bytes.size());
    } catch (const Error& e) {
      throw Error("cannot read " + path + ": " + e.what());
    }
  }
  const LucentOiioApi* api = nullptr;
  try {
    api = &oiio_plugin(needed_for(ext));
  } catch (const Error& e) {
    throw Error("cannot read " + path + ": " + e.what());
  }
  LucentOiioPixels px{};
  char err[1024] = "";
  if (!api->decode_file(path.c_str(), unassociated_alpha ? 1 : 0, &px, err, sizeof(err)))
    throw Error("cannot read " + path + ": " + (err[0] ? err : "unknown format"));
  return adopt(*api, px);
}

DecodedImage decode_image_memory(const unsigned char* data, size_t size, const std::string& ext,
                                 bool unassociated_alpha) {
  if (size == 0) throw Error("empty image");
  std::string e = ext.empty() ? std::string() : (ext[0] == '.' ? ext : "." + ext);
  for (char& ch : e) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  if (has_png_signature(data, size) || e == ".png") return png_decode(data, size);
  const LucentOiioApi& api = oiio_plugin(needed_for(e));
  std::string name = "memory" + (e.empty() ? std::string(".png") : e);
  LucentOiioPixels px{};
  char err[1024] = "";
  if (!api.decode_memory(data, size, name.c_str(), unassociated_alpha ? 1 : 0, &px, err,
                         sizeof(err)))
    throw Error(err[0] ? err : "unknown format");
  return adopt(api, px);
}

}  // namespace lucent
