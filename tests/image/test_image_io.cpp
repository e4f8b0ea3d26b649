// Tests of image file I/O: POV-Ray-compatible sRGB quantisation, PNG 8/16-bit
// and EXR round trips, PNG chunks, NaN handling, atomic writes, read errors.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <cmath>
#include <csignal>
#include <limits>

#include "core/image/image_io.h"
#include "tests/image/image_test_util.h"

namespace lucent {
namespace {

using test::ScratchDir;

// Linear inputs and the 8- and 16-bit codes POV-Ray 3.7 writes for them
// (all taken from PNGs rendered by povray 3.7 with +FN8 and +FN16).
struct KnownCode {
  float linear;
  uint32_t code8, code16;
};
const KnownCode kKnown[] = {
    {0.0f, 0, 0},       {0.5f, 188, 48192}, {0.0031308f, 10, 2651},
    {0.2f, 124, 31754}, {1.0f, 255, 65535}, {2.5f, 255, 65535},
    {-0.25f, 0, 0},     {0.001f, 3, 847},   {0.8f, 231, 59396},
};

Image known_row() {
  Image img(int(std::size(kKnown)), 1, 4, 1.0f);
  for (int x = 0; x < img.width; ++x)
    img.set(x, 0, kKnown[x].linear, kKnown[x].linear, kKnown[x].linear);
  return img;
}

TEST(SrgbEncode, MatchesPovRayCodes) {
  for (const KnownCode& k : kKnown) {
    EXPECT_EQ(quantize(srgb_encode(k.linear), 255), k.code8) << "linear " << k.linear;
    EXPECT_EQ(quantize(srgb_encode(k.linear), 65535), k.code16) << "linear " << k.linear;
  }
}

TEST(SrgbEncode, LinearSegmentEndsAtThreshold) {
  // At and below 0.0031308 the curve is 12.92 x; just above, the power segment.
  EXPECT_FLOAT_EQ(srgb_encode(0.0031308f), 0.0031308f * 12.92f);
  EXPECT_FLOAT_EQ(srgb_encode(0.001f), 0.01292f);
  float above = std::nextafter(0.0031308f, 1.0f);
  EXPECT_FLOAT_EQ(srgb_encode(above), 1.055f * std::pow(above, 1.0f / 2.4f) - 0.055f);
  EXPECT_NEAR(srgb_encode(above), srgb_encode(0.0031308f), 1e-6);  // continuous
  EXPECT_NEAR(srgb_decode(srgb_encode(0.37f)), 0.37f, 1e-6);
  EXPECT_NEAR(srgb_decode(srgb_encode(0.002f)), 0.002f, 1e-9);
}

TEST(Quantize, RoundsHalfUpAndClips) {
  EXPECT_EQ(quantize(0.5f, 1), 1u);  // floor(0.5 + 0.5)
  EXPECT_EQ(quantize(0.49f, 1), 0u);
  EXPECT_EQ(quantize(0.25f, 2), 1u);  // exactly half way: up
  EXPECT_EQ(quantize(1.7f, 255), 255u);
  EXPECT_EQ(quantize(-3.0f, 255), 0u);
  EXPECT_EQ(quantize(std::numeric_limits<float>::quiet_NaN(), 255), 0u);
  EXPECT_EQ(quantize(100.4f / 255.0f, 255), 100u);
  EXPECT_EQ(quantize(100.6f / 255.0f, 255), 101u);
}

void expect_codes(const Image& back, int bits) {
  double max = bits == 8 ? 255.0 : 65535.0;
  ASSERT_EQ(back.channels, 4);
  for (int x = 0; x < back.width; ++x)
    for (int c = 0; c < 3; ++c) {
      uint32_t want = bits == 8 ? kKnown[x].code8 : kKnown[x].code16;
      EXPECT_NEAR(back.at(x, 0, c), want / max, 1e-7) << "x " << x << " c " << c;
    }
}

TEST(PngWrite, EightBitRoundTrip) {
  ScratchDir dir("png8");
  write_image(dir.file("a.png"), known_row());
  Image back = read_image(dir.file("a.png"));
  EXPECT_EQ(back.width, int(std::size(kKnown)));
  EXPECT_EQ(back.height, 1);
  expect_codes(back, 8);
  EXPECT_FLOAT_EQ(back.at(0, 0, 3), 1.0f);  // no alpha written, reads as 1
}

TEST(PngWrite, SixteenBitRoundTrip) {
  ScratchDir dir("png16");
  ImageWriteOptions opts;
  opts.bits = 16;
  write_image(dir.file("a.png"), known_row(), opts);
  expect_codes(read_image(dir.file("a.png")), 16);
}

TEST(PngWrite, ChunksAndHeader) {
  ScratchDir dir("pngchunks");
  write_image(dir.file("a.png"), known_row());
  auto chunks = test::png_chunks(test::read_bytes(dir.file("a.png")));
  ASSERT_FALSE(chunks.empty());
  EXPECT_EQ(chunks.front().type, "IHDR");
  const std::string& ihdr = chunks.front().data;
  EXPECT_EQ(test::be32(ihdr, 0), std::size(kKnown));
  EXPECT_EQ(test::be32(ihdr, 4), 1u);
  EXPECT_EQ(uint8_t(ihdr[8]), 8);  // bit depth
  EXPECT_EQ(uint8_t(ihdr[9]), 2);  // colour type RGB, like POV-Ray without +UA
  // POV-Ray writes sRGB (perceptual) and gAMA 1/2.2; we must at least flag sRGB.
  const test::PngChunk* srgb = test::find_chunk(chunks, "sRGB");
  ASSERT_NE(srgb, nullptr);
  const test::PngChunk* gama = test::find_chunk(chunks, "gAMA");
  ASSERT_NE(gama, nullptr);
  EXPECT_EQ(test::be32(gama->data, 0), 45455u);

  ImageWriteOptions opts;
  opts.bits = 16;
  write_image(dir.file("b.png"), known_row(), opts);
  auto chunks16 = test::png_chunks(test::read_bytes(dir.file("b.png")));
  ASSERT_FALSE(chunks16.empty());
  EXPECT_EQ(uint8_t(chunks16.front().data[8]), 16);
}

TEST(PngWrite, AlphaIsStraightAndLinear) {
  ScratchDir dir("pngalpha");
  Image img(2, 1, 4);
  img.set(0, 0, 0.5f, 0.2f, 0.0f, 0.25f);
  img.set(1, 0, 1.0f, 1.0f, 1.0f, 0.0f);
  ImageWriteOptions opts;
  opts.alpha = true;
  write_image(dir.file("a.png"), img, opts);
  auto chunks = test::png_chunks(test::read_bytes(dir.file("a.png")));
  ASSERT_FALSE(chunks.empty());
  EXPECT_EQ(uint8_t(chunks.front().data[9]), 6);  // RGBA
  Image back = read_image(dir.file("a.png"));
  EXPECT_NEAR(back.at(0, 0, 0), 188 / 255.0, 1e-7);  // not premultiplied by alpha
  EXPECT_NEAR(back.at(0, 0, 1), 124 / 255.0, 1e-7);
  EXPECT_NEAR(back.at(0, 0, 3), 64 / 255.0, 1e-7);  // floor(63.75 + 0.5)
  EXPECT_NEAR(back.at(1, 0, 0), 1.0, 1e-7);         // colour kept under zero alpha
  EXPECT_NEAR(back.at(1, 0, 3), 0.0, 1e-7);
}

TEST(PngWrite, GrayImageReadsBackAsRgb) {
  ScratchDir dir("pnggray");
  Image gray(3, 2, 1);
  gray.pixels = {0.0f, 0.5f, 1.0f, 0.2f, 0.0031308f, 0.8f};
  write_image(dir.file("g.png"), gray);
  auto chunks = test::png_chunks(test::read_bytes(dir.file("g.png")));
  ASSERT_FALSE(chunks.empty());
  EXPECT_EQ(uint8_t(chunks.front().data[9]), 0);  // grayscale PNG
  Image back = read_image(dir.file("g.png"));
  ASSERT_EQ(back.channels, 4);
  EXPECT_NEAR(back.at(1, 0, 0), 188 / 255.0, 1e-7);
  EXPECT_NEAR(back.at(1, 0, 1), 188 / 255.0, 1e-7);
  EXPECT_NEAR(back.at(1, 0, 2), 188 / 255.0, 1e-7);
  EXPECT_NEAR(back.at(1, 1, 2), 10 / 255.0, 1e-7);
  EXPECT_FLOAT_EQ(back.at(2, 1, 3), 1.0f);
}

TEST(ExrWrite, FloatRoundTripIsExact) {
  ScratchDir dir("exr");
  Image img(7, 5, 4);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> dist(-2.0f, 40.0f);
  for (float& v : img.pixels) v = dist(rng);
  img.at(3, 2, 1) = 1e-30f;
  ImageWriteOptions opts;
  opts.half_float = false;
  opts.alpha = true;
  write_image(dir.file("a.exr"), img, opts);
  Image back = read_image(dir.file("a.exr"));
  ASSERT_EQ(back.width, 7);
  ASSERT_EQ(back.height, 5);
  for (size_t i = 0; i < img.pixels.size(); ++i) ASSERT_EQ(back.pixels[i], img.pixels[i]) << i;
}

TEST(ExrWrite, HalfRoundTripKeepsRepresentableValues) {
  ScratchDir dir("exrhalf");
  Image img(4, 1, 3);
  img.pixels = {0.5f, 0.25f, 1.5f, 1024.0f, -2.0f, 0.0f, 0.125f, 3.0f, 7.5f, 1.0f, 0.75f, 100.0f};
  write_image(dir.file("h.exr"), img);  // half by default, no alpha
  Image back = read_image(dir.file("h.exr"));
  for (int x = 0; x < 4; ++x) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(back.at(x, 0, c), img.at(x, 0, c));
    EXPECT_EQ(back.at(x, 0, 3), 1.0f);
  }
}

TEST(Write, NonFiniteValuesBecomeZero) {
  ScratchDir dir("nan");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  Image img(3, 1, 4, 1.0f);
  img.set(0, 0, nan, 0.5f, inf, 1.0f);
  img.set(1, 0, -inf, nan, 0.5f, 1.0f);
  img.set(2, 0, 0.5f, 0.5f, 0.5f, nan);
  ImageWriteOptions opts;
  opts.alpha = true;
  write_image(dir.file("n.png"), img, opts);
  Image png = read_image(dir.file("n.png"));
  EXPECT_EQ(png.at(0, 0, 0), 0.0f);
  EXPECT_EQ(png.at(0, 0, 2), 0.0f);  // +inf is not "bright", it is 0
  EXPECT_NEAR(png.at(0, 0, 1), 188 / 255.0, 1e-7);
  EXPECT_EQ(png.at(1, 0, 0), 0.0f);
  EXPECT_EQ(png.at(1, 0, 1), 0.0f);
  EXPECT_EQ(png.at(2, 0, 3), 0.0f);

  opts.half_float = false;
  write_image(dir.file("n.exr"), img, opts);
  Image exr = read_image(dir.file("n.exr"));
  for (float v : exr.pixels) EXPECT_TRUE(std::isfinite(v));
  EXPECT_EQ(exr.at(0, 0, 0), 0.0f);
  EXPECT_EQ(exr.at(0, 0, 2), 0.0f);
  EXPECT_EQ(exr.at(1, 0, 0), 0.0f);
  EXPECT_EQ(exr.at(0, 0, 1), 0.5f);

  // Too large for a half float: clamped to the largest half, not infinity.
  Image big(1, 1, 3, 1e6f);
  big.at(0, 0, 1) = -1e6f;
  write_image(dir.file("big.exr"), big);
  Image back = read_image(dir.file("big.exr"));
  EXPECT_EQ(back.at(0, 0, 0), 65504.0f);
  EXPECT_EQ(back.at(0, 0, 1), -65504.0f);
}

TEST(Write, OtherFormatsRoundTrip) {
  ScratchDir dir("formats");
  ImageWriteOptions opts;
  opts.bits = 16;
  write_image(dir.file("a.tif"), known_row(), opts);
  expect_codes(read_image(dir.file("a.tif")), 16);
  write_image(dir.file("a.TGA"), known_row());
  expect_codes(read_image(dir.file("a.TGA")), 8);
  write_image(dir.file("a.hdr"), known_row());
  Image hdr = read_image(dir.file("a.hdr"));
  EXPECT_NEAR(hdr.at(1, 0, 0), 0.5, 0.5 / 128);  // RGBE: 8-bit mantissa
  EXPECT_NEAR(hdr.at(5, 0, 0), 2.5, 2.5 / 128);
}

TEST(Write, UnknownExtensionIsAnError) {
  ScratchDir dir("ext");
  try {
    write_image(dir.file("a.xyz"), known_row());
    FAIL() << "no error for .xyz";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write " + dir.file("a.xyz")), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("unknown image format '.xyz'"), std::string::npos);
  }
  EXPECT_THROW(write_image(dir.file("noext"), known_row()), Error);
  EXPECT_TRUE(dir.entries().empty());
  EXPECT_FALSE(is_writable_image_path("a.xyz"));
  EXPECT_TRUE(is_writable_image_path("A.PNG"));
}

TEST(Write, MissingFolderIsAnError) {
  std::string path = "/nonexistent-lucent-folder/sub/a.png";
  try {
    write_image(path, known_row());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot write " + path + ": ", 0), 0u) << e.what();
  }
}

TEST(Write, ReplacesExistingFileWithOrdinaryPermissions) {
  ScratchDir dir("replace");
  std::string path = dir.file("a.png");
  test::write_bytes(path, "old contents");
  write_image(path, known_row());
  expect_codes(read_image(path), 8);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.png"});  // no temporary left
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  mode_t mask = ::umask(022);
  ::umask(mask);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);
}

