// Pattern values against POV-Ray itself: each case renders a small
// orthographic view of the plane z = 0 in POV-Ray, the pigment going through
// a black-to-white colour map with ambient 1 and no lights, written as a
// 16-bit linear PPM (File_Gamma 1), and compares every pixel with Lucent's
// Pigment at the same point (POV-Ray's orthographic pixel centres). Skips,
// saying so, when povray is not installed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "core/materials/pigment.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;

constexpr int kSize = 32;  // pixels per side
// A 16-bit channel is within half a step of the value; POV-Ray's colours
// are single precision, so values on a rounding tie may land either side.
// Measured: at most 0.505 steps for every case here; 0.55 leaves a margin
// far below any real pattern difference.
constexpr double kMaxError = 0.55 / 65535.0;

struct View {
  double cx, cy, w, h;  // camera location (x, y) and right/up lengths
  // false: the plane z = 0 seen along +z (points (x, y, 0)); true: the
  // plane y = 0 seen from above, up being +z (points (x, 0, y)), for the
  // patterns that live in x-z (hexagon) or need z to vary (brick).
  bool top = false;
};

bool have_povray() {
  return std::system("povray --version >/dev/null 2>&1") == 0;
}

// Reads a binary 16-bit PPM (P6, maxval 65535, comments allowed) as the red
// channel in [0, 1]; empty on failure.
std::vector<double> read_ppm16_red(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  in >> magic;
  if (magic != "P6") return {};
  int vals[3], n = 0;
  while (n < 3 && in) {
    in >> std::ws;
    if (in.peek() == '#') {
      std::string line;
      std::getline(in, line);
      continue;
    }
    in >> vals[n++];
  }
  if (n != 3 || vals[2] != 65535) return {};
  in.get();  // the single whitespace after the header
  std::vector<double> red;
  for (int i = 0; i < vals[0] * vals[1]; ++i) {
    unsigned char b[6];
    if (!in.read(reinterpret_cast<char*>(b), 6)) return {};
    red.push_back(((b[0] << 8) | b[1]) / 65535.0);
  }
  return red;
}

// POV-Ray's render of `pigment { <body> color_map { [0 rgb 0][1 rgb 1] } }`.
std::vector<double> povray_values(const std::string& name, const std::string& body, const View& v,
                                  const std::string& globals) {
  fs::path dir = fs::path(LUCENT_BINARY_DIR) / "test_patterns_povray";
  fs::create_directories(dir);
  fs::path pov = dir / (name + ".pov"), ppm = dir / (name + ".ppm");
  std::ofstream out(pov);
  out << "#version 3.7;\nglobal_settings { assumed_gamma 1.0 " << globals << " }\n";
  if (v.top) {
    out << "camera { orthographic location <" << v.cx << ", 1, " << v.cy << "> direction -y "
        << "right <" << v.w << ", 0, 0> up <0, 0, " << v.h << "> }\n"
        << "plane { y, 0 pigment { " << body << " } finish { ambient 1 diffuse 0 } }\n";
  } else {
    out << "camera { orthographic location <" << v.cx << ", " << v.cy << ", -1> direction z "
        << "right <" << v.w << ", 0, 0> up <0, " << v.h << ", 0> }\n"
        << "plane { z, 0 pigment { " << body << " } finish { ambient 1 diffuse 0 } }\n";
  }
  out.close();
  fs::remove(ppm);
  std::ostringstream cmd;
  cmd << "povray +I" << pov << " +O" << ppm << " +W" << kSize << " +H" << kSize
      << " -A +FP16 File_Gamma=1.0 -D -V -GA >/dev/null 2>&1";
  if (std::system(cmd.str().c_str()) != 0) return {};
  return read_ppm16_red(ppm);
}

// A black-to-white colour map, as in the .pov files.
std::vector<PigmentMapEntry> grey_map() {
  return {{0.0, std::make_shared<PigmentDesc>(PigmentDesc::solid(Color(0.0)))},
          {1.0, std::make_shared<PigmentDesc>(PigmentDesc::solid(Color(1.0)))}};
}

