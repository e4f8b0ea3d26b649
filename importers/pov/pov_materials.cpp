// SDL materials: pigment (the patterns of PatternKind; others warn), finish
// (every FinishDesc field) and interior blocks, with declared identifiers as
// the starting point and later overrides; and the transformation modifiers
// shared by everything. Textures are in pov_textures.cpp.
#include <cmath>

#include "core/base/error.h"
#include "importers/pov/pov_keywords.h"
#include "importers/pov/pov_parser.h"

namespace lucent::pov {

namespace {

bool starts_color(const Token& t) {
  return t.kind == TokenKind::Ident && has_role(t.text, kColourStart);
}

}  // namespace

// Pigment patterns Lucent does not render yet, and modifiers that only
// matter to them; each takes an optional value or block.
const std::set<std::string>& unsupported_pattern_words() {
  static const std::set<std::string> k = [] {
    std::set<std::string> words;
    for (std::string_view w : keywords_with(kUnsupportedPattern)) words.emplace(w);
    return words;
  }();
  return k;
}

void Parser::skip_feature_argument() {
  Token n = peek_raw();
  const Value* nv = n.kind == TokenKind::Ident ? lookup(n.text) : nullptr;
  if (n.sym("{")) {
    next();
    skip_braced();
  } else if (n.kind == TokenKind::Number || n.sym("<") || n.sym("(") || n.sym("-") ||
             n.ident("x") || n.ident("y") || n.ident("z") || (nv && nv->kind == Value::Kind::Float) ||
             (nv && nv->kind == Value::Kind::Vector)) {
    parse_expression();
    if (accept_sym(",")) parse_expression();
  } else if (n.kind == TokenKind::String) {
    next();
  }
}

bool Parser::try_transform(const Token& t, Transform& out) {
  if (t.ident("translate")) {
    out = Transform::translate(parse_vector());
  } else if (t.ident("rotate")) {
    out = Transform::rotate(parse_vector());
  } else if (t.ident("scale")) {
    Vec3 s = parse_vector();
    for (int i = 0; i < 3; ++i) {
      if (s[i] == 0.0) {
        s[i] = 1.0;
        warn(t.loc, "scale by zero; POV-Ray uses 1 for that component");
      }
    }
    out = Transform::scale(s);
  } else if (t.ident("matrix")) {
    expect_sym("<", "after matrix");
    std::array<double, 12> m{};
    for (size_t i = 0; i < 12; ++i) {
      if (i) expect_sym(",", "between the 12 matrix terms");
      Token at = peek();
      Value v = parse_conditional(true);
      if (v.kind != Value::Kind::Float) fail(at.loc, "matrix terms must be floats");
      m[i] = v.v[0];
    }
    expect_sym(">", "after the 12 matrix terms");
    try {
      out = Transform::pov_matrix(m);
    } catch (const Error& e) {
      fail(t.loc, std::string("matrix: ") + e.what());
    }
  } else if (t.ident("transform")) {
    Token n = next();
    if (n.kind == TokenKind::Ident && lookup(n.text) && lookup(n.text)->kind == Value::Kind::Transform) {
      out = *lookup(n.text)->transform;
      return true;
    }
    if (!n.sym("{")) fail(n.loc, "expected '{' or a declared transform after transform");
    Transform acc;
    for (;;) {
      Token k = next();
      if (k.sym("}")) break;
      Transform step;
      if (k.ident("inverse")) {
        acc = acc.inverse();
      } else if (k.kind == TokenKind::Ident && lookup(k.text) &&
                 lookup(k.text)->kind == Value::Kind::Transform) {
        acc = acc.then(*lookup(k.text)->transform);
      } else if (try_transform(k, step)) {
        acc = acc.then(step);
      } else {
        fail(k.loc, "expected a transformation in transform { }, found '" + k.text + "'");
      }
    }
    out = acc;
  } else {
    return false;
  }
  return true;
}

PigmentDesc Parser::parse_pigment(const PigmentDesc& base) {
  Token open = expect_sym("{", "after pigment");
  return parse_pigment_body(base, "}", open.loc);
}

PigmentDesc Parser::parse_pigment_body(const PigmentDesc& base, const char* close,
                                       const SourceLoc& open) {
  NestingGuard guard(*this, open);
  PigmentDesc p = base;
  p.loc = open;
  if (auto v = take_declared(Value::Kind::Pigment)) p = *v->pigment;
  bool unsupported_seen = false;  // an unsupported pattern: its first colour stands in as a solid
  bool fallback_taken = false;
  for (;;) {
    Token t = next();
    if (t.sym(close)) return p;
    if (t.kind == TokenKind::End) fail(t.loc, std::string("missing '") + close + "' in pigment");
    Transform step;
    if (try_transform(t, step)) {
      p.transform = p.transform.then(step);
      continue;
    }
    const Value* v = t.kind == TokenKind::Ident ? lookup(t.text) : nullptr;
    if (starts_color(t) || (v && v->numeric_or_numeric_array()) || t.sym("<")) {
      unget(t);
      ColorFT c = parse_color();
      if (unsupported_seen) {
        if (fallback_taken) continue;
        fallback_taken = true;
      } else if (p.pattern != PatternKind::Solid) {
        continue;
      }
      p.pattern = PatternKind::Solid;
      p.map.clear();
      p.color = c;
      continue;
    }
    if (try_pattern_item(p, t)) continue;
    if (unsupported_seen && t.sym(",")) continue;  // between the colours of a block pattern
    if (t.kind == TokenKind::Ident && unsupported_pattern_words().count(t.text)) {
      unsupported(t.loc, "pigment '" + t.text + "'");
      unsupported_seen = true;
      skip_feature_argument();
      continue;
    }
    fail(t.loc, "unexpected '" + t.text + "' in pigment");
  }
}

FinishDesc Parser::parse_finish(const FinishDesc& base) {
  Token open = expect_sym("{", "after finish");
  FinishDesc f = base;
  f.loc = open.loc;
  if (auto v = take_declared(Value::Kind::Finish)) f = *v->finish;
  for (;;) {
    Token t = next();
    if (t.sym("}")) return f;
    if (t.kind != TokenKind::Ident) fail(t.loc, "unexpected '" + t.text + "' in finish");
    const std::string& k = t.text;
    if (k == "ambient") {
      f.ambient = parse_color().rgb;
    } else if (k == "emission") {
      f.emission = parse_color().rgb;
    } else if (k == "diffuse") {
      accept_ident("albedo");
      f.diffuse = parse_float();
      if (accept_sym(",")) f.diffuse_back = parse_float();
    } else if (k == "brilliance") {
      f.brilliance = parse_float();
    } else if (k == "phong") {
      accept_ident("albedo");
      f.phong = parse_float();
    } else if (k == "phong_size") {
      f.phong_size = parse_float();
    } else if (k == "specular") {
      accept_ident("albedo");
      f.specular = parse_float();
    } else if (k == "roughness") {
      f.roughness = parse_float();
    } else if (k == "metallic") {
      f.metallic = starts_float(peek_raw()) ? parse_float() : 1.0;
    } else if (k == "reflection_exponent") {
      f.reflection_exponent = parse_float();
    } else if (k == "conserve_energy") {
      f.conserve_energy = parse_bool_optional(true);
    } else if (k == "reflection") {
      if (!accept_sym("{")) {
        f.reflection_min = f.reflection_max = parse_color().rgb;
        continue;
      }
      Color lo = parse_color().rgb, hi = lo;
      if (accept_sym(",")) hi = parse_color().rgb;
      f.reflection_min = lo;
      f.reflection_max = hi;
      for (;;) {
        Token r = next();
        if (r.sym("}")) break;
        if (r.ident("falloff")) f.reflection_falloff = parse_float();
        else if (r.ident("exponent")) f.reflection_exponent = parse_float();
        else if (r.ident("metallic")) f.reflection_metallic = starts_float(peek_raw()) ? parse_float() : 1.0;
        else if (r.ident("fresnel")) f.reflection_fresnel = parse_bool_optional(true);
        else fail(r.loc, "unexpected '" + r.text + "' in reflection { }");
      }
    } else if (k == "irid" || k == "subsurface") {
      unsupported(t.loc, "finish " + k);
      skip_block_after(t);
    } else if (k == "crand" || k == "reflect_metallic") {
      unsupported(t.loc, "finish " + k);
      if (k == "crand") parse_float();
    } else {
      fail(t.loc, "unexpected '" + k + "' in finish");
    }
  }
}

InteriorDesc Parser::parse_interior(const InteriorDesc& base) {
  Token open = expect_sym("{", "after interior");
  InteriorDesc in = base;
  in.loc = open.loc;
  if (auto v = take_declared(Value::Kind::Interior)) in = *v->interior;
  for (;;) {
    Token t = next();
    if (t.sym("}")) return in;
    const std::string& k = t.text;
    if (k == "ior") in.ior = parse_float();
    else if (k == "fade_distance") in.fade_distance = parse_float();
    else if (k == "fade_power") in.fade_power = parse_float();
    else if (k == "fade_color" || k == "fade_colour") in.fade_color = parse_color().rgb;
    else if (k == "caustics" || k == "dispersion" || k == "dispersion_samples") {
      unsupported(t.loc, "interior " + k);
      parse_float();
    } else if (k == "media") {
      unsupported(t.loc, "media");
      skip_block_after(t);
    } else {
      fail(t.loc, "unexpected '" + k + "' in interior");
    }
  }
}

}  // namespace lucent::pov
