// SDL pigment patterns: the pattern keywords of PatternKind (block patterns
// with their listed colours, continuous ones with colour or pigment maps),
// their modifiers (turbulence, octaves, omega, lambda, frequency, phase, wave
// types, gradient, brick_size, mortar, agate_turb, noise_generator, shared
// with normals and patterned textures) and colour maps, inline or declared.
#include <map>

#include "core/base/error.h"
#include "core/materials/pattern_table.h"
#include "importers/pov/pov_keywords.h"
#include "importers/pov/pov_parser.h"

namespace lucent::pov {

namespace {

bool starts_colour_token(const Token& t) {
  return (t.kind == TokenKind::Ident && has_role(t.text, kColourStart)) || t.sym("<");
}

}  // namespace

std::vector<PigmentMapEntry> Parser::parse_color_map() {
  expect_sym("{", "after color_map");
  std::vector<PigmentMapEntry> map;
  if (auto v = take_declared(Value::Kind::ColorMap)) map = v->pigment->map;
  for (;;) {
    Token t = next();
    if (t.sym("}")) return map;
    if (!t.sym("[")) fail(t.loc, "expected '[' or '}' in color_map, found '" + t.text + "'");
    double a = parse_float();
    accept_sym(",");
    Token n = peek();
    if (n.kind == TokenKind::Number) {  // the old form: [a b color A color B]
      double b = parse_float();
      ColorFT ca = parse_color();
      ColorFT cb = parse_color();
      map.push_back({a, std::make_shared<PigmentDesc>(PigmentDesc::solid(ca.rgb, ca.filter, ca.transmit))});
      map.push_back({b, std::make_shared<PigmentDesc>(PigmentDesc::solid(cb.rgb, cb.filter, cb.transmit))});
    } else {
      ColorFT c = parse_color();
      map.push_back({a, std::make_shared<PigmentDesc>(PigmentDesc::solid(c.rgb, c.filter, c.transmit))});
    }
    expect_sym("]", "after a color_map entry");
  }
}

bool Parser::try_pattern_item(PigmentDesc& p, const Token& t) {
  if (t.kind != TokenKind::Ident) return false;
  const std::string& k = t.text;
  PatternParams& pp = p.params;
  if (const PatternInfo* info = find_pattern(k)) {
    p.pattern = info->kind;
    p.map.clear();
    if (p.pattern == PatternKind::Gradient) pp.gradient = parse_vector();
    int n = info->block_entries;
    for (int i = 0; i < n; ++i) {
      Token e = peek();
      const Value* ev = e.kind == TokenKind::Ident ? lookup(e.text) : nullptr;
      PigmentDesc entry = PigmentDesc::solid(Color(0.0));
      if (starts_colour_token(e) || (ev && ev->numeric())) {
        entry.color = parse_color();
      } else if (e.ident("pigment")) {
        next();
        entry = parse_pigment(entry);
      } else {
        break;
      }
      p.map.push_back({double(i), std::make_shared<PigmentDesc>(entry)});
      accept_sym(",");
    }
    while (!p.map.empty() && int(p.map.size()) < n)
      p.map.push_back({double(p.map.size()), std::make_shared<PigmentDesc>(PigmentDesc::solid(Color(0.0)))});
    return true;
  }
  if (k == "color_map" || k == "colour_map") {
    p.map = parse_color_map();
    return true;
  }
  if (k == "pigment_map") {
    p.map = parse_pigment_map();
    return true;
  }
  return try_pattern_modifier(pp, t);
}

std::optional<PatternKind> Parser::pattern_keyword(const std::string& word) {
  const PatternInfo* info = find_pattern(word);
  if (!info) return std::nullopt;
  return info->kind;
}

std::vector<PigmentMapEntry> Parser::parse_pigment_map() {
  expect_sym("{", "after pigment_map");
  std::vector<PigmentMapEntry> map;
  for (;;) {
    Token t = next();
    if (t.sym("}")) return map;
    if (!t.sym("[")) fail(t.loc, "expected '[' or '}' in pigment_map, found '" + t.text + "'");
    double a = parse_float();
    accept_sym(",");
    PigmentDesc entry = parse_pigment_body(default_material_.pigment, "]", t.loc);
    map.push_back({a, std::make_shared<PigmentDesc>(entry)});
  }
}

bool Parser::try_pattern_modifier(PatternParams& pp, const Token& t) {
  if (t.kind != TokenKind::Ident) return false;
  const std::string& k = t.text;
  if (k == "turbulence") {
    pp.turbulence = parse_vector();
  } else if (k == "octaves") {
    pp.octaves = parse_int();
  } else if (k == "omega") {
    pp.omega = parse_float();
  } else if (k == "lambda") {
    pp.lambda = parse_float();
  } else if (k == "frequency") {
    pp.frequency = parse_float();
  } else if (k == "phase") {
    pp.phase = parse_float();
  } else if (k == "ramp_wave") {
    pp.wave = WaveType::Ramp;
  } else if (k == "sine_wave") {
    pp.wave = WaveType::Sine;
  } else if (k == "triangle_wave") {
    pp.wave = WaveType::Triangle;
  } else if (k == "scallop_wave") {
    pp.wave = WaveType::Scallop;
  } else if (k == "cubic_wave") {
    pp.wave = WaveType::Cubic;
  } else if (k == "poly_wave") {
    pp.wave = WaveType::Poly;
    Token n = peek_raw();
    if (n.kind == TokenKind::Number || n.sym("(")) pp.poly_exponent = parse_float();
  } else if (k == "noise_generator") {
    pp.noise_generator = parse_int();
  } else if (k == "brick_size") {
    pp.brick_size = parse_vector();
  } else if (k == "mortar") {
    pp.mortar = parse_float();
  } else if (k == "agate_turb") {
    pp.agate_turb = parse_float();
  } else {
    return false;
  }
  return true;
}

void Parser::set_number_of_waves(MaterialDesc& m, int n) {
  for_each_pattern_params(m, [n](PatternParams& pp) { pp.number_of_waves = n; });
}

}  // namespace lucent::pov