struct Case {
  std::string name;
  std::string body;  // POV-Ray pigment body before the colour map
  std::function<void(PigmentDesc&)> setup;
  View view{0.3, 0.2, 4.0, 4.0};
  std::string globals;
};

int code_mismatches = 0;  // pixels of the last case whose 16-bit codes differ

// Compares one case; returns the maximum absolute difference.
double max_difference(const Case& c) {
  std::string body = c.body;
  bool block =
      body.rfind("hexagon", 0) == 0 || body.rfind("brick", 0) == 0 || body.rfind("checker", 0) == 0;
  const bool own_map = body.find("pigment_map") != std::string::npos;
  if (!block && !own_map) body += " color_map { [0 rgb 0] [1 rgb 1] }";
  std::vector<double> pov = povray_values(c.name, body, c.view, c.globals);
  EXPECT_EQ(pov.size(), size_t(kSize * kSize)) << c.name << ": POV-Ray render failed";
  if (pov.size() != size_t(kSize * kSize)) return 1.0;
  PigmentDesc d;
  c.setup(d);
  if (!block && !own_map) d.map = grey_map();
  Pigment pigment(d);
  double worst = 0.0;
  code_mismatches = 0;
  for (int py = 0; py < kSize; ++py) {
    for (int px = 0; px < kSize; ++px) {
      // POV-Ray's orthographic ray origin for a pixel centre.
      double x0 = (px + 0.5) / kSize - 0.5;
      double y0 = ((kSize - 1) - (py - 0.5)) / kSize - 0.5;
      double a = c.view.cx + x0 * c.view.w, b = c.view.cy + y0 * c.view.h;
      Vec3 p = c.view.top ? Vec3(a, 0.0, b) : Vec3(a, b, 0.0);
      double got = std::clamp(pigment.eval(p).rgb.x, 0.0, 1.0);
      double want = pov[size_t(py * kSize + px)];
      worst = std::max(worst, std::fabs(got - want));
      if (std::lround(got * 65535.0) != std::lround(want * 65535.0)) ++code_mismatches;
    }
  }
  return worst;
}

#define POVRAY_OR_SKIP() \
  if (!have_povray()) GTEST_SKIP() << "povray is not installed: no POV-Ray values to compare"

void check(std::string name, std::string body, std::function<void(PigmentDesc&)> setup,
           View view = {0.3, 0.2, 4.0, 4.0}, std::string globals = {}) {
  const Case c{std::move(name), std::move(body), std::move(setup), view, std::move(globals)};
  double err = max_difference(c);
  std::printf("%-22s max |Lucent - POV-Ray| = %.3g (%.3f/65535), %d of %d codes differ\n",
              c.name.c_str(), err, err * 65535.0, code_mismatches, kSize * kSize);
  EXPECT_LE(err, kMaxError) << c.name;
}

using Setup = std::function<void(PigmentDesc&)>;

Setup kind(PatternKind k, std::function<void(PatternParams&)> params = {}) {
  return [k, params](PigmentDesc& d) {
    d.pattern = k;
    if (params) params(d.params);
  };
}

TEST(PatternsVsPovray, NoisePatterns) {
  POVRAY_OR_SKIP();
  check("bozo", "bozo", kind(PatternKind::Bozo));
  check("bozo_far", "bozo", kind(PatternKind::Bozo), {-37.3, 55.1, 9.0, 7.0});
  check("spotted", "spotted", kind(PatternKind::Spotted));
  check("bumps", "bumps", kind(PatternKind::Bumps));
  check("dents", "dents", kind(PatternKind::Dents));
  check("bozo_gen1", "bozo noise_generator 1",
        kind(PatternKind::Bozo, [](PatternParams& q) { q.noise_generator = 1; }));
  check("bozo_gen3", "bozo noise_generator 3",
        kind(PatternKind::Bozo, [](PatternParams& q) { q.noise_generator = 3; }),
        {-5.3, 7.1, 6.0, 6.0});
  check("granite_gen3", "granite noise_generator 3",
        kind(PatternKind::Granite, [](PatternParams& q) { q.noise_generator = 3; }));
  check("marble_gen3", "marble turbulence 0.7 noise_generator 3",
        kind(PatternKind::Marble, [](PatternParams& q) {
          q.noise_generator = 3;
          q.turbulence = Vec3(0.7);
        }));
  check("wrinkles", "wrinkles", kind(PatternKind::Wrinkles));
  check("bozo_top", "bozo", kind(PatternKind::Bozo), {-3.1, 4.2, 5.0, 5.0, true});
  check("granite", "granite", kind(PatternKind::Granite));
}

