// PNG decoding and encoding with libpng (see png_codec.h). libpng reports
// errors by longjmp: every libpng call that can fail runs inside one of the
// small *_phase functions below, which own no C++ objects, call setjmp and
// return false when libpng jumps back; all buffers are allocated outside
// them, and the structs are freed by RAII guards, so a corrupt file can
// neither skip a destructor nor leak.
#include "core/image/png_codec.h"

#include <png.h>

#include <cmath>
#include <cstring>
#include <string>

#include "core/base/error.h"

namespace lucent {

namespace {

// What the libpng callbacks share: the bytes being read or the buffer being
// written, and the reason of the last error.
struct PngIo {
  const unsigned char* data = nullptr;
  size_t size = 0;
  size_t pos = 0;
  std::vector<unsigned char>* out = nullptr;
  char error[256] = "";
};

void on_error(png_structp png, png_const_charp message) {
  auto* io = static_cast<PngIo*>(png_get_error_ptr(png));
  std::strncpy(io->error, message ? message : "libpng error", sizeof(io->error) - 1);
  io->error[sizeof(io->error) - 1] = '\0';
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}  // benign (e.g. a known-bad iCCP profile)

void on_read(png_structp png, png_bytep dst, size_t n) {
  auto* io = static_cast<PngIo*>(png_get_io_ptr(png));
  if (io->size - io->pos < n) png_error(png, "truncated file");
  std::memcpy(dst, io->data + io->pos, n);
  io->pos += n;
}

void on_write(png_structp png, png_bytep data, size_t n) {
  auto* io = static_cast<PngIo*>(png_get_io_ptr(png));
  bool ok = true;
  try {
    io->out->insert(io->out->end(), data, data + n);
  } catch (...) {
    ok = false;
  }
  if (!ok) png_error(png, "out of memory");
}

void on_flush(png_structp) {}

struct ReadGuard {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~ReadGuard() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

struct WriteGuard {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~WriteGuard() { png_destroy_write_struct(&png, info ? &info : nullptr); }
};

struct Header {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int channels = 0;
  int bits = 0;
  size_t rowbytes = 0;
  double stored_bytes = 0;  // the filtered rows as the file stores them, before any transform
};

// Reads the header and sets up the transforms OpenImageIO's reader uses.
bool header_phase(png_structp png, png_infop info, Header* h) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  h->stored_bytes = double(png_get_image_height(png, info)) *
                    std::ceil(double(png_get_image_width(png, info)) *
                              double(png_get_channels(png, info)) *
                              double(png_get_bit_depth(png, info)) / 8.0);
  png_set_expand(png);  // palette -> RGB, gray < 8 bits -> 8, tRNS -> alpha
  if (png_get_bit_depth(png, info) == 16) png_set_swap(png);  // native uint16 (little-endian)
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  h->width = png_get_image_width(png, info);
  h->height = png_get_image_height(png, info);
  h->channels = png_get_channels(png, info);
  h->bits = png_get_bit_depth(png, info);
  h->rowbytes = png_get_rowbytes(png, info);
  return true;
}

bool rows_phase(png_structp png, png_infop info, png_bytep* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, info);
  return true;
}

bool write_phase(png_structp png, png_infop info, const PngEncodeInput* in, png_bytep* rows,
                 png_text* text) {
  if (setjmp(png_jmpbuf(png))) return false;
  static const int kColor[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB,
                               PNG_COLOR_TYPE_RGB_ALPHA};
  png_set_IHDR(png, info, png_uint_32(in->width), png_uint_32(in->height), in->bits,
               kColor[in->channels - 1], PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  // sRGB (absolute colorimetric intent) with gAMA 45455 and cHRM, as OpenImageIO wrote them.
  if (in->srgb) png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_ABSOLUTE);
  if (text) png_set_text(png, info, text, 1);
  png_write_info(png, info);
  if (in->bits == 16) png_set_swap(png);
  png_write_image(png, rows);
  png_write_end(png, info);
  return true;
}

}  // namespace

