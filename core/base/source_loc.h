// SourceLoc: where a piece of a scene came from (file:line:column), carried by
// everything an importer can get wrong so that errors point at the input.
#pragma once

#include <string>

namespace lucent {

struct SourceLoc {
  std::string file;  // empty for scenes built in code
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;    // 1-based; 0 when unknown

  bool known() const { return !file.empty() || line > 0; }
  // "file:line:column", or "<builtin>" when nothing is known.
  std::string str() const {
    if (!known()) return "<builtin>";
    std::string s = file.empty() ? std::string("<input>") : file;
    if (line > 0) s.append(":").append(std::to_string(line));
    if (column > 0) s.append(":").append(std::to_string(column));
    return s;
  }
};

}  // namespace lucent