TEST(PatternsVsPovray, TurbulentPatterns) {
  POVRAY_OR_SKIP();
  check("marble", "marble", kind(PatternKind::Marble));
  check("marble_turb", "marble turbulence 0.8",
        kind(PatternKind::Marble, [](PatternParams& q) { q.turbulence = Vec3(0.8); }));
  check("marble_octaves", "marble turbulence 1.3 octaves 3 omega 0.7 lambda 2.5",
        kind(PatternKind::Marble, [](PatternParams& q) {
          q.turbulence = Vec3(1.3);
          q.octaves = 3;
          q.omega = 0.7;
          q.lambda = 2.5;
        }));
  check("wood", "wood", kind(PatternKind::Wood));
  check("wood_turb", "wood turbulence <0.1, 0.2, 0>", kind(PatternKind::Wood, [](PatternParams& q) {
          q.turbulence = {0.1, 0.2, 0.0};
        }));
  check("agate", "agate", kind(PatternKind::Agate));
  check("agate_turb", "agate agate_turb 0.6 turbulence 0.3",
        kind(PatternKind::Agate, [](PatternParams& q) {
          q.agate_turb = 0.6;
          q.turbulence = Vec3(0.3);
        }));
  check("bozo_turb", "bozo turbulence 0.5",
        kind(PatternKind::Bozo, [](PatternParams& q) { q.turbulence = Vec3(0.5); }));
  check("gradient_turb", "gradient x turbulence <0.4, 0.2, 0.1> octaves 4",
        kind(PatternKind::Gradient, [](PatternParams& q) {
          q.turbulence = {0.4, 0.2, 0.1};
          q.octaves = 4;
        }));
}

TEST(PatternsVsPovray, ShapePatterns) {
  POVRAY_OR_SKIP();
  check("gradient_x", "gradient x", kind(PatternKind::Gradient));
  check("gradient_xy", "gradient <1, 2, 0>", kind(PatternKind::Gradient, [](PatternParams& q) {
          q.gradient = {1, 2, 0};
        }));
  check("radial", "radial", kind(PatternKind::Radial));
  check("onion", "onion", kind(PatternKind::Onion));
  check("leopard", "leopard", kind(PatternKind::Leopard), {0.5, 0.3, 12.0, 12.0});
  check("boxed", "boxed", kind(PatternKind::Boxed), {0.1, 0.2, 2.5, 2.5});
  check("spherical", "spherical", kind(PatternKind::Spherical), {0.1, 0.2, 2.5, 2.5});
  check("cylindrical", "cylindrical", kind(PatternKind::Cylindrical), {0.1, 0.2, 2.5, 2.5});
  check("ripples", "ripples", kind(PatternKind::Ripples));
  check("waves", "waves", kind(PatternKind::Waves));
  check("waves_few", "waves frequency 2 phase 0.3",
        kind(PatternKind::Waves,
             [](PatternParams& q) {
               q.frequency = 2.0;
               q.phase = 0.3;
               q.number_of_waves = 3;
             }),
        {0.3, 0.2, 4.0, 4.0}, "number_of_waves 3");
}

TEST(PatternsVsPovray, WavesAndFrequency) {
  POVRAY_OR_SKIP();
  auto wave = [](WaveType w, double f = 1.0, double ph = 0.0) {
    return kind(PatternKind::Gradient, [=](PatternParams& q) {
      q.gradient = {1, 1, 0};
      q.wave = w;
      q.frequency = f;
      q.phase = ph;
      q.poly_exponent = 2.5;
    });
  };
  check("sine_wave", "gradient <1, 1, 0> sine_wave", wave(WaveType::Sine));
  check("triangle_wave", "gradient <1, 1, 0> triangle_wave frequency 1.5",
        wave(WaveType::Triangle, 1.5));
  check("scallop_wave", "gradient <1, 1, 0> scallop_wave phase 0.25",
        wave(WaveType::Scallop, 1.0, 0.25));
  check("cubic_wave", "gradient <1, 1, 0> cubic_wave frequency -2", wave(WaveType::Cubic, -2.0));
  check("poly_wave", "gradient <1, 1, 0> poly_wave 2.5", wave(WaveType::Poly));
  check("marble_ramp", "marble ramp_wave turbulence 0.5",
        kind(PatternKind::Marble, [](PatternParams& q) {
          q.wave = WaveType::Ramp;
          q.turbulence = Vec3(0.5);
        }));
}

