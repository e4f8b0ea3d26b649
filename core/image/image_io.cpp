// Image file I/O through OpenImageIO. Integer formats are quantised here, the
// way POV-Ray 3.7 does it, so OIIO only stores the bytes it is given; writes go
// to a temporary file next to the target and are renamed over it at the end.
#include "core/image/image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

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

// The process umask, read without changing it (other threads may create files).
mode_t current_umask() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("Umask:", 0) == 0) return mode_t(std::strtoul(line.c_str() + 6, nullptr, 8));
  return 022;
}

// A uniquely named file beside the target, open for writing; removed on
// destruction unless commit() renamed it over the target.
class TempFile {
 public:
  explicit TempFile(const std::string& target) : target_(target) {
    fs::path t(target);
    fs::path dir = t.parent_path();
    std::string ext = t.extension().string();
    std::string name(1, '.');
    name += t.filename().string();
    name += ".tmp-XXXXXX";
    name += ext;
    std::string templ = (dir.empty() ? fs::path(name) : dir / name).string();
    std::vector<char> buf(templ.begin(), templ.end());
    buf.push_back('\0');
    fd_ = ::mkstemps(buf.data(), int(ext.size()));
    if (fd_ < 0) fail(std::strerror(errno));
    path_ = buf.data();
  }
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!path_.empty()) ::unlink(path_.c_str());
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  const std::string& path() const { return path_; }

  // Writes all of `data`, or throws (disk full, file size limit, I/O error).
  void write_all(const unsigned char* data, size_t size) {
    while (size > 0) {
      ssize_t n = ::write(fd_, data, size);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) fail(n < 0 ? std::strerror(errno) : "short write");
      data += n;
      size -= size_t(n);
    }
  }

  // Lets another writer (OIIO) fill the file by name instead.
  void release_fd() {
    ::close(fd_);
    fd_ = -1;
  }

  // Flushes the file to disk, gives it ordinary permissions and renames it
  // over the target.
  void commit() {
    if (fd_ < 0) fd_ = ::open(path_.c_str(), O_RDWR);
    if (fd_ < 0 || ::fsync(fd_) != 0) fail(std::strerror(errno));
    ::fchmod(fd_, 0666 & ~current_umask());
    int rc = ::close(fd_);
    fd_ = -1;
    if (rc != 0) fail(std::strerror(errno));
    if (::rename(path_.c_str(), target_.c_str()) != 0) fail(std::strerror(errno));
    path_.clear();
  }

  [[noreturn]] void fail(const std::string& reason) const {
    throw Error("cannot write " + target_ + ": " + reason);
  }

 private:
  std::string target_;
  std::string path_;
  int fd_ = -1;
};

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

