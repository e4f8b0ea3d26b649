// global_settings { radiosity { ... } }: every keyword of POV-Ray 3.7's
// radiosity block, with its range checks, into GlobalSettings::radiosity.
// Macros such as rad_def.inc's Rad_Settings() expand inside the block through
// the token stream. load_file and save_file are ignored with a warning, as
// POV-Ray 3.7 does (they became command-line options).
#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/error.h"
#include "importers/pov/pov_parser.h"

namespace lucent::pov {

void Parser::parse_radiosity_settings(const Token& keyword) {
  RadiositySettings& r = scene_.globals.radiosity;
  r.enabled = true;
  r.loc = keyword.loc;
  expect_sym("{", "after radiosity");
  auto positive = [&](const Token& t, double v, const char* what) {
    if (!(v > 0.0)) fail(t.loc, std::string("radiosity ") + what + " must be a positive number");
    return v;
  };
  auto flag = [&]() { return std::fabs(parse_float()) > 1e-10; };
  for (;;) {
    Token t = next();
    if (t.sym("}")) return;
    if (t.kind != TokenKind::Ident) fail(t.loc, "unexpected '" + t.text + "' in radiosity");
    const std::string& k = t.text;
    if (k == "count") {
      r.count = int(positive(t, std::floor(parse_float()), "count"));
      r.direction_pool = std::max(1600, r.count);
      if (accept_sym(",")) r.direction_pool = parse_int();
      else if (starts_float(peek_raw())) r.direction_pool = parse_int();
      if (r.direction_pool < r.count)
        fail(t.loc, "radiosity count can not be more than the direction pool size (its second value)");
    } else if (k == "error_bound") {
      r.error_bound = positive(t, parse_float(), "error_bound");
    } else if (k == "recursion_limit") {
      r.recursion_limit = parse_int();
      if (r.recursion_limit < 1 || r.recursion_limit > 20)
        fail(t.loc, "radiosity recursion_limit must be in the range 1 to 20");
    } else if (k == "brightness") {
      r.brightness = positive(t, parse_float(), "brightness");
    } else if (k == "gray_threshold") {
      r.gray_threshold = parse_float();
      if (!(r.gray_threshold >= 0.0 && r.gray_threshold <= 1.0))
        fail(t.loc, "radiosity gray_threshold must be from 0.0 to 1.0");
    } else if (k == "low_error_factor") {
      r.low_error_factor = positive(t, parse_float(), "low_error_factor");
    } else if (k == "minimum_reuse") {
      r.minimum_reuse = parse_float();
      if (!(r.minimum_reuse >= 0.0)) fail(t.loc, "radiosity minimum_reuse can not be negative");
    } else if (k == "maximum_reuse") {
      r.maximum_reuse = positive(t, parse_float(), "maximum_reuse");
    } else if (k == "nearest_count") {
      r.nearest_count = parse_int();
      if (r.nearest_count < 1 || r.nearest_count > 20)
        fail(t.loc, "radiosity nearest_count must be a value from 1 to 20");
      r.nearest_count_pretrace = 0;
      if (accept_sym(",") || starts_float(peek_raw())) r.nearest_count_pretrace = parse_int();
      if (r.nearest_count_pretrace < 0 || r.nearest_count_pretrace >= r.nearest_count)
        fail(t.loc, "radiosity nearest_count for adaptive pretrace must be non-negative and "
                    "smaller than the general nearest_count");
    } else if (k == "pretrace_start" || k == "pretrace_end") {
      double v = parse_float();
      if (!(v > 0.0 && v <= 1.0))
        fail(t.loc, "radiosity " + k + " must be greater than 0 and no higher than 1");
      (k == "pretrace_start" ? r.pretrace_start : r.pretrace_end) = v;
    } else if (k == "always_sample") {
      r.always_sample = flag();
    } else if (k == "normal") {
      r.normal = flag();
    } else if (k == "media") {
      r.media = flag();
    } else if (k == "subsurface") {
      r.subsurface = flag();
    } else if (k == "adc_bailout") {
      r.adc_bailout = positive(t, parse_float(), "adc_bailout");
    } else if (k == "max_sample") {
      r.max_sample = parse_float();
    } else if (k == "load_file" || k == "save_file") {
      Value v = parse_expression();
      if (v.kind != Value::Kind::String) fail(t.loc, "expected a file name string after " + k);
      warn(t.loc, "radiosity " + k + " is ignored (POV-Ray 3.7 takes it on the command line)");
    } else {
      fail(t.loc, "unexpected '" + k + "' in radiosity");
    }
  }
}

}  // namespace lucent::pov
