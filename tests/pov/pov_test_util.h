// Helpers for the POV-Ray importer tests: parse SDL text in memory and read
// back the identifiers it declared, or the error it threw.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/base/error.h"
#include "importers/pov/pov_parser.h"

namespace lucent::pov::test {

// Parses `text` as a scene named /tmp/lucent_pov_test.pov; keeps the parser
// (and its symbols) for inspection. Warnings are collected.
struct Parsed {
  PovOptions opts;
  std::vector<PovWarning> warnings;
  std::unique_ptr<Parser> parser;
  SceneDesc scene;

  explicit Parsed(const std::string& text, PovOptions o = {}) : opts(std::move(o)) {
    opts.warning_sink = [this](const PovWarning& w) { warnings.push_back(w); };
    parser = std::make_unique<Parser>(opts);
    scene = parser->parse_text(text, "/tmp/lucent_pov_test.pov");
  }
  const Value& get(const std::string& name) const {
    const Value* v = parser->lookup(name);
    if (!v) throw Error("not declared: " + name);
    return *v;
  }
  double num(const std::string& name) const { return get(name).v[0]; }
  std::string str(const std::string& name) const { return get(name).str; }
};

// The message of the error that parsing `text` throws ("" when none).
inline std::string parse_error(const std::string& text, PovOptions o = {}) {
  try {
    o.warning_sink = [](const PovWarning&) {};
    Parser p(o);
    p.parse_text(text, "/tmp/lucent_pov_test.pov");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace lucent::pov::test
