// PNG through libpng (core/image/png_codec.h) against OpenImageIO, the path it
// replaced: every PNG layout (gray 1-16 bit, gray + alpha, RGB, RGBA, palette
// 1-8 bit, tRNS, Adam7 interlacing) decodes to the same values as the
// OpenImageIO plugin's reader; files written by write_image decode the same
// through OpenImageIO, carry sRGB/gAMA/cHRM, and match a file oiiotool writes
// from them; corrupt or truncated files give a lucent::Error, never a crash.
#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <random>

#include "core/base/error.h"
#include "core/image/decoded_image.h"
#include "core/image/image_io.h"
#include "core/image/oiio_plugin.h"
#include "tests/image/image_test_util.h"

namespace lucent {
namespace {

using test::ScratchDir;

struct Layout {
  const char* name;
  int color_type;
  int bits;
  bool interlace;
  bool trns;
};

const Layout kLayouts[] = {
    {"gray1", PNG_COLOR_TYPE_GRAY, 1, false, false},
    {"gray2", PNG_COLOR_TYPE_GRAY, 2, true, false},
    {"gray4", PNG_COLOR_TYPE_GRAY, 4, false, false},
    {"gray8", PNG_COLOR_TYPE_GRAY, 8, false, false},
    {"gray8_trns", PNG_COLOR_TYPE_GRAY, 8, false, true},
    {"gray16", PNG_COLOR_TYPE_GRAY, 16, true, false},
    {"gray16_trns", PNG_COLOR_TYPE_GRAY, 16, false, true},
    {"grayalpha8", PNG_COLOR_TYPE_GRAY_ALPHA, 8, false, false},
    {"grayalpha16", PNG_COLOR_TYPE_GRAY_ALPHA, 16, true, false},
    {"rgb8", PNG_COLOR_TYPE_RGB, 8, true, false},
    {"rgb8_trns", PNG_COLOR_TYPE_RGB, 8, false, true},
    {"rgb16", PNG_COLOR_TYPE_RGB, 16, false, false},
    {"rgba8", PNG_COLOR_TYPE_RGB_ALPHA, 8, false, false},
    {"rgba16", PNG_COLOR_TYPE_RGB_ALPHA, 16, true, false},
    {"palette1", PNG_COLOR_TYPE_PALETTE, 1, false, false},
    {"palette2", PNG_COLOR_TYPE_PALETTE, 2, false, true},
    {"palette4", PNG_COLOR_TYPE_PALETTE, 4, true, false},
    {"palette8", PNG_COLOR_TYPE_PALETTE, 8, false, true},
};

int samples_per_pixel(int color_type) {
  switch (color_type) {
    case PNG_COLOR_TYPE_GRAY_ALPHA: return 2;
    case PNG_COLOR_TYPE_RGB: return 3;
    case PNG_COLOR_TYPE_RGB_ALPHA: return 4;
    default: return 1;
  }
}

// Writes a w x h PNG of layout `l` with random samples, or all bytes `fill`
// when that is 0..255 (a libpng writer of its own, independent of
// png_codec.cpp). Returns the raw rows it stored.
std::vector<std::vector<unsigned char>> write_layout(const std::string& path, const Layout& l,
                                                     int w = 13, int h = 7, int fill = -1) {
  std::mt19937 rng(unsigned(l.bits * 31 + l.color_type));
  size_t rowbytes = (size_t(w) * size_t(samples_per_pixel(l.color_type)) * size_t(l.bits) + 7) / 8;
  std::vector<std::vector<unsigned char>> rows(h, std::vector<unsigned char>(rowbytes));
  for (auto& r : rows)
    for (auto& b : r) b = (unsigned char)(fill >= 0 ? fill : int(rng() & 0xFF));
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot create " + path);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    throw std::runtime_error("libpng could not write the test file");
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, w, h, l.bits, l.color_type,
               l.interlace ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  std::vector<png_color> palette(size_t(1) << std::min(l.bits, 8));
  std::vector<png_byte> alphas(palette.size() / 2 + 1);
  if (l.color_type == PNG_COLOR_TYPE_PALETTE) {
    for (auto& c : palette) c = {png_byte(rng()), png_byte(rng()), png_byte(rng())};
    png_set_PLTE(png, info, palette.data(), int(palette.size()));
  }
  if (l.trns) {
    png_color_16 trans{};
    trans.gray = png_uint_16(rows[0][0] >> (8 - std::min(l.bits, 8)));  // the first sample
    trans.red = rows[0][0];
    trans.green = rows[0][1];
    trans.blue = rows[0][2];
    for (auto& a : alphas) a = png_byte(rng());
    if (l.bits == 16) trans.gray = png_uint_16((rows[0][0] << 8) | rows[0][1]);
    if (l.color_type == PNG_COLOR_TYPE_PALETTE)
      png_set_tRNS(png, info, alphas.data(), int(alphas.size()), nullptr);
    else
      png_set_tRNS(png, info, nullptr, 0, &trans);
  }
  png_write_info(png, info);
  std::vector<png_bytep> ptrs;
  for (auto& r : rows) ptrs.push_back(r.data());
  png_write_image(png, ptrs.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
  return rows;
}

// OpenImageIO's decode of `path` (values as stored), through the plugin.
DecodedImage oiio_decode(const std::string& path) {
  const LucentOiioApi& api = oiio_plugin("by this test");
  LucentOiioPixels px{};
  char err[512] = "";
  if (!api.decode_file(path.c_str(), 1, nullptr, nullptr, &px, err, sizeof(err)))
    throw std::runtime_error("OpenImageIO cannot read " + path + ": " + err);
  DecodedImage d;
  d.width = px.width;
  d.height = px.height;
  d.channels = px.channels;
  d.alpha_channel = px.alpha_channel;
  d.bits = px.type == LUCENT_OIIO_UINT8 ? 8 : px.type == LUCENT_OIIO_UINT16 ? 16 : 32;
  size_t n = d.value_count();
  if (d.bits == 8)
    d.ints.assign(static_cast<uint8_t*>(px.data), static_cast<uint8_t*>(px.data) + n);
  else if (d.bits == 16)
    d.ints.assign(static_cast<uint16_t*>(px.data), static_cast<uint16_t*>(px.data) + n);
  api.free_pixels(&px);
  return d;
}

void expect_same(const DecodedImage& ours, const DecodedImage& oiio, const std::string& what) {
  EXPECT_EQ(ours.width, oiio.width) << what;
  EXPECT_EQ(ours.height, oiio.height) << what;
  ASSERT_EQ(ours.channels, oiio.channels) << what;
  EXPECT_EQ(ours.bits, oiio.bits) << what;
  EXPECT_EQ(ours.alpha_channel, oiio.alpha_channel) << what;
  ASSERT_EQ(ours.ints.size(), oiio.ints.size()) << what;
  size_t differ = 0;
  for (size_t i = 0; i < ours.ints.size(); ++i) differ += ours.ints[i] != oiio.ints[i];
  EXPECT_EQ(differ, 0u) << what << ": values differ from OpenImageIO's";
}

TEST(PngRead, EveryLayoutDecodesLikeOpenImageIO) {
  ScratchDir dir("pnglayouts");
  for (const Layout& l : kLayouts) {
    std::string path = dir.file(std::string(l.name) + ".png");
    write_layout(path, l);
    DecodedImage ours = decode_image_file(path);
    expect_same(ours, oiio_decode(path), l.name);
    int want = samples_per_pixel(l.color_type == PNG_COLOR_TYPE_PALETTE ? PNG_COLOR_TYPE_RGB
                                                                        : l.color_type) +
               (l.trns ? 1 : 0);
    EXPECT_EQ(ours.channels, want) << l.name;
    EXPECT_EQ(ours.bits, l.bits == 16 ? 16 : 8) << l.name;
  }
}

TEST(PngRead, LowBitDepthsAndPalettesExpandToEightBits) {
  ScratchDir dir("pngexpand");
  const Layout gray1{"gray1", PNG_COLOR_TYPE_GRAY, 1, false, false};
  auto rows = write_layout(dir.file("g1.png"), gray1);
  DecodedImage g = decode_image_file(dir.file("g1.png"));
  for (int x = 0; x < 8; ++x)  // first row, first byte: one bit per pixel, high bit first
    EXPECT_EQ(g.ints[size_t(x)], (rows[0][0] >> (7 - x)) & 1 ? 255 : 0) << x;

  const Layout gray4{"gray4", PNG_COLOR_TYPE_GRAY, 4, true, false};
  rows = write_layout(dir.file("g4.png"), gray4);
  DecodedImage g4 = decode_image_file(dir.file("g4.png"));
  EXPECT_EQ(g4.ints[0], (rows[0][0] >> 4) * 17);  // v * 255 / 15
  EXPECT_EQ(g4.ints[1], (rows[0][0] & 15) * 17);
}

TEST(PngRead, SixteenBitValuesAreNative) {
  ScratchDir dir("png16");
  const Layout l{"rgb16", PNG_COLOR_TYPE_RGB, 16, false, false};
  auto rows = write_layout(dir.file("a.png"), l);
  DecodedImage d = decode_image_file(dir.file("a.png"));
  ASSERT_EQ(d.bits, 16);
  EXPECT_EQ(d.ints[0], (rows[0][0] << 8) | rows[0][1]);  // big-endian in the file
  EXPECT_EQ(d.ints[2], (rows[0][4] << 8) | rows[0][5]);
  EXPECT_FLOAT_EQ(d.normalized(0), float(d.ints[0]) * (1.0f / 65535.0f));
}

// A w x h image whose channels take values across 0..1 (and a bit beyond).
Image test_image(int w, int h, int channels) {
  Image img(w, h, channels, 1.0f);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> dist(-0.05f, 1.1f);
  for (float& v : img.pixels) v = dist(rng);
  return img;
}

struct WriteCase {
  int channels;  // of the Image
  bool alpha;
  int bits;
  int file_channels;
  int color_type;
};

const WriteCase kWrites[] = {
    {1, false, 8, 1, 0}, {1, false, 16, 1, 0}, {2, true, 8, 2, 4},  {2, true, 16, 2, 4},
    {4, false, 8, 3, 2}, {4, false, 16, 3, 2}, {4, true, 8, 4, 6},  {4, true, 16, 4, 6},
};

TEST(PngWrite, EveryLayoutDecodesTheSameThroughOpenImageIO) {
  ScratchDir dir("pngwrite");
  for (const WriteCase& c : kWrites) {
    std::string tag = std::to_string(c.file_channels) + "ch" + std::to_string(c.bits);
    std::string path = dir.file(tag + ".png");
    Image img = test_image(11, 5, c.channels);
    ImageWriteOptions opts;
    opts.bits = c.bits;
    opts.alpha = c.alpha;
    write_image(path, img, opts);
    DecodedImage ours = decode_image_file(path);
    ASSERT_EQ(ours.channels, c.file_channels) << tag;
    expect_same(ours, oiio_decode(path), tag);
    // The stored codes are POV-Ray's quantisation of the sRGB-encoded values; alpha linear.
    uint32_t max = c.bits == 8 ? 255 : 65535;
    for (size_t i = 0; i < img.pixel_count(); ++i)
      for (int ch = 0; ch < c.file_channels; ++ch) {
        bool alpha = ch == c.file_channels - 1 && (c.file_channels % 2 == 0);
        float v = img.pixels[i * size_t(c.channels) + size_t(std::min(ch, c.channels - 1))];
        uint32_t want = quantize(alpha ? v : srgb_encode(v), max);
        ASSERT_EQ(ours.ints[i * size_t(c.file_channels) + size_t(ch)], want) << tag << " " << i;
      }
    auto chunks = test::png_chunks(test::read_bytes(path));
    ASSERT_FALSE(chunks.empty()) << tag;
    EXPECT_EQ(uint8_t(chunks.front().data[8]), c.bits) << tag;
    EXPECT_EQ(uint8_t(chunks.front().data[9]), c.color_type) << tag;
    const test::PngChunk* srgb = test::find_chunk(chunks, "sRGB");
    ASSERT_NE(srgb, nullptr) << tag;
    EXPECT_EQ(uint8_t(srgb->data[0]), 3) << tag;  // the intent OpenImageIO wrote
    const test::PngChunk* gama = test::find_chunk(chunks, "gAMA");
    ASSERT_NE(gama, nullptr) << tag;
    EXPECT_EQ(test::be32(gama->data, 0), 45455u) << tag;
    const test::PngChunk* chrm = test::find_chunk(chunks, "cHRM");
    ASSERT_NE(chrm, nullptr) << tag;
    EXPECT_EQ(test::be32(chrm->data, 0), 31270u) << tag;  // white point x 0.3127
    const test::PngChunk* text = test::find_chunk(chunks, "tEXt");
    ASSERT_NE(text, nullptr) << tag;
    EXPECT_EQ(text->data, std::string("Software\0Lucent", 15)) << tag;
  }
}

TEST(PngWrite, MatchesWhatOiiotoolWritesFromTheSamePixels) {
  if (!test::have_program("oiiotool")) GTEST_SKIP() << "oiiotool is not installed";
  ScratchDir dir("pngoiiotool");
  for (const WriteCase& c : kWrites) {
    std::string tag = std::to_string(c.file_channels) + "ch" + std::to_string(c.bits);
    std::string ours = dir.file(tag + ".png"), theirs = dir.file(tag + "-oiio.png");
    ImageWriteOptions opts;
    opts.bits = c.bits;
    opts.alpha = c.alpha;
    write_image(ours, test_image(9, 4, c.channels), opts);
    ASSERT_EQ(test::run_shell("oiiotool --no-autopremult " + test::shell_quote(ours) + " -o " +
                              test::shell_quote(theirs) + " 2>/dev/null"),
              0)
        << tag;
    DecodedImage a = decode_image_file(ours), b = decode_image_file(theirs);
    expect_same(a, b, tag + " (ours against oiiotool's)");
    auto theirs_chunks = test::png_chunks(test::read_bytes(theirs));
    auto ours_chunks = test::png_chunks(test::read_bytes(ours));
    for (const char* type : {"IHDR", "sRGB", "gAMA", "cHRM"}) {
      const test::PngChunk* x = test::find_chunk(ours_chunks, type);
      const test::PngChunk* y = test::find_chunk(theirs_chunks, type);
      ASSERT_TRUE(x && y) << tag << " " << type;
      EXPECT_EQ(x->data, y->data) << tag << " " << type;
    }
  }
}

uint32_t crc32_of(const std::string& s) {
  uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char ch : s) {
    crc ^= ch;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

// `bytes` with the chunk at `offset` (its length field) given a correct CRC again.
std::string fix_crc(std::string bytes, size_t offset) {
  uint32_t n = test::be32(bytes, offset);
  uint32_t crc = crc32_of(bytes.substr(offset + 4, 4 + n));
  for (int i = 0; i < 4; ++i) bytes[offset + 8 + n + size_t(i)] = char(crc >> (24 - 8 * i));
  return bytes;
}

void expect_read_error(const std::string& path, const std::string& bytes, const std::string& what) {
  test::write_bytes(path, bytes);
  try {
    read_image(path);
    ADD_FAILURE() << what << ": no error";
  } catch (const Error& e) {
    std::string m = e.what(), prefix = "cannot read " + path + ": ";
    EXPECT_EQ(m.rfind(prefix, 0), 0u) << what << ": " << m;
    EXPECT_GT(m.size(), prefix.size() + 3) << what << ": " << m;
  }
  auto data = reinterpret_cast<const unsigned char*>(bytes.data());
  EXPECT_THROW(decode_image_memory(data, bytes.size(), ".png"), Error) << what;
}

TEST(PngRead, HighlyCompressedImagesDecode) {
  // The forged-size check bounds the bytes the file stores, not the decoded
  // ones: a constant 1-bit image expands 8x on decoding and its file is tiny
  // (a 126-byte palette PNG of 512x512 once failed the check).
  ScratchDir dir("pngflat");
  const Layout gray1{"gray1", PNG_COLOR_TYPE_GRAY, 1, false, false};
  write_layout(dir.file("flat.png"), gray1, 4096, 2048, 0xFF);
  size_t bytes = test::read_bytes(dir.file("flat.png")).size();
  EXPECT_LT(bytes, 4096u * 2048u / 1100u);  // decoded 8-bit bytes per file byte above 1100
  DecodedImage d = decode_image_file(dir.file("flat.png"));
  ASSERT_EQ(d.width, 4096);
  EXPECT_EQ(d.ints.back(), 255);
  Image flat(2048, 1024, 1, 0.5f);  // and write_image's own most compressible output
  write_image(dir.file("gray.png"), flat);
  EXPECT_NEAR(read_image(dir.file("gray.png")).at(2047, 1023, 0), 188 / 255.0, 1e-7);
}

TEST(PngRead, CorruptAndTruncatedFilesAreErrors) {
  ScratchDir dir("pngcorrupt");
  std::string good_path = dir.file("good.png");
  ImageWriteOptions opts;
  opts.alpha = true;
  write_image(good_path, test_image(64, 48, 4), opts);
  const std::string good = test::read_bytes(good_path);
  ASSERT_NO_THROW(read_image(good_path));
  std::string bad = dir.file("bad.png");
  for (size_t n : {size_t(0), size_t(5), size_t(8), size_t(20), size_t(33), size_t(60),
                   good.size() / 2, good.size() - 13, good.size() - 1})
    expect_read_error(bad, good.substr(0, n), "truncated to " + std::to_string(n) + " bytes");

  std::string ihdr = good;
  ihdr[16 + 3] ^= 0x40;  // IHDR width: the CRC no longer matches
  expect_read_error(bad, ihdr, "IHDR CRC");

  std::string huge = good;  // a consistent header promising 100000 x 100000 pixels
  for (size_t at : {size_t(16), size_t(20)}) {
    huge[at] = 0, huge[at + 1] = 1, huge[at + 2] = char(0x86), huge[at + 3] = char(0xA0);
  }
  expect_read_error(bad, fix_crc(huge, 8), "forged size");

  size_t idat = good.find("IDAT") - 4;
  std::string data = good;
  for (size_t i = idat + 8 + 10; i < idat + 8 + 40; ++i) data[i] = char(data[i] ^ 0x5A);
  expect_read_error(bad, fix_crc(data, idat), "corrupt deflate stream");
  expect_read_error(bad, good.substr(0, 8) + std::string(200, 'x'), "garbage after the signature");
}

}  // namespace
}  // namespace lucent
