// Checks our PNG encoding against POV-Ray itself: renders flat-coloured pixels
// with the installed `povray` (skipped when it is missing) and requires every
// 8- and 16-bit code, including values at rounding boundaries, to match ours.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/image/image_io.h"
#include "core/image/image_metrics.h"
#include "tests/image/image_test_util.h"

namespace lucent {
namespace {

using test::ScratchDir;

constexpr int kW = 16, kH = 8;  // one pixel per box; 384 channel values

double srgb_decode_exact(double e) {
  return e < 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}

// Linear values to test: clipping, the linear/power boundary, values whose
// encoding lands right on a rounding boundary (either side), then a spread.
std::vector<float> test_values() {
  std::vector<float> v = {0.0f,
                          1.0f,
                          0.5f,
                          0.2f,
                          -0.1f,
                          1.5f,
                          1e-6f,
                          0.0031308f,
                          std::nextafter(0.0031308f, 0.0f),
                          std::nextafter(0.0031308f, 1.0f)};
  for (int k = 0; k < 255; k += 4) {
    float edge = float(srgb_decode_exact((k + 0.5) / 255.0));
    v.push_back(edge);
    v.push_back(std::nextafter(edge, 0.0f));
    v.push_back(std::nextafter(edge, 1.0f));
  }
  for (int k = 0; k < 60000; k += 1500) v.push_back(float(srgb_decode_exact((k + 0.5) / 65535.0)));
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> dist(0.0f, 1.0f);
  while (v.size() < size_t(kW * kH * 3)) v.push_back(dist(rng));
  v.resize(size_t(kW * kH * 3));
  return v;
}

Image linear_image(const std::vector<float>& v) {
  Image img(kW, kH, 4, 1.0f);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = v[size_t((y * kW + x) * 3 + c)];
  return img;
}

// A scene whose pixel (x, y) is exactly the linear colour of img(x, y).
std::string scene_for(const Image& img) {
  std::string s =
      "#version 3.7;\n"
      "global_settings { assumed_gamma 1.0 ambient_light 1 }\n"
      "camera { orthographic location <8, 4, -10> direction z right x*16 up y*8 "
      "look_at <8, 4, 0> }\n";
  char buf[256];
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      std::snprintf(buf, sizeof buf,
                    "box { <%d, %d, 0>, <%d, %d, 1> pigment { color rgb <%.9g, %.9g, %.9g> } "
                    "finish { ambient 1 diffuse 0 specular 0 phong 0 } }\n",
                    x, kH - 1 - y, x + 1, kH - y, double(img.at(x, y, 0)), double(img.at(x, y, 1)),
                    double(img.at(x, y, 2)));
      s += buf;
    }
  return s;
}

class PovRayPng : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::have_program("povray")) GTEST_SKIP() << "povray is not installed";
  }

  // Renders `scene` at `bits` per channel; returns the PNG's path.
  std::string render(const ScratchDir& dir, const std::string& scene, int bits) {
    std::ofstream(dir.file("scene.pov")) << scene;
    std::string out = "pov" + std::to_string(bits) + ".png";
    std::string cmd = "cd " + test::shell_quote(dir.path().string()) + " && povray +W" +
                      std::to_string(kW) + " +H" + std::to_string(kH) +
                      " -D Antialias=off Output_Alpha=off +FN" + std::to_string(bits) +
                      " File_Gamma=sRGB Dither=off scene.pov +O" + out + " > povray.log 2>&1";
    int rc = test::run_shell(cmd);
    if (rc != 0) ADD_FAILURE() << "povray failed:\n" << test::read_bytes(dir.file("povray.log"));
    return dir.file(out);
  }

  void check_bits(int bits) {
    ScratchDir dir("povray");
    std::vector<float> values = test_values();
    Image linear = linear_image(values);
    std::string pov_png = render(dir, scene_for(linear), bits);
    ASSERT_TRUE(test::fs::exists(pov_png));
    Image pov = read_image(pov_png);
    ASSERT_EQ(pov.width, kW);
    ASSERT_EQ(pov.height, kH);

    // Every code POV-Ray wrote is what our encoder computes.
    const uint32_t max = bits == 8 ? 255 : 65535;
    int mismatches = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        for (int c = 0; c < 3; ++c) {
          uint32_t got = uint32_t(std::lround(pov.at(x, y, c) * double(max)));
          uint32_t want = quantize(srgb_encode(linear.at(x, y, c)), max);
          if (got != want && ++mismatches <= 10)
            ADD_FAILURE() << "linear " << linear.at(x, y, c) << " (pixel " << x << "," << y
                          << " channel " << c << "): povray " << got << ", ours " << want;
        }
    EXPECT_EQ(mismatches, 0);

    // And our PNG of the same linear image holds the same values.
    ImageWriteOptions opts;
    opts.bits = bits;
    write_image(dir.file("ours.png"), linear, opts);
    ImageDiff d = compare_images(read_image(dir.file("ours.png")), pov);
    EXPECT_TRUE(d.identical()) << "max error " << d.max_abs * max << " codes at " << d.max_x << ","
                               << d.max_y;

    // Both files say they are sRGB (POV-Ray: sRGB + gAMA 1/2.2).
    for (const std::string& file : {pov_png, dir.file("ours.png")}) {
      auto chunks = test::png_chunks(test::read_bytes(file));
      ASSERT_FALSE(chunks.empty()) << file;
      EXPECT_EQ(uint8_t(chunks.front().data[8]), bits) << file;
      EXPECT_EQ(uint8_t(chunks.front().data[9]), 2) << file;  // RGB
      EXPECT_NE(test::find_chunk(chunks, "sRGB"), nullptr) << file;
      const test::PngChunk* gama = test::find_chunk(chunks, "gAMA");
      ASSERT_NE(gama, nullptr) << file;
      EXPECT_EQ(test::be32(gama->data, 0), 45455u) << file;
    }
  }
};

TEST_F(PovRayPng, EightBitCodesMatch) {
  check_bits(8);
}

TEST_F(PovRayPng, SixteenBitCodesMatch) {
  check_bits(16);
}

// The documented reference points, straight from a POV-Ray render.
TEST_F(PovRayPng, KnownPoints) {
  ScratchDir dir("povray-known");
  Image img(kW, kH, 4, 1.0f);
  img.set(0, 0, 0.5f, 0.0031308f, 0.2f);
  img.set(1, 0, 1.0f, 0.0f, 2.0f);
  Image pov = read_image(render(dir, scene_for(img), 8));
  EXPECT_NEAR(pov.at(0, 0, 0) * 255.0, 188.0, 1e-4);
  EXPECT_NEAR(pov.at(0, 0, 1) * 255.0, 10.0, 1e-4);
  EXPECT_NEAR(pov.at(0, 0, 2) * 255.0, 124.0, 1e-4);
  EXPECT_NEAR(pov.at(1, 0, 0) * 255.0, 255.0, 1e-4);
  EXPECT_NEAR(pov.at(1, 0, 1) * 255.0, 0.0, 1e-4);
  EXPECT_NEAR(pov.at(1, 0, 2) * 255.0, 255.0, 1e-4);
  EXPECT_NEAR(pov.at(2, 0, 0) * 255.0, 255.0, 1e-4);  // the white background boxes
}

}  // namespace
}  // namespace lucent
