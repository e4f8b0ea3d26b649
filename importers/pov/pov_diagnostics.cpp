// Compiler-style diagnostics for the POV-Ray importer (see pov_diagnostics.h).
#include "importers/pov/pov_diagnostics.h"

#include <fstream>

namespace lucent {

namespace {

// Line `line` (1-based) of `file`, or empty when it cannot be read.
std::string source_line(const std::string& file, int line) {
  std::ifstream in(file);
  if (!in || line <= 0) return {};
  std::string text;
  for (int i = 1; std::getline(in, text); ++i)
    if (i == line) return text;
  return {};
}

}  // namespace

std::string format_pov_diagnostic(const SourceLoc& loc, const std::string& message,
                                  const std::string& severity) {
  // A message may carry its call chain ("\n  in macro ...") after its first
  // line; it goes after the source line and caret.
  size_t nl = message.find('\n');
  std::string first = message.substr(0, nl);
  std::string chain = nl == std::string::npos ? std::string() : message.substr(nl) + "\n";
  std::string out = loc.known() ? loc.str() + ": " : std::string();
  out += severity + ": " + first + "\n";
  std::string text = source_line(loc.file, loc.line);
  if (!text.empty()) {
    out += text + "\n";
    std::string pad;
    for (int i = 1; i < loc.column && i <= int(text.size()); ++i)
      pad += text[size_t(i - 1)] == '\t' ? '\t' : ' ';
    out += pad + "^\n";
  }
  if (!chain.empty()) out += chain.substr(1);
  return out;
}

std::string format_pov_diagnostic(const Error& e, const std::string& severity) {
  std::string message = e.what();
  if (e.loc().known()) {
    std::string prefix = e.loc().str() + ": ";
    if (message.compare(0, prefix.size(), prefix) == 0) message = message.substr(prefix.size());
  }
  return format_pov_diagnostic(e.loc(), message, severity);
}

}  // namespace lucent
