// POV-Ray INI files for a povray-style invocation (`lucent scene.ini`,
// `lucent quickres.ini[320x240, AA 0.3]`): Key=Value options, +/- switches,
// `;`, `#` and `//` comments, [sections], nested INI and scene names; see
// pov_settings.h. Options that change nothing in Lucent's image are accepted
// quietly; unknown ones give one warning each.
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>

#include "apps/option_parser.h"
#include "apps/pov_settings.h"
#include "core/base/input_files.h"

namespace lucent::cli {

namespace {

constexpr int kMaxIniDepth = 10;

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  size_t e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string unquote(const std::string& s) {
  if (s.size() >= 2 && (s[0] == '"' || s[0] == '\'') && s.back() == s[0]) return s.substr(1, s.size() - 2);
  return s;
}

[[noreturn]] void fail(const SettingOrigin& origin, const std::string& msg) {
  throw UsageError(origin.empty() ? "lucent: " + msg : origin + ": error: " + msg);
}

// Options that do not change the image Lucent makes.
bool is_quiet_option(const std::string& k) {
  static const char* kQuiet[] = {
      "display", "verbose", "pause_when_done", "bounding", "bounding_threshold", "bounding_method",
      "light_buffer", "vista_buffer", "remove_bounds", "split_unions", "test_abort",
      "test_abort_count", "draw_vistas", "display_gamma", "preview_start_size", "preview_end_size",
      "continue_trace", "create_ini", "all_console", "debug_console", "fatal_console",
      "render_console", "statistic_console", "warning_console", "all_file", "debug_file",
      "fatal_file", "render_file", "statistic_file", "warning_file", "buffer_output", "buffer_size",
      "warning_level", "palette", "render_block_size", "render_block_step", "render_pattern",
      "max_image_buffer_memory", "output_to_file", "histogram_type", "histogram_name",
      "histogram_grid_size", "video_mode", "append_file", "max_trace_level_default", "dither",
      "dither_method", "real_time_raytracing", "high_reproducibility"};
  for (const char* q : kQuiet)
    if (k == q) return true;
  return false;
}

bool parse_bool(const std::string& key, const std::string& v, const SettingOrigin& origin) {
  std::string b = lower(v);
  if (b == "on" || b == "true" || b == "yes" || b == "1") return true;
  if (b == "off" || b == "false" || b == "no" || b == "0") return false;
  fail(origin, "expected on or off for " + key + ", found '" + v + "'");
}

double parse_number(const std::string& key, const std::string& v, const SettingOrigin& origin) {
  char* end = nullptr;
  double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(x)) fail(origin, "expected a number for " + key + ", found '" + v + "'");
  return x;
}

int parse_int(const std::string& key, const std::string& v, const SettingOrigin& origin) {
  double x = parse_number(key, v, origin);
  if (x != std::floor(x) || std::fabs(x) > 1e9) fail(origin, "expected an integer for " + key + ", found '" + v + "'");
  return int(x);
}

// A plain string on an INI line or the command line: a scene or an INI file.
void apply_plain(PovSettings& s, const std::string& text, const SettingOrigin& origin) {
  if (is_ini_spec(text)) return apply_pov_ini(s, text, origin);
  if (text.find('=') != std::string::npos) fail(origin, "cannot read '" + text + "'");
  s.scene = text;
}

}  // namespace

