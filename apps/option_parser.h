// Command-line helpers shared by the subcommands: an option walker that hands
// out arguments one by one, takes an option's value (`--opt V` or
// `--opt=V`), checks numbers and ranges and reports misuse as a UsageError
// with a one-line message; and the same-file test that keeps outputs off
// inputs.
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "apps/commands.h"

namespace lucent::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OptionParser {
 public:
  OptionParser(std::string command, const Args& args) : command_(std::move(command)), args_(args) {}

  bool next() {
    if (++index_ >= args_.size()) return false;
    const std::string& a = args_[index_];
    size_t eq = a.find('=');
    inline_value_.reset();
    if (a.rfind("--", 0) == 0 && eq != std::string::npos) {
      current_ = a.substr(0, eq);
      inline_value_ = a.substr(eq + 1);
    } else {
      current_ = a;
    }
    return true;
  }
  // The current option's name (without an `=value` part).
  const std::string& arg() const { return current_; }

  std::string value() {
    if (inline_value_) {
      std::string v = *inline_value_;
      inline_value_.reset();
      return v;
    }
    if (index_ + 1 >= args_.size()) fail(current_ + " needs a value");
    return args_[++index_];
  }
  double double_value(double lo, double hi) {
    std::string option = arg();
    std::string text = value();
    char* end = nullptr;
    errno = 0;
    double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(v))
      fail(option + " expects a number, not '" + text + "'");
    if (!(v >= lo && v <= hi))
      fail(option + " must be between " + trim(lo) + " and " + trim(hi) + ", not " + text);
    return v;
  }
  int int_value(int lo, int hi) {
    std::string option = arg();
    std::string text = value();
    char* end = nullptr;
    errno = 0;
    long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno != 0)
      fail(option + " expects an integer, not '" + text + "'");
    if (v < lo || v > hi)
      fail(option + " must be between " + std::to_string(lo) + " and " + std::to_string(hi) +
           ", not " + text);
    return int(v);
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw UsageError(command_ + ": " + message);
  }

 private:
  static std::string trim(double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }

  std::string command_;
  const Args& args_;
  size_t index_ = size_t(-1);
  std::string current_;
  std::optional<std::string> inline_value_;
};

// True when `out` names the same file as `input`, through links and
// relative paths, whether or not `out` exists yet.
inline bool same_file(const std::string& out, const std::string& input) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(out, ec) && fs::equivalent(out, input, ec)) return true;
  fs::path o = fs::weakly_canonical(out, ec);
  if (ec) return false;
  fs::path i = fs::weakly_canonical(input, ec);
  return !ec && o == i;
}

}  // namespace lucent::cli
