// Translation of a povray invocation (switches, INI files, Key=Value options)
// into `lucent render` options; see pov_switches.h and pov_settings.h.
// POV-Ray's defaults are kept: antialiasing off until +A, method 1, depth 3,
// jitter on (amount 1) whenever antialiasing is on unless -J says otherwise;
// the output defaults to the scene's name with .png.
#include "apps/pov_switches.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "apps/option_parser.h"
#include "apps/pov_settings.h"

namespace lucent::cli {

namespace {

bool ends_with_ci(const std::string& s, const std::string& tail) {
  if (s.size() < tail.size()) return false;
  for (size_t i = 0; i < tail.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - tail.size() + i])) != tail[i]) return false;
  return true;
}

bool is_switch(const std::string& a) {
  return a.size() >= 2 && (a[0] == '+' || a[0] == '-') && std::isalpha(static_cast<unsigned char>(a[1]));
}

// "Key=Value" with an identifier-like key: an INI option given as an argument.
bool is_option_assignment(const std::string& a) {
  size_t eq = a.find('=');
  if (eq == std::string::npos || eq == 0) return false;
  for (size_t i = 0; i < eq; ++i)
    if (!std::isalnum(static_cast<unsigned char>(a[i])) && a[i] != '_') return false;
  return true;
}

[[noreturn]] void fail(const SettingOrigin& origin, const std::string& msg) {
  throw UsageError(origin.empty() ? "lucent: " + msg : origin + ": error: " + msg);
}

bool starts_with_letters(const std::string& upper, const char* prefix) {
  return upper.rfind(prefix, 0) == 0;
}

double number(const std::string& text, const std::string& sw, const SettingOrigin& origin) {
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) fail(origin, "bad number in '" + sw + "'");
  return v;
}

int integer(const std::string& text, const std::string& sw, const SettingOrigin& origin) {
  double v = number(text, sw, origin);
  if (v != std::floor(v) || std::fabs(v) > 1e9) fail(origin, "expected an integer in '" + sw + "'");
  return int(v);
}

}  // namespace

bool is_ini_spec(const std::string& a) {
  std::string file = a.substr(0, a.find('['));
  return !is_switch(a) && ends_with_ci(file, ".ini");
}