// A write that fails half way (file size limit) must leave the old file alone.
void expect_failed_write_is_harmless(const std::string& ext) {
  ScratchDir dir("atomic");
  std::string name = "a" + ext, path = dir.file(name);
  write_image(path, known_row());
  std::string before = test::read_bytes(path);
  ASSERT_FALSE(before.empty());

  Image noise(256, 256, 4, 1.0f);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> dist(0.0f, 1.0f);
  for (float& v : noise.pixels) v = dist(rng);

  struct rlimit old_limit {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = old_limit;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  std::string message;
  try {
    write_image(path, noise);
  } catch (const Error& e) {
    threw = true;
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);

  EXPECT_TRUE(threw) << ext << ": a truncated write was not reported";
  EXPECT_EQ(message.rfind("cannot write " + path + ": ", 0), 0u) << message;
  EXPECT_TRUE(test::read_bytes(path) == before) << ext << ": the target was changed";
  EXPECT_EQ(dir.entries(), std::vector<std::string>{name});
}

TEST(Write, FailedWriteLeavesTargetUntouched) {
  expect_failed_write_is_harmless(".png");
  expect_failed_write_is_harmless(".exr");
  expect_failed_write_is_harmless(".tif");  // written by OIIO in place, then verified
}

TEST(Write, ReadOnlyFolderLeavesTargetUntouched) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: folder permissions are not enforced";
  ScratchDir dir("readonly");
  std::string path = dir.file("a.png");
  write_image(path, known_row());
  std::string before = test::read_bytes(path);
  ::chmod(dir.path().c_str(), 0555);
  EXPECT_THROW(write_image(path, Image(4, 4, 4, 0.3f)), Error);
  ::chmod(dir.path().c_str(), 0755);
  EXPECT_TRUE(test::read_bytes(path) == before) << "the target was changed";
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.png"});
}

TEST(Read, MissingFileNamesThePath) {
  try {
    read_image("/nonexistent-lucent/missing.png");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read /nonexistent-lucent/missing.png: "),
              std::string::npos);
  }
}

TEST(Read, GarbageFileGivesOiioReason) {
  ScratchDir dir("garbage");
  std::string path = dir.file("bad.png");
  test::write_bytes(path, "this is not a png file at all");
  try {
    read_image(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    std::string m = e.what();
    EXPECT_EQ(m.rfind("cannot read " + path + ": ", 0), 0u) << m;
    EXPECT_GT(m.size(), ("cannot read " + path + ": ").size() + 3) << m;  // a reason follows
  }
  EXPECT_THROW(read_image(dir.path().string()), Error);  // a folder
}

}  // namespace
}  // namespace lucent
