// The render settings a povray-style invocation builds up: command-line
// switches (+W320), INI files (Width=320, with [sections]) and Declare=,
// applied in order so that the later one wins, then turned into `lucent
// render` arguments. Shared by pov_switches.cpp (switches, the result) and
// pov_ini.cpp (INI files).
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "apps/commands.h"

namespace lucent::cli {

struct PovSettings {
  std::string scene, output;
  std::optional<int> width, height;
  bool aa = false;
  bool aa_given = false;  // +A/-A or Antialias= appeared
  std::optional<double> threshold;
  std::optional<int> depth;
  bool jitter = true;
  double jitter_amount = 1.0;
  std::optional<double> aa_gamma;
  int method = 1;
  int bits = 8;
  char file_type = 'N';
  std::optional<int> threads;
  std::vector<std::string> include_paths;
  std::vector<std::string> declares;  // NAME=VALUE
  int quality = 9;
  // Animation (POV-Ray's defaults: frames 1..1, clock 0..1: a still image).
  double clock = 0.0, initial_clock = 0.0, final_clock = 1.0;
  int initial_frame = 1, final_frame = 1;
  std::optional<double> subset_start, subset_end;
  bool cyclic = false;

  std::vector<std::string> warnings;  // printed once each by the caller
  std::set<std::string> warned;       // keys already warned about
  int ini_depth = 0;

  void warn(const std::string& key, const std::string& text) {
    if (warned.insert(key).second) warnings.push_back(text);
  }
};

// Where a setting came from, for messages: "" (the command line) or
// "file.ini:12".
using SettingOrigin = std::string;

// Applies one +/- switch ("+W320", "-J"). Throws UsageError naming `origin`
// and the switch when it is malformed or unknown.
void apply_pov_switch(PovSettings& s, const std::string& sw, const SettingOrigin& origin);

// Reads an INI file specification, "file.ini" or "file.ini[Section]": the
// lines before the first [section] always, then only the named section
// (case-insensitively). Throws UsageError "file:line: error: ..." quoting
// the offending text.
void apply_pov_ini(PovSettings& s, const std::string& spec, const SettingOrigin& origin);

// Applies one INI option (Key=Value); unknown keys give one warning each.
void apply_pov_ini_option(PovSettings& s, const std::string& key, const std::string& value,
                          const SettingOrigin& origin);

// True when `a` names an INI file (possibly with a [section]).
bool is_ini_spec(const std::string& a);

}  // namespace lucent::cli