// A pigment_map: the entries are pigments with their own patterns and
// transforms, evaluated at the parent's turbulence-displaced point.
TEST(PatternsVsPovray, PigmentMap) {
  POVRAY_OR_SKIP();
  auto setup = [](PigmentDesc& d) {
    d.pattern = PatternKind::Gradient;
    d.params.turbulence = Vec3(0.3);
    auto bozo = std::make_shared<PigmentDesc>();
    bozo->pattern = PatternKind::Bozo;
    bozo->map = grey_map();
    bozo->transform = Transform::scale(Vec3(0.5));
    auto ramp = std::make_shared<PigmentDesc>();
    ramp->pattern = PatternKind::Gradient;
    ramp->params.gradient = {0, 1, 0};
    ramp->map = {grey_map()[1], grey_map()[0]};
    ramp->map[0].value = 0.0;
    ramp->map[1].value = 1.0;
    d.map = {{0.0, bozo}, {1.0, ramp}};
  };
  check("pigment_map",
        "gradient x turbulence 0.3 pigment_map { [0 bozo color_map { [0 rgb 0] [1 rgb 1] } "
        "scale 0.5] [1 gradient y color_map { [0 rgb 1] [1 rgb 0] }] }",
        setup);
}

// Block patterns with entries 0, 0.5 and 1 grey.
TEST(PatternsVsPovray, BlockPatterns) {
  POVRAY_OR_SKIP();
  auto blocks = [](PatternKind k, int n, std::function<void(PatternParams&)> params = {}) {
    return [=](PigmentDesc& d) {
      d.pattern = k;
      if (params) params(d.params);
      for (int i = 0; i < n; ++i)
        d.map.push_back(
            {double(i), std::make_shared<PigmentDesc>(PigmentDesc::solid(Color(i / 2.0)))});
    };
  };
  check("checker", "checker rgb 0, rgb 0.5", blocks(PatternKind::Checker, 2));
  check("hexagon", "hexagon rgb 0, rgb 0.5, rgb 1", blocks(PatternKind::Hexagon, 3),
        {0.3, -0.2, 7.0, 7.0});
  check("brick", "brick rgb 0, rgb 0.5", blocks(PatternKind::Brick, 2), {1.3, -2.0, 30.0, 30.0});
  check("checker_top", "checker rgb 0, rgb 0.5", blocks(PatternKind::Checker, 2),
        {0.3, 0.2, 4.0, 4.0, true});
  check("hexagon_top", "hexagon rgb 0, rgb 0.5, rgb 1", blocks(PatternKind::Hexagon, 3),
        {0.3, -0.2, 7.0, 7.0, true});
  check("brick_top", "brick rgb 0, rgb 0.5", blocks(PatternKind::Brick, 2),
        {1.3, -2.0, 30.0, 30.0, true});
  check("brick_sized_top", "brick rgb 0, rgb 0.5 brick_size <1, 0.5, 0.7> mortar 0.1",
        blocks(PatternKind::Brick, 2,
               [](PatternParams& q) {
                 q.brick_size = {1.0, 0.5, 0.7};
                 q.mortar = 0.1;
               }),
        {0.3, 0.2, 4.0, 4.0, true});
  check("brick_sized", "brick rgb 0, rgb 0.5 brick_size <1, 0.5, 0.7> mortar 0.1",
        blocks(PatternKind::Brick, 2,
               [](PatternParams& q) {
                 q.brick_size = {1.0, 0.5, 0.7};
                 q.mortar = 0.1;
               }),
        {0.3, 0.2, 4.0, 4.0});
}

}  // namespace
}  // namespace lucent
