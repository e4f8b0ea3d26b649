// Shared support for the stability suite (issue 6, "where methods fail"):
// rendering one SDL scene with Lucent and with the real POV-Ray 3.7, and
// recording each case's figure (leaked rays, acne pixels, error against an
// analytic answer) for the report that reference/stability/make_report.py
// builds from build/stability/figures/*.json.
//
// A figure record is one JSON object per case:
//   {"case": "scale_1e-4_acne", "group": "self-intersection",
//    "title": "...", "metric": "acne pixels", "unit": "pixels",
//    "lucent": 0, "povray": 12 (or null: not run / not SDL),
//    "bound": 0 (the test's assertion on Lucent's figure),
//    "samples": 19200 (what the figure counts out of; 0 when not a count),
//    "note": "...", "test": "StabilityAcne.ScaledDown",
//    "bound_kind": "max" (the figure must stay <= bound; "min": >= bound, a
//    case that must show the failure it measures; "equal": == bound)}
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "core/image/image.h"
#include "core/image/image_io.h"
#include "core/render/renderer.h"
#include "importers/pov/pov_importer.h"

namespace lucent::stability {

namespace fs = std::filesystem;

struct Figure {
  std::string id;      // file-name safe case id
  std::string group;   // "self-intersection", "watertight", "grazing", "refraction", ...
  std::string title;   // one line for the report
  std::string metric;  // what is counted or measured
  std::string unit;
  double lucent = 0.0;
  std::optional<double> povray;  // empty: not run on POV-Ray (not SDL, or povray missing)
  double bound = 0.0;            // the limit the test asserts on `lucent`
  double samples = 0.0;          // out of how many (0: not a count)
  std::string note;              // cause, or where one renderer fails and the other does not
  std::string bound_kind = "max";  // "max": figure <= bound; "min": >= bound; "equal": == bound
};

inline std::string json_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

inline std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

inline fs::path stability_dir() { return fs::path(LUCENT_BINARY_DIR) / "stability"; }

// Writes build/stability/figures/<id>.json (one file per case, so that tests
// running in parallel never share a file).
inline void record_figure(const Figure& f) {
  fs::path dir = stability_dir() / "figures";
  fs::create_directories(dir);
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string test = info ? std::string(info->test_suite_name()) + "." + info->name() : "";
  std::ofstream out(dir / (f.id + ".json"));
  out << "{\"case\": \"" << json_escape(f.id) << "\", \"group\": \"" << json_escape(f.group)
      << "\", \"title\": \"" << json_escape(f.title) << "\", \"metric\": \""
      << json_escape(f.metric) << "\", \"unit\": \"" << json_escape(f.unit)
      << "\", \"lucent\": " << json_number(f.lucent)
      << ", \"povray\": " << (f.povray ? json_number(*f.povray) : "null")
      << ", \"bound\": " << json_number(f.bound) << ", \"samples\": " << json_number(f.samples)
      << ", \"note\": \"" << json_escape(f.note) << "\", \"test\": \"" << json_escape(test)
      << "\", \"bound_kind\": \"" << json_escape(f.bound_kind) << "\"}\n";
}

inline bool povray_available() {
  static const bool ok = std::system("command -v povray >/dev/null 2>&1") == 0;
  return ok;
}

// Renders SDL text with the real POV-Ray at w x h (`switches` such as "-A" or
// "+A0.3 +AM2 +R3"; -J is added). Returns the PNG's values as stored (sRGB
// encoded, 0..1), or nothing when povray is not installed. Fails the test
// (and returns nothing) when povray fails.
inline std::optional<Image> render_povray(const std::string& sdl, const std::string& tag, int w,
                                          int h, const std::string& switches = "-A") {
  if (!povray_available()) return std::nullopt;
  fs::path dir = stability_dir() / "work";
  fs::create_directories(dir);
  fs::path pov = dir / (tag + ".pov");
  fs::path png = dir / (tag + "_povray.png");
  std::ofstream(pov) << sdl;
  std::string cmd = "cd '" + dir.string() + "' && povray -D -V -GA +FN8 +W" + std::to_string(w) +
                    " +H" + std::to_string(h) + " " + switches + " -J +I'" + pov.filename().string() +
                    "' +O'" + png.filename().string() + "' >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    ADD_FAILURE() << "povray failed: " << cmd;
    return std::nullopt;
  }
  return read_image(png.string());
}

// Parses SDL text with Lucent's importer (image_width/height set to w x h).
inline SceneDesc load_sdl(const std::string& sdl, const std::string& tag, int w, int h) {
  PovOptions opts;
  opts.image_width = w;
  opts.image_height = h;
  opts.warning_sink = [](const PovWarning&) {};
  fs::path dir = stability_dir() / "work";
  fs::create_directories(dir);
  return load_pov_string(sdl, (dir / (tag + ".pov")).string(), opts);
}

// Renders SDL text with Lucent at w x h; returns the values a PNG would hold
// (sRGB encoded and quantised to 8 bits, as POV-Ray's output), so that the
// two renderers' images are scored the same way.
inline Image render_lucent(const std::string& sdl, const std::string& tag, int w, int h,
                           RenderSettings settings = {}, RenderStats* stats = nullptr) {
  settings.width = w;
  settings.height = h;
  Film film = render_scene(load_sdl(sdl, tag, w, h), settings, stats);
  Image img(w, h, 4);
  for (size_t i = 0; i < img.pixel_count(); ++i)
    for (int c = 0; c < 4; ++c) {
      float v = film.pixels()[i][c];
      if (c < 3) v = float(quantize(srgb_encode(v), 255)) / 255.0f;
      img.pixels[i * 4 + size_t(c)] = v;
    }
  return img;
}

}  // namespace lucent::stability
