// Compiler-style messages for importer errors: "file:line:column: error:
// message", then the source line and a caret under the offending column.
#pragma once

#include <string>

#include "core/base/error.h"

namespace lucent {

// Formats `e` (whose message starts with its location) as a diagnostic. The
// source line is read from the file named in the location when it exists.
std::string format_pov_diagnostic(const Error& e, const std::string& severity = "error");

// The same for a location and message given separately.
std::string format_pov_diagnostic(const SourceLoc& loc, const std::string& message,
                                  const std::string& severity);

}  // namespace lucent
