// Lucent's one exception type. Every error carries the source location of the
// input that caused it, when there is one. Only the C ABI and main() catch it.
#pragma once

#include <stdexcept>
#include <string>

#include "core/base/source_loc.h"

namespace lucent {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
  Error(const SourceLoc& loc, const std::string& message)
      : std::runtime_error(loc.known() ? loc.str() + ": " + message : message), loc_(loc) {}

  const SourceLoc& loc() const { return loc_; }

 private:
  SourceLoc loc_;
};

}  // namespace lucent
