// liblucent_oiio.so: every image format but PNG, through OpenImageIO, behind
// the C entry table of core/image/oiio_plugin_abi.h. Loaded by the core with
// dlopen on first use (core/image/oiio_plugin.cpp), so OpenImageIO and its
// ~260 dependencies stay out of every process that never touches an EXR,
// TIFF, JPEG, HDR, TGA, BMP or PNM file. Nothing here throws past the table.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "core/image/oiio_plugin_abi.h"

namespace {

void set_error(char* err, size_t size, const std::string& reason) {
  if (!err || size == 0) return;
  std::string r = reason.empty() ? "unknown error" : reason;
  size_t n = std::min(r.size(), size - 1);
  std::memcpy(err, r.data(), n);
  err[n] = '\0';
}

// Runs `body` (1 on success; on failure it sets `err` and returns 0); an
// exception becomes the error text, so nothing escapes the C entry table.
template <typename Body>
int guarded(char* err, size_t err_size, Body&& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    set_error(err, err_size, e.what());
  } catch (...) {
    set_error(err, err_size, "unexpected error in the OpenImageIO plugin");
  }
  return 0;
}

OIIO::TypeDesc type_desc(int32_t t) {
  switch (t) {
    case LUCENT_OIIO_UINT8: return OIIO::TypeDesc::UINT8;
    case LUCENT_OIIO_UINT16: return OIIO::TypeDesc::UINT16;
    case LUCENT_OIIO_HALF: return OIIO::TypeDesc::HALF;
    default: return OIIO::TypeDesc::FLOAT;
  }
}

size_t type_size(int32_t t) {
  return t == LUCENT_OIIO_UINT8 ? 1 : t == LUCENT_OIIO_UINT16 || t == LUCENT_OIIO_HALF ? 2 : 4;
}

// Reads the first subimage of an opened input into `out` (native integers or
// floats), once `check` (when given) has accepted its size.
bool read_all(OIIO::ImageInput& in, LucentOiioCheck check, void* check_ctx, LucentOiioPixels* out,
              std::string& reason) {
  const OIIO::ImageSpec& spec = in.spec();
  if (spec.deep) {
    reason = "deep images are not supported";
    return false;
  }
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth > 1) {
    reason = "unsupported image layout";
    return false;
  }
  int32_t type = spec.format == OIIO::TypeDesc::UINT8    ? LUCENT_OIIO_UINT8
                 : spec.format == OIIO::TypeDesc::UINT16 ? LUCENT_OIIO_UINT16
                                                         : LUCENT_OIIO_FLOAT;
  if (check) {
    char why[1024] = "";
    if (!check(check_ctx, spec.width, spec.height, spec.nchannels, type, why, sizeof(why))) {
      reason = why[0] ? why : "the image was refused";
      return false;
    }
  }
  size_t count = size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels);
  void* data = std::malloc(count * type_size(type));
  if (!data) {
    reason = "out of memory";
    return false;
  }
  if (!in.read_image(0, 0, 0, spec.nchannels, type_desc(type), data)) {
    std::free(data);
    reason = in.geterror();
    if (reason.empty()) reason = "read failed";
    return false;
  }
  out->width = spec.width;
  out->height = spec.height;
  out->channels = spec.nchannels;
  out->alpha_channel = spec.alpha_channel;
  out->type = type;
  out->data = data;
  return true;
}

OIIO::ImageSpec config_for(int unassociated_alpha) {
  OIIO::ImageSpec config;
  if (unassociated_alpha) config.attribute("oiio:UnassociatedAlpha", 1);
  return config;
}

int decode_file(const char* path, int unassociated_alpha, LucentOiioCheck check, void* check_ctx,
                LucentOiioPixels* out, char* err, size_t err_size) {
  return guarded(err, err_size, [&]() -> int {
    OIIO::ImageSpec config = config_for(unassociated_alpha);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) {
      std::string reason = OIIO::geterror();
      set_error(err, err_size, reason.empty() ? "unknown format" : reason);
      return 0;
    }
    std::string reason;
    bool ok = read_all(*in, check, check_ctx, out, reason);
    in->close();
    if (!ok) set_error(err, err_size, reason);
    return ok ? 1 : 0;
  });
}

