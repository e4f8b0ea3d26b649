// Checks the sampler against the real POV-Ray 3.7 binary: renders a flat
// scene whose colour is a known function of the image position with
// `povray` (16-bit linear PPM), predicts every pixel with an analytic trace
// function and our sampler, and compares pixel values and POV-Ray's
// "Pixels" / "Samples" statistics. Skipped when `povray` is not installed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/sampling/pixel_sampler.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 48;
constexpr int kHeight = 36;

// The scene: an orthographic camera one pixel per unit, looking at a plane
// painted by a function of (x, y): a bright disc, a faint disc that sits just
// under the threshold against its surroundings, and a slanted edge between a
// ramp and a flat grey. ambient 1 / diffuse 0 makes the pixel colour the
// pigment value.
const char* kScene = R"(#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0,0,-1> direction <0,0,1> right <48,0,0> up <0,36,0> }
plane { z, 0
  pigment { function {
    select((x-3.3)*(x-3.3)+(y-1.7)*(y-1.7)-81, 0.85,
      select((x+12)*(x+12)+(y+9)*(y+9)-36, 0.2,
        select(0.6*x+y-4.1, 0.1+0.004*(x+24), 0.45))) }
    color_map { [0 rgb 0] [1 rgb 1] } }
  finish { ambient 1 diffuse 0 } }
)";

double scene_value(double x, double y) {
  if ((x - 3.3) * (x - 3.3) + (y - 1.7) * (y - 1.7) - 81 < 0) return 0.85;
  if ((x + 12) * (x + 12) + (y + 9) * (y + 9) - 36 < 0) return 0.2;
  if (0.6 * x + y - 4.1 < 0) return 0.1 + 0.004 * (x + 24);
  return 0.45;
}

// POV-Ray's orthographic camera at film position (fx, fy) = POV (fx - 0.5, fy - 0.5).
SampleColor trace_scene(double fx, double fy) {
  const double x0 = fx / kWidth - 0.5;
  const double y0 = ((kHeight - 1) - (fy - 1.0)) / kHeight - 0.5;
  const double v = scene_value(x0 * kWidth, y0 * kHeight);
  return SampleColor(v, v, v, 0.0);
}

struct PovRender {
  std::vector<double> grey;  // linear, row 0 at the top
  long long pixels = -1, samples = -1;
};

bool have_povray() {
  return std::system("povray --version >/dev/null 2>&1") == 0;
}

fs::path scratch_dir() {
  return fs::temp_directory_path() / ("lucent_sampler_pov_" + std::to_string(::getpid()));
}

PovRender run_povray(const std::string& options, const std::string& name) {
  PovRender out;
  const fs::path dir = scratch_dir();
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.pov", image = dir / (name + ".ppm"),
                 log = dir / (name + ".log");
  std::ofstream(scene) << kScene;
  const std::string cmd = "povray +I" + scene.string() + " +O" + image.string() +
                          " +FP16 File_Gamma=1.0 -D +W" + std::to_string(kWidth) + " +H" +
                          std::to_string(kHeight) + " " + options + " >" + log.string() + " 2>&1";
  if (std::system(cmd.c_str()) != 0) return out;
  std::ifstream in(image, std::ios::binary);
  std::string magic, token;
  in >> magic;
  int dims[3], got = 0;
  while (got < 3 && in >> token) {
    if (token[0] == '#') {
      std::getline(in, token);
      continue;
    }
    dims[got++] = std::stoi(token);
  }
  in.get();
  if (magic != "P6" || got != 3 || dims[0] != kWidth || dims[1] != kHeight || dims[2] != 65535)
    return out;
  std::vector<unsigned char> bytes(size_t(kWidth) * kHeight * 6);
  in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size()));
  for (size_t i = 0; i < size_t(kWidth) * kHeight; ++i)
    out.grey.push_back(((bytes[i * 6] << 8) | bytes[i * 6 + 1]) / 65535.0);  // red channel
  std::ifstream logfile(log);
  std::stringstream text;
  text << logfile.rdbuf();
  const std::string s = text.str();
  const size_t at = s.find("Pixels:");
  if (at != std::string::npos)
    std::sscanf(s.c_str() + at, "Pixels: %lld Samples: %lld", &out.pixels, &out.samples);
  return out;
}