void write_image(const std::string& path, const Image& linear, const ImageWriteOptions& opts) {
  const FormatInfo* format = find_format(path);
  if (!format) {
    std::string ext = fs::path(path).extension().string();
    throw Error("cannot write " + path + ": unknown image format '" + ext +
                "' (use .png, .exr, .tif, .tiff, .jpg, .jpeg, .bmp, .tga, .ppm, .pnm or .hdr)");
  }
  if (linear.empty() || linear.pixels.size() != linear.pixel_count() * size_t(linear.channels))
    throw Error("cannot write " + path + ": image is empty or malformed (" + linear.size_str() +
                ")");
  if (opts.bits != 8 && opts.bits != 16)
    throw Error("cannot write " + path + ": bits must be 8 or 16, not " +
                std::to_string(opts.bits));

  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw Error("cannot write " + path + ": " + OIIO::geterror());

  bool alpha_ok = format->storage != Storage::LinearRgbe && out->supports("alpha");
  int nch = output_channels(linear, opts.alpha, alpha_ok);
  if (format->storage == Storage::LinearRgbe) nch = 3;
  if (nch == 1 && format->storage != Storage::Encoded8Or16)
    nch = 3;  // keep to RGB outside PNG/TIFF

  // Gray images widened to RGB above read their one value three times.
  Image widened;
  if (nch >= 3 && linear.channels <= 2) widened = linear.to_rgba();
  const Image& src = widened.empty() ? linear : widened;

  OIIO::TypeDesc type = OIIO::TypeDesc::UINT8;
  if (format->storage == Storage::Encoded8Or16 && opts.bits == 16) type = OIIO::TypeDesc::UINT16;
  if (format->storage == Storage::LinearFloat)
    type = opts.half_float ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT;
  if (format->storage == Storage::LinearRgbe) type = OIIO::TypeDesc::FLOAT;

  OIIO::ImageSpec spec(src.width, src.height, nch, type);
  if (format->storage == Storage::LinearFloat || format->storage == Storage::LinearRgbe) {
    spec.attribute("oiio:ColorSpace", "Linear");
    if (format->storage == Storage::LinearFloat) spec.attribute("compression", "zip");
  } else {
    // The values below are already sRGB-encoded; this only labels them (for
    // PNG, OIIO then writes sRGB, gAMA and cHRM chunks).
    spec.attribute("oiio:ColorSpace", "sRGB");
    spec.attribute("oiio:UnassociatedAlpha", 1);  // our alpha is straight: no conversion
    if (lower_extension(path) == ".jpg" || lower_extension(path) == ".jpeg")
      spec.attribute("CompressionQuality", 95);
  }
  spec.attribute("Software", "Lucent");

  std::vector<uint8_t> data8;
  std::vector<uint16_t> data16;
  std::vector<float> dataf;
  const void* data = nullptr;
  OIIO::TypeDesc data_type = OIIO::TypeDesc::FLOAT;
  if (format->storage == Storage::LinearFloat || format->storage == Storage::LinearRgbe) {
    bool half = type == OIIO::TypeDesc::HALF;
    dataf = float_buffer(src, nch, half ? 65504.0f : std::numeric_limits<float>::max());
    data = dataf.data();
  } else if (type == OIIO::TypeDesc::UINT16) {
    data16 = quantized_buffer<uint16_t>(src, nch, 65535);
    data = data16.data();
    data_type = OIIO::TypeDesc::UINT16;
  } else {
    data8 = quantized_buffer<uint8_t>(src, nch, 255);
    data = data8.data();
    data_type = OIIO::TypeDesc::UINT8;
  }

  TempFile temp(path);
  // OIIO's own file writes do not report a full disk or a size limit, so where
  // possible it encodes into memory and the bytes are written (and checked) here.
  bool in_memory = format->via_memory && out->supports("ioproxy");
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput proxy(encoded);
  if (in_memory && !out->set_ioproxy(&proxy)) in_memory = false;
  if (!in_memory) temp.release_fd();
  bool ok = out->open(in_memory ? path : temp.path(), spec);
  std::string reason = ok ? "" : out->geterror();
  if (ok) {
    ok = out->write_image(data_type, data);
    if (!ok) reason = out->geterror();
    if (!out->close() && ok) {
      ok = false;
      reason = out->geterror();
    }
  }
  out.reset();  // closes the writer before `proxy` goes away, also when failing
  if (!ok) temp.fail(reason.empty() ? "encoding failed" : reason);
  if (in_memory) {
    temp.write_all(encoded.data(), encoded.size());
  } else {
    // Written by OIIO directly: make sure the file decodes before it replaces anything.
    auto check = OIIO::ImageInput::open(temp.path());
    if (!check) temp.fail("the written file does not read back (" + OIIO::geterror() + ")");
    std::vector<float> scratch(src.pixel_count() * size_t(nch));
    if (!check->read_image(0, 0, 0, nch, OIIO::TypeDesc::FLOAT, scratch.data()))
      temp.fail("the written file does not read back (" + check->geterror() + ")");
  }
  temp.commit();
}

Image read_image(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error("cannot read " + path + ": no such file");
  if (fs::is_directory(path, ec)) throw Error("cannot read " + path + ": is a directory");

  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // values as stored, not premultiplied
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) {
    std::string reason = OIIO::geterror();
    throw Error("cannot read " + path + ": " + (reason.empty() ? "unknown format" : reason));
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.deep) throw Error("cannot read " + path + ": deep images are not supported");
  int w = spec.width, h = spec.height, nch = spec.nchannels;
  if (w <= 0 || h <= 0 || nch <= 0 || spec.depth > 1)
    throw Error("cannot read " + path + ": unsupported image layout");

  std::vector<float> buf(size_t(w) * size_t(h) * size_t(nch));
  if (!in->read_image(0, 0, 0, nch, OIIO::TypeDesc::FLOAT, buf.data())) {
    std::string reason = in->geterror();
    throw Error("cannot read " + path + ": " + (reason.empty() ? "read failed" : reason));
  }
  in->close();

  // Which stored channel is alpha: OIIO's guess, or the second of two (gray + alpha).
  int alpha = spec.alpha_channel;
  if (alpha < 0 && nch == 2) alpha = 1;
  if (alpha < 0 && nch >= 4) alpha = 3;

  Image img(w, h, 4);
  for (size_t i = 0; i < img.pixel_count(); ++i) {
    const float* src = buf.data() + i * size_t(nch);
    float* dst = img.pixels.data() + i * 4;
    if (nch < 3) {
      dst[0] = dst[1] = dst[2] = src[0];
    } else {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
    }
    dst[3] = alpha >= 0 && alpha < nch ? src[alpha] : 1.0f;
  }
  return img;
}

}  // namespace lucent