void apply_pov_switch(PovSettings& s, const std::string& sw, const SettingOrigin& origin) {
  bool on = sw[0] == '+';
  std::string upper = sw.substr(1);
  for (char& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
  // The value after `n` letters, as written (file names keep their case).
  auto rest = [&](size_t n) { return sw.substr(1 + n); };
  auto num = [&](size_t n) { return number(rest(n), sw, origin); };
  auto whole = [&](size_t n) { return integer(rest(n), sw, origin); };
  auto ignored = [&](const std::string& what) {
    s.warn(what, "'" + sw + "' (" + what + ") has no effect in Lucent; ignored");
  };
  if (starts_with_letters(upper, "WT")) {
    s.threads = whole(2);
  } else if (starts_with_letters(upper, "AM")) {
    int m = whole(2);
    if (m < 1 || m > 2) fail(origin, "antialiasing method must be 1 or 2 in '" + sw + "'");
    s.method = m;
  } else if (starts_with_letters(upper, "AG")) {
    s.aa_gamma = num(2);
  } else if (upper.size() >= 2 && upper[0] == 'F' && std::isalpha(static_cast<unsigned char>(upper[1]))) {
    s.file_type = upper[1];
    if (upper[1] == 'N' && upper.size() > 2) s.bits = whole(2);
    if (upper[1] != 'N' && upper[1] != 'E')
      s.warn("file type", "output file type '" + sw + "' is not supported; Lucent writes PNG");
  } else if (upper == "F") {
    if (!on) s.warn("-F", "'-F' (no output file): Lucent always writes the image");
  } else if (starts_with_letters(upper, "KFI")) {
    s.initial_frame = whole(3);
  } else if (starts_with_letters(upper, "KFF")) {
    s.final_frame = whole(3);
  } else if (starts_with_letters(upper, "KI")) {
    s.initial_clock = num(2);
  } else if (starts_with_letters(upper, "KF")) {
    s.final_clock = num(2);
  } else if (starts_with_letters(upper, "KC")) {
    s.cyclic = on;
  } else if (upper[0] == 'K') {
    s.clock = rest(1).empty() ? 0.0 : num(1);
  } else if (starts_with_letters(upper, "SF")) {
    s.subset_start = num(2);
  } else if (starts_with_letters(upper, "EF")) {
    s.subset_end = num(2);
  } else if (starts_with_letters(upper, "SP") || starts_with_letters(upper, "EP")) {
    ignored("mosaic preview");
  } else if (starts_with_letters(upper, "SR") || starts_with_letters(upper, "ER") ||
             starts_with_letters(upper, "SC") || starts_with_letters(upper, "EC")) {
    s.warn("partial", "'" + sw + "': partial renders are not supported; the whole image is rendered");
  } else if (starts_with_letters(upper, "UA")) {
    if (on) s.warn("alpha", "'" + sw + "': alpha output is not supported; the image is opaque");
  } else if (starts_with_letters(upper, "HI")) {
    s.warn("HI", "'" + sw + "': include header files are not supported; ignored");
  } else if (upper[0] == 'U' || upper[0] == 'M' || upper[0] == 'G' || upper[0] == 'B' ||
             upper[0] == 'D' || upper[0] == 'V' || upper[0] == 'P' || upper[0] == 'X' ||
             upper[0] == 'C') {
    // Display, verbosity, pause, abort key, message streams, bounding,
    // buffers, continue: nothing that changes the image.
  } else if (upper[0] == 'I') {
    s.scene = rest(1);
  } else if (upper[0] == 'O') {
    s.output = rest(1);
  } else if (upper[0] == 'W') {
    s.width = whole(1);
  } else if (upper[0] == 'H') {
    s.height = whole(1);
  } else if (upper[0] == 'A') {
    s.aa = on;
    s.aa_given = true;
    if (on && upper.size() > 1) s.threshold = num(1);
  } else if (upper[0] == 'R') {
    s.depth = whole(1);
  } else if (upper[0] == 'J') {
    s.jitter = on;
    if (upper.size() > 1) {
      s.jitter_amount = num(1);
      if (s.jitter_amount == 0.0) s.jitter = false;
    }
  } else if (upper[0] == 'L') {
    s.include_paths.push_back(rest(1));
  } else if (upper[0] == 'Q') {
    s.quality = whole(1);
  } else {
    fail(origin, "unsupported POV-Ray switch '" + sw + "'");
  }
}

bool looks_like_pov_invocation(const Args& args) {
  if (args.empty()) return false;
  const std::string& a = args[0];
  return ends_with_ci(a, ".pov") || is_ini_spec(a) || (is_switch(a) && a != "-h") ||
         is_option_assignment(a);
}

Args translate_pov_switches(const Args& args) {
  PovSettings s;
  std::string cli_scene;
  Args passed;  // Lucent's own --options (as --opt or --opt=value) go through as they are
  for (const std::string& a : args) {
    if (a.rfind("--", 0) == 0 && a.size() > 2) {
      passed.push_back(a);
    } else if (is_switch(a)) {
      apply_pov_switch(s, a, "");
    } else if (is_ini_spec(a)) {
      apply_pov_ini(s, a, "");
    } else if (is_option_assignment(a)) {
      size_t eq = a.find('=');
      apply_pov_ini_option(s, a.substr(0, eq), a.substr(eq + 1), "");
    } else {
      if (!cli_scene.empty())
        throw UsageError("lucent: more than one scene given ('" + cli_scene + "' and '" + a + "')");
      cli_scene = s.scene = a;
    }
  }
  if (s.scene.empty()) throw UsageError("lucent: no scene given (+Iscene.pov, scene.pov or Input_File_Name=)");

  // With --auto and no +A/-A (or Antialias=), Lucent chooses the antialiasing.
  bool auto_aa = !s.aa_given && std::find(passed.begin(), passed.end(), "--auto") != passed.end();
  Args result{s.scene};
  if (!auto_aa) result.insert(result.end(), {"--aa", s.aa ? "adaptive" : "none"});
  if (s.width) result.insert(result.end(), {"--width", std::to_string(*s.width)});
  if (s.height) result.insert(result.end(), {"--height", std::to_string(*s.height)});
  if (s.threshold) result.insert(result.end(), {"--aa-threshold", std::to_string(std::min(std::max(*s.threshold, 0.0), 3.0))});
  if (s.depth) result.insert(result.end(), {"--aa-depth", std::to_string(std::min(std::max(*s.depth, 1), 9))});
  if (s.aa && s.jitter) {
    result.push_back("--jitter");
    result.insert(result.end(), {"--jitter-amount", std::to_string(std::min(std::max(s.jitter_amount, 0.0), 1.0))});
  }
  if (s.aa && s.method == 2) result.insert(result.end(), {"--aa-method", "2"});
  if (s.threads) result.insert(result.end(), {"--threads", std::to_string(*s.threads)});
  for (const std::string& p : s.include_paths) result.insert(result.end(), {"-L", p});
  if (s.aa_gamma) result.insert(result.end(), {"--aa-gamma", std::to_string(*s.aa_gamma)});
  for (const std::string& d : s.declares) result.insert(result.end(), {"--declare", d});
  bool exr = s.file_type == 'E';
  if (!exr) {
    if (s.bits != 8 && s.bits != 16)
      s.warn("bits", "PNG with " + std::to_string(s.bits) + " bits per colour is not supported; writing " +
                         (s.bits > 8 ? "16" : "8") + " bits");
    result.insert(result.end(), {"--bits", s.bits > 8 ? "16" : "8"});
  }
  if (s.quality < 9)
    s.warn("quality", "quality " + std::to_string(s.quality) +
                          " (+Q): POV-Ray would leave out features below 9 (reflection, refraction and "
                          "textures below 8, shadows below 4); Lucent renders everything it supports");

  // Animation: POV-Ray renders frames initial..final; Lucent renders one.
  bool still = (s.initial_frame == s.final_frame) && (s.initial_frame == 0 || s.initial_frame == 1);
  std::string frame_suffix;
  if (still) {
    result.insert(result.end(), {"--clock", std::to_string(s.clock)});
  } else {
    int final_frame = s.final_frame + (s.cyclic ? 1 : 0);
    int frame = s.initial_frame;
    if (s.subset_start) {
      double f = std::max(*s.subset_start, 0.0);
      frame = (f == 0.0 || f >= 1.0) ? int(f) : int(double(final_frame - s.initial_frame + 1) * f);
      frame = std::max(frame, s.initial_frame);
    }
    int digits = 1;
    for (int i = final_frame; i >= 10; i /= 10) ++digits;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%0*d", digits, frame);
    frame_suffix = buf;
    s.warn("animation", "the scene is an animation (frames " + std::to_string(s.initial_frame) + " to " +
                            std::to_string(s.final_frame) + "); Lucent renders one frame, frame " +
                            std::to_string(frame) + " (+SF<n> picks another)");
    result.insert(result.end(), {"--frame", std::to_string(frame), "--frames",
                                 std::to_string(s.initial_frame) + ":" + std::to_string(final_frame),
                                 "--clock-range",
                                 std::to_string(s.initial_clock) + ":" + std::to_string(s.final_clock)});
  }
  // The output: POV-Ray's name rules (a folder gets the scene's name; no
  // extension gets the type's; frames get their number before it).
  namespace fs = std::filesystem;
  std::string ext = exr ? ".exr" : ".png";
  fs::path out = s.output;
  if (s.output.empty() || s.output.back() == '/')
    out = fs::path(s.output) / fs::path(s.scene).filename().replace_extension("");
  else if (out.has_extension())
    ext = out.extension().string(), out.replace_extension("");
  out += frame_suffix + ext;
  result.insert(result.end(), {"-o", out.string()});
  result.insert(result.end(), passed.begin(), passed.end());

  for (const std::string& w : s.warnings) std::fprintf(stderr, "lucent: warning: %s\n", w.c_str());
  return result;
}

}  // namespace lucent::cli