struct Config {
  const char* options;
  AaSettings settings;
};

AaSettings aa(double threshold, int depth, bool jitter, double amount, int block,
              double gamma = 2.5) {
  AaSettings s;
  s.mode = AaSettings::Mode::Adaptive;
  s.threshold = threshold;
  s.depth = depth;
  s.jitter = jitter;
  s.jitter_amount = amount;
  s.block_size = block;
  s.gamma = gamma;
  return s;
}

Film predict(const AaSettings& s, SamplerCounts* counts) {
  Film film(kWidth, kHeight);
  SamplerCounts local;
  for (const BlockRect& b : make_blocks(kWidth, kHeight, s.block_size))
    render_block(s, b, trace_scene, film, local);
  if (counts) *counts = local;
  return film;
}

// Pixels whose value has the same 16-bit code as POV-Ray's.
int matching_pixels(const Film& film, const PovRender& pov, double* worst = nullptr,
                    int* worst_x = nullptr, int* worst_y = nullptr) {
  int exact = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const double err = std::fabs(film.get(x, y).x - pov.grey[size_t(y) * kWidth + x]) * 65535.0;
      if (err <= 0.51) ++exact;
      if (worst && err > *worst) *worst = err, *worst_x = x, *worst_y = y;
    }
  }
  return exact;
}

TEST(PixelSamplerVsPovRay, PixelsAndStatisticsMatch) {
  if (!have_povray()) GTEST_SKIP() << "povray is not installed";
  const Config configs[] = {
      {"-A", AaSettings{}},
      {"+A0.3 -J +R3", aa(0.3, 3, false, 1.0, 32)},
      {"+A0.3 +J +R3", aa(0.3, 3, true, 1.0, 32)},
      {"+A0.1 +J0.6 +R4 +BS8", aa(0.1, 4, true, 0.6, 8)},
      {"+A0.2 +J +R2 +BS5 +AG1.8", aa(0.2, 2, true, 1.0, 5, 1.8)},
      {"+A0.05 -J +R1 +BS4", aa(0.05, 1, false, 1.0, 4)},
  };
  int tag = 0;
  for (const Config& c : configs) {
    SCOPED_TRACE(c.options);
    const PovRender pov = run_povray(c.options, std::to_string(tag++));
    ASSERT_EQ(pov.grey.size(), size_t(kWidth) * kHeight) << "povray did not render";
    SamplerCounts counts;
    const Film film = predict(c.settings, &counts);
    int worst_x = -1, worst_y = -1;
    double worst = 0.0;
    const int exact = matching_pixels(film, pov, &worst, &worst_x, &worst_y);
    std::printf(
        "[ povray %-26s ] %d/%d pixels match, worst %.2f/65535 at (%d,%d); "
        "Pixels %lld/%llu Samples %lld/%llu (pov/ours), supersampled %llu\n",
        c.options, exact, kWidth * kHeight, worst, worst_x, worst_y, pov.pixels,
        (unsigned long long)(counts.camera_samples - counts.aa_samples), pov.samples,
        (unsigned long long)counts.aa_samples, (unsigned long long)counts.supersampled_pixels);
    EXPECT_EQ(exact, kWidth * kHeight);
    EXPECT_EQ(pov.pixels, (long long)(counts.camera_samples - counts.aa_samples));
    EXPECT_EQ(pov.samples, (long long)counts.aa_samples);
    // The comparison can tell jitter from no jitter: predicting a jittered
    // render without jitter gets edge pixels wrong.
    if (c.settings.jitter) {
      AaSettings plain = c.settings;
      plain.jitter = false;
      const int unjittered = matching_pixels(predict(plain, nullptr), pov);
      std::printf("    predicted without jitter: %d/%d match\n", unjittered, kWidth * kHeight);
      EXPECT_LT(unjittered, kWidth * kHeight - 20);
    }
  }
  std::error_code ignored;
  fs::remove_all(scratch_dir(), ignored);
}

}  // namespace
}  // namespace lucent