DecodedImage png_decode(const unsigned char* data, size_t size, bool keep_bytes) {
  if (size < 8 || png_sig_cmp(data, 0, 8) != 0) throw Error("not a PNG file");
  PngIo io;
  io.data = data;
  io.size = size;
  ReadGuard g;
  g.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &io, on_error, on_warning);
  if (!g.png) throw Error("libpng could not start");
  g.info = png_create_info_struct(g.png);
  if (!g.info) throw Error("out of memory");
  png_set_read_fn(g.png, &io, on_read);

  Header h;
  if (!header_phase(g.png, g.info, &h)) throw Error(io.error);
  if (h.channels < 1 || h.channels > 4 || (h.bits != 8 && h.bits != 16) ||
      h.rowbytes != size_t(h.width) * size_t(h.channels) * size_t(h.bits / 8))
    throw Error("unsupported PNG layout");
  // Deflate inflates at most 1032:1; a header promising more stored bytes
  // than the file can hold is a truncated or forged file, refused before
  // allocating the decoded image.
  if (h.stored_bytes > 1100.0 * double(size))
    throw Error("truncated file (the header promises " + std::to_string(h.width) + "x" +
                std::to_string(h.height) + " pixels)");

  // Before allocating: the decoded values; 8-bit ones are read into rows of
  // bytes, then widened to 16 bits unless `keep_bytes` keeps the rows.
  const uint64_t bytes_per_value = h.bits == 16 ? 2 : (keep_bytes ? 1 : 1 + 2);
  check_decoded_size(h.width, h.height, uint64_t(h.channels), bytes_per_value);

  DecodedImage img;
  img.width = int(h.width);
  img.height = int(h.height);
  img.channels = h.channels;
  img.bits = h.bits;
  img.alpha_channel = h.channels == 2 ? 1 : h.channels == 4 ? 3 : -1;
  std::vector<unsigned char> bytes8;
  if (h.bits == 8)
    bytes8.resize(h.rowbytes * h.height);
  else
    img.ints.resize(img.value_count());
  unsigned char* base =
      h.bits == 8 ? bytes8.data() : reinterpret_cast<unsigned char*>(img.ints.data());
  std::vector<png_bytep> rows(h.height);
  for (png_uint_32 y = 0; y < h.height; ++y) rows[y] = base + size_t(y) * h.rowbytes;
  if (!rows_phase(g.png, g.info, rows.data())) throw Error(io.error);
  if (h.bits == 8 && keep_bytes)
    img.bytes = std::move(bytes8);
  else if (h.bits == 8)
    img.ints.assign(bytes8.begin(), bytes8.end());
  return img;
}

std::vector<unsigned char> png_encode(const PngEncodeInput& in) {
  if (in.width <= 0 || in.height <= 0 || in.channels < 1 || in.channels > 4 ||
      (in.bits != 8 && in.bits != 16) || (in.bits == 8 ? !in.data8 : !in.data16))
    throw Error("malformed image for PNG encoding");
  std::vector<unsigned char> out;
  PngIo io;
  io.out = &out;
  WriteGuard g;
  g.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &io, on_error, on_warning);
  if (!g.png) throw Error("libpng could not start");
  g.info = png_create_info_struct(g.png);
  if (!g.info) throw Error("out of memory");
  png_set_write_fn(g.png, &io, on_write, on_flush);

  size_t rowbytes = size_t(in.width) * size_t(in.channels) * size_t(in.bits / 8);
  auto* base = in.bits == 8 ? reinterpret_cast<const unsigned char*>(in.data8)
                            : reinterpret_cast<const unsigned char*>(in.data16);
  std::vector<png_bytep> rows(size_t(in.height));
  for (size_t y = 0; y < rows.size(); ++y) rows[y] = const_cast<png_bytep>(base + y * rowbytes);
  std::string key = "Software", value = in.software ? in.software : "";
  png_text text{};
  text.compression = PNG_TEXT_COMPRESSION_NONE;
  text.key = key.data();
  text.text = value.data();
  text.text_length = value.size();
  if (!write_phase(g.png, g.info, &in, rows.data(), in.software ? &text : nullptr))
    throw Error(io.error);
  return out;
}

}  // namespace lucent