int decode_memory(const void* bytes, size_t size, const char* name, int unassociated_alpha,
                  LucentOiioCheck check, void* check_ctx, LucentOiioPixels* out, char* err,
                  size_t err_size) {
  return guarded(err, err_size, [&]() -> int {
    OIIO::Filesystem::IOMemReader proxy(const_cast<void*>(bytes), size);
    OIIO::Filesystem::IOProxy* proxy_ptr = &proxy;
    OIIO::ImageSpec config = config_for(unassociated_alpha);
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy_ptr);
    auto in = OIIO::ImageInput::create(name, false, &config, proxy_ptr);
    OIIO::ImageSpec spec;
    if (!in || !in->open(name, spec, config)) {
      std::string reason = in ? in->geterror() : OIIO::geterror();
      set_error(err, err_size, reason.empty() ? "unknown format" : reason);
      return 0;
    }
    std::string reason;
    bool ok = read_all(*in, check, check_ctx, out, reason);
    in->close();
    in.reset();  // before the proxy goes away
    if (!ok) set_error(err, err_size, reason);
    return ok ? 1 : 0;
  });
}

void free_pixels(LucentOiioPixels* pixels) {
  if (!pixels) return;
  std::free(pixels->data);
  pixels->data = nullptr;
}

int supports(const char* path, const char* feature) {
  try {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) return -1;
    return out->supports(feature) ? 1 : 0;
  } catch (...) {
    return -1;
  }
}

OIIO::ImageSpec spec_for(const LucentOiioEncode& im, const std::string& name) {
  OIIO::ImageSpec spec(im.width, im.height, im.channels, type_desc(im.file_type));
  if (im.linear) {
    spec.attribute("oiio:ColorSpace", "Linear");
    if (im.file_type == LUCENT_OIIO_HALF || im.file_type == LUCENT_OIIO_FLOAT) {
      std::string ext = OIIO::Filesystem::extension(name, false);
      if (ext == "exr" || ext == "EXR") spec.attribute("compression", "zip");
    }
  } else {
    // The values are already sRGB-encoded; this only labels them.
    spec.attribute("oiio:ColorSpace", "sRGB");
    spec.attribute("oiio:UnassociatedAlpha", 1);  // straight alpha: no conversion
    if (im.quality > 0) spec.attribute("CompressionQuality", im.quality);
  }
  spec.attribute("Software", "Lucent");
  return spec;
}

// Opens `out` on `name`, writes the image and closes it; the reason on failure.
bool write_through(OIIO::ImageOutput& out, const std::string& name, const LucentOiioEncode& im,
                   std::string& reason) {
  bool ok = out.open(name, spec_for(im, name));
  if (!ok) reason = out.geterror();
  if (ok) {
    ok = out.write_image(type_desc(im.data_type), im.data);
    if (!ok) reason = out.geterror();
    if (!out.close() && ok) {
      ok = false;
      reason = out.geterror();
    }
  }
  if (!ok && reason.empty()) reason = "encoding failed";
  return ok;
}

int encode_memory(const char* name, const LucentOiioEncode* image, unsigned char** out_bytes,
                  size_t* out_size, char* err, size_t err_size) {
  return guarded(err, err_size, [&]() -> int {
    auto out = OIIO::ImageOutput::create(name);
    if (!out) {
      set_error(err, err_size, OIIO::geterror());
      return 0;
    }
    std::vector<unsigned char> encoded;
    OIIO::Filesystem::IOVecOutput proxy(encoded);
    if (!out->supports("ioproxy") || !out->set_ioproxy(&proxy)) {
      set_error(err, err_size, "this format's writer cannot encode into memory");
      return 0;
    }
    std::string reason;
    bool ok = write_through(*out, name, *image, reason);
    out.reset();  // closes the writer before `proxy` goes away
    if (!ok) {
      set_error(err, err_size, reason);
      return 0;
    }
    auto* bytes = static_cast<unsigned char*>(std::malloc(encoded.empty() ? 1 : encoded.size()));
    if (!bytes) {
      set_error(err, err_size, "out of memory");
      return 0;
    }
    if (!encoded.empty()) std::memcpy(bytes, encoded.data(), encoded.size());
    *out_bytes = bytes;
    *out_size = encoded.size();
    return 1;
  });
}

int encode_file(const char* path, const LucentOiioEncode* image, char* err, size_t err_size) {
  return guarded(err, err_size, [&]() -> int {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
      set_error(err, err_size, OIIO::geterror());
      return 0;
    }
    std::string reason;
    if (!write_through(*out, path, *image, reason)) {
      set_error(err, err_size, reason);
      return 0;
    }
    return 1;
  });
}

void free_bytes(unsigned char* bytes) {
  std::free(bytes);
}

const LucentOiioApi kApi = {LUCENT_OIIO_ABI_VERSION, sizeof(LucentOiioApi), decode_file,
                            decode_memory, free_pixels, supports, encode_memory, encode_file,
                            free_bytes};

}  // namespace

extern "C" __attribute__((visibility("default"))) const LucentOiioApi* lucent_oiio_api(void) {
  return &kApi;
}
