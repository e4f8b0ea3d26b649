// A tiny command-line option walker shared by the subcommands: it hands out
// arguments one by one, takes an option's value, checks numbers and ranges,
// and reports misuse as a UsageError with a one-line message.
#pragma once

#include <cerrno>
#include <cstdlib>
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

  bool next() { return ++index_ < args_.size(); }
  const std::string& arg() const { return args_[index_]; }

  std::string value() {
    std::string option = arg();
    if (index_ + 1 >= args_.size()) fail(option + " needs a value");
    return args_[++index_];
  }
  double double_value(double lo, double hi) {
    std::string option = arg();
    std::string text = value();
    char* end = nullptr;
    errno = 0;
    double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno != 0)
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
};

}  // namespace lucent::cli