void apply_pov_ini_option(PovSettings& s, const std::string& raw_key, const std::string& raw_value,
                          const SettingOrigin& origin) {
  std::string key = trim(raw_key);
  std::string k = lower(key);
  std::string v = unquote(trim(raw_value));
  auto b = [&] { return parse_bool(key, v, origin); };
  auto num = [&] { return parse_number(key, v, origin); };
  auto whole = [&] { return parse_int(key, v, origin); };
  // Checked here, so that the message names the INI line rather than --width.
  auto image_size = [&] {
    int n = whole();
    if (n < 1 || n > 65536) fail(origin, key + " must be between 1 and 65536, found '" + v + "'");
    return n;
  };
  if (k == "input_file_name") s.scene = v;
  else if (k == "output_file_name") s.output = v;
  else if (k == "width") s.width = image_size();
  else if (k == "height") s.height = image_size();
  else if (k == "antialias") s.aa = b(), s.aa_given = true;
  else if (k == "antialias_threshold") s.threshold = num();
  else if (k == "antialias_depth") s.depth = whole();
  else if (k == "antialias_gamma") s.aa_gamma = num();
  else if (k == "sampling_method") {
    int m = whole();
    if (m < 1 || m > 2) fail(origin, "Sampling_Method must be 1 or 2, found '" + v + "'");
    s.method = m;
  } else if (k == "jitter") s.jitter = b();
  else if (k == "jitter_amount") {
    s.jitter_amount = num();
    if (s.jitter_amount == 0.0) s.jitter = false;
  } else if (k == "library_path") s.include_paths.push_back(v);
  else if (k == "declare") {
    size_t eq = v.find('=');
    if (eq == std::string::npos || eq == 0) fail(origin, "Declare takes NAME=VALUE, found '" + v + "'");
    s.declares.push_back(v);
  } else if (k == "clock") s.clock = num();
  else if (k == "initial_clock") s.initial_clock = num();
  else if (k == "final_clock") s.final_clock = num();
  else if (k == "initial_frame") s.initial_frame = whole();
  else if (k == "final_frame") {
    // An empty Final_Frame (as in a template INI) leaves the default.
    if (!v.empty()) s.final_frame = whole();
  } else if (k == "subset_start_frame") s.subset_start = num();
  else if (k == "subset_end_frame") s.subset_end = num();
  else if (k == "cyclic_animation") s.cyclic = b();
  else if (k == "quality") s.quality = whole();
  else if (k == "work_threads") s.threads = whole();
  else if (k == "output_file_type") {
    if (v.size() != 1 || !std::isalpha(static_cast<unsigned char>(v[0])))
      fail(origin, "Output_File_Type takes one letter (N for PNG, E for EXR), found '" + v + "'");
    s.file_type = char(std::toupper(static_cast<unsigned char>(v[0])));
    if (s.file_type != 'N' && s.file_type != 'E')
      s.warn("file type", "Output_File_Type=" + v + " is not supported; Lucent writes PNG");
  } else if (k == "bits_per_color" || k == "bits_per_colour") s.bits = whole();
  else if (k == "output_alpha") {
    if (b()) s.warn("alpha", "Output_Alpha: alpha output is not supported; the image is opaque");
  } else if (k == "start_row" || k == "end_row" || k == "start_column" || k == "end_column") {
    s.warn("partial", key + ": partial renders are not supported; the whole image is rendered");
  } else if (k.size() > 8 && k.compare(k.size() - 8, 8, "_command") == 0) {
    s.warn(k, key + ": shell-out commands are not run by Lucent");
  } else if (k.size() > 7 && k.compare(k.size() - 7, 7, "_return") == 0) {
    // The reaction to a shell-out's return code: nothing is run.
  } else if (k == "include_ini") {
    apply_pov_ini(s, v, origin);
  } else if (is_quiet_option(k)) {
    // No effect on the image.
  } else {
    s.warn("key " + k, (origin.empty() ? std::string() : origin + ": ") + "unknown option '" + key +
                           "'; ignored");
  }
}

void apply_pov_ini(PovSettings& s, const std::string& spec, const SettingOrigin& origin) {
  std::string file = spec, section;
  size_t open = spec.find('[');
  if (open != std::string::npos) {
    size_t close = spec.find(']', open);
    if (close == std::string::npos) fail(origin, "INI section in '" + spec + "' has no closing ']'");
    file = spec.substr(0, open);
    section = spec.substr(open + 1, close - open - 1);
  }
  if (s.ini_depth >= kMaxIniDepth)
    fail(origin, "INI files nested too deep (more than " + std::to_string(kMaxIniDepth) + ") at '" + spec + "'");
  std::ifstream in(file);
  if (!in) fail(origin, "cannot open INI file '" + file + "'");
  record_input_file(file);
  ++s.ini_depth;
  bool active = true, section_found = section.empty();
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    SettingOrigin here = file + ":" + std::to_string(n);
    std::string text = trim(line);
    if (text.empty() || text[0] == ';' || text[0] == '#' || text.rfind("//", 0) == 0) continue;
    if (text[0] == '[') {
      size_t close = text.find(']');
      if (close == std::string::npos) fail(here, "section name has no closing ']': '" + text + "'");
      std::string name = text.substr(1, close - 1);
      active = !section.empty() && lower(name) == lower(section);
      if (active) section_found = true;
      continue;
    }
    if (!active) continue;
    if (text[0] == '+' || text[0] == '-') {
      // One or more switches on the line, up to a comment.
      size_t i = 0;
      while (i < text.size()) {
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
        if (i >= text.size() || text[i] == ';' || text.compare(i, 2, "//") == 0) break;
        size_t j = i;
        while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
        std::string sw = text.substr(i, j - i);
        if (sw.size() < 2 || (sw[0] != '+' && sw[0] != '-') || !std::isalpha(static_cast<unsigned char>(sw[1])))
          fail(here, "expected a switch such as +W320, found '" + sw + "'");
        apply_pov_switch(s, sw, here);
        i = j;
      }
      continue;
    }
    size_t eq = text.find('=');
    if (eq == std::string::npos) {
      apply_plain(s, unquote(text), here);
      continue;
    }
    std::string key = trim(text.substr(0, eq));
    std::string value = trim(text.substr(eq + 1));
    bool key_ok = !key.empty();
    for (char c : key) key_ok = key_ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    if (!key_ok) fail(here, "expected Key=Value, found '" + text + "'");
    // A comment after the value (not inside quotes).
    if (!value.empty() && value[0] != '"' && value[0] != '\'') {
      size_t c = value.find(';');
      if (c != std::string::npos) value = trim(value.substr(0, c));
      size_t slashes = value.find(" //");
      if (slashes != std::string::npos) value = trim(value.substr(0, slashes));
    }
    apply_pov_ini_option(s, key, value, here);
  }
  --s.ini_depth;
  if (!section_found) fail(origin, "INI file '" + file + "' has no section [" + section + "]");
}

}  // namespace lucent::cli
