// Translation of POV-Ray 3.7 switches into `lucent render` options; see
// pov_switches.h. POV-Ray's defaults are kept: antialiasing off until +A,
// method 1, depth 3, and jitter on (amount 1) whenever antialiasing is on
// unless -J says otherwise; the output defaults to the scene's name with .png.
#include "apps/pov_switches.h"

#include <cctype>
#include <filesystem>

#include "apps/option_parser.h"

namespace lucent::cli {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool is_switch(const std::string& a) {
  return a.size() >= 2 && (a[0] == '+' || a[0] == '-') && std::isalpha(static_cast<unsigned char>(a[1]));
}

// The switch's letters upper-cased and its value: "+W640" -> ("W", "640").
void split_switch(const std::string& a, std::string& name, std::string& value, size_t letters) {
  name = a.substr(1, letters);
  for (char& c : name) c = char(std::toupper(static_cast<unsigned char>(c)));
  value = a.substr(1 + letters);
}

bool starts_with_ci(const std::string& a, const char* prefix) {
  size_t n = std::char_traits<char>::length(prefix);
  if (a.size() < 1 + n) return false;
  for (size_t i = 0; i < n; ++i)
    if (std::toupper(static_cast<unsigned char>(a[1 + i])) != prefix[i]) return false;
  return true;
}

}  // namespace

bool looks_like_pov_invocation(const Args& args) {
  if (args.empty()) return false;
  const std::string& a = args[0];
  return ends_with(a, ".pov") || (is_switch(a) && a != "-h") || a.rfind("Declare=", 0) == 0;
}

Args translate_pov_switches(const Args& args) {
  std::string scene, output;
  Args out;
  bool aa = false, jitter = true, exr = false;
  for (const std::string& a : args) {
    std::string name, value;
    if (a.rfind("Declare=", 0) == 0) {
      out.insert(out.end(), {"--declare", a.substr(8)});
    } else if (!is_switch(a)) {
      if (!scene.empty()) throw UsageError("lucent: more than one scene given ('" + scene + "' and '" + a + "')");
      scene = a;
    } else if (starts_with_ci(a, "WT")) {
      split_switch(a, name, value, 2);
      out.insert(out.end(), {"--threads", value});
    } else if (starts_with_ci(a, "AM")) {
      split_switch(a, name, value, 2);
      if (value != "1") throw UsageError("lucent: only antialiasing method 1 is supported so far, not " + a);
    } else if (starts_with_ci(a, "FN")) {
      split_switch(a, name, value, 2);
      exr = false;
      if (value == "16") out.insert(out.end(), {"--bits", "16"});
    } else if (starts_with_ci(a, "FE")) {
      exr = true;
    } else {
      split_switch(a, name, value, 1);
      bool on = a[0] == '+';
      if (name == "I") scene = value;
      else if (name == "O") output = value;
      else if (name == "W") out.insert(out.end(), {"--width", value});
      else if (name == "H") out.insert(out.end(), {"--height", value});
      else if (name == "A") {
        aa = on;
        if (on && !value.empty()) out.insert(out.end(), {"--aa-threshold", value});
      } else if (name == "R") out.insert(out.end(), {"--aa-depth", value});
      else if (name == "J") jitter = on && value != "0" && value != "0.0";
      else if (name == "L") out.insert(out.end(), {"-L", value});
      else if (name == "D" || name == "V" || name == "P" || name == "X" || name == "G" || name == "Q") {
        // Display, verbosity, pause, abort key, streams, quality: nothing to do.
      } else {
        throw UsageError("lucent: unsupported POV-Ray switch '" + a + "'");
      }
    }
  }
  if (scene.empty()) throw UsageError("lucent: no scene given (+Iscene.pov or scene.pov)");
  if (output.empty())
    output = std::filesystem::path(scene).filename().replace_extension(exr ? ".exr" : ".png").string();
  Args result{scene, "-o", output, "--aa", aa ? "adaptive" : "none"};
  if (aa && jitter) result.push_back("--jitter");
  result.insert(result.end(), out.begin(), out.end());
  return result;
}

}  // namespace lucent::cli
