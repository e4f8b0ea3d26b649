// SDL materials: pigment (solid colours and checker; other patterns warn),
// finish (every FinishDesc field), interior, texture and material blocks,
// with declared identifiers as the starting point and later overrides; and
// the transformation modifiers shared by everything.
#include <cmath>

#include "core/base/error.h"
#include "importers/pov/pov_parser.h"

namespace lucent::pov {

namespace {

bool starts_color(const Token& t) {
  static const std::set<std::string> k = {"rgb",  "rgbf",   "rgbt", "rgbft", "srgb",     "srgbf",
                                          "srgbt", "srgbft", "red",  "green", "blue",     "filter",
                                          "transmit", "color", "colour"};
  return t.kind == TokenKind::Ident && k.count(t.text);
}

// Pigment patterns Lucent does not render yet, and modifiers that only
// matter to them; each takes an optional value or block.
const std::set<std::string>& unsupported_pattern_words() {
  static const std::set<std::string> k = {
      "aoi", "average", "cells", "crackle",
      "density_file", "facets", "function",
      "image_map", "image_pattern", "julia", "magnet", "mandel",
      "object", "pavement", "planar", "quilted", "slope",
      "spiral1", "spiral2", "square", "tiling", "triangular",
      "pigment_map",
      "scallop_wave",
      "warp", "quick_color", "quick_colour", "uv_mapping",
      "form", "metric", "offset", "control0", "control1", "orientation",
      "accuracy", "arms", "coords", "interpolate", "once", "map_type", "gamma", "premultiplied"};
  return k;
}

}  // namespace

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
  NestingGuard guard(*this, open.loc);
  PigmentDesc p = base;
  p.loc = open.loc;
  if (auto v = take_declared(Value::Kind::Pigment)) p = *v->pigment;
  bool unsupported_seen = false;  // an unsupported pattern: its first colour stands in as a solid
  bool fallback_taken = false;
  for (;;) {
    Token t = next();
    if (t.sym("}")) return p;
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

MaterialDesc Parser::parse_texture(const MaterialDesc& base) {
  Token open = expect_sym("{", "after texture");
  NestingGuard guard(*this, open.loc);
  MaterialDesc m = base;
  m.loc = open.loc;
  Token first = peek();
  if (first.kind == TokenKind::Ident) {
    const Value* v = lookup(first.text);
    Value held;
    if (v && v->kind == Value::Kind::Array) {
      held = parse_identifier_value(next());
      if (held.kind != Value::Kind::Texture) fail(first.loc, "expected a texture, found a " + std::string(kind_name(held.kind)));
      v = &held;
      unget(first);  // consumed below like a plain identifier
    }
    if (v && v->kind == Value::Kind::Texture) {
      next();
      InteriorDesc keep = m.interior;
      m = *v->texture;
      m.interior = keep;
    }
  }
  for (;;) {
    Token t = next();
    if (t.sym("}")) return m;
    Transform step;
    if (try_transform(t, step)) {
      m.pigment.transform = m.pigment.transform.then(step);
    } else if (t.ident("pigment")) {
      m.pigment = parse_pigment(m.pigment);
    } else if (t.ident("finish")) {
      m.finish = parse_finish(m.finish);
    } else if (t.ident("normal")) {
      unsupported(t.loc, "normal");
      skip_block_after(t);
    } else if (t.ident("uv_mapping")) {
      unsupported(t.loc, "uv_mapping");
    } else if (t.ident("checker") || t.ident("hexagon") || t.ident("brick") || t.ident("gradient") ||
               t.ident("marble") || t.ident("wood") || t.ident("bozo") || t.ident("granite") ||
               t.ident("agate") || t.ident("leopard") || t.ident("onion") || t.ident("radial") ||
               t.ident("spotted") || t.ident("bumps") || t.ident("wrinkles") || t.ident("ripples") ||
               t.ident("waves") || t.ident("dents") || t.ident("boxed") || t.ident("spherical") ||
               t.ident("cylindrical")) {
      unsupported(t.loc, "patterned textures (texture maps)");
      skip_braced();
      return m;
    } else if (t.ident("material_map") || t.ident("texture_map") || t.ident("tiles") ||
               unsupported_pattern_words().count(t.text)) {
      unsupported(t.loc, "texture " + t.text);
      if (peek_raw().sym("{")) {
        next();
        skip_braced();
      }
    } else {
      fail(t.loc, "unexpected '" + t.text + "' in texture");
    }
  }
}

MaterialDesc Parser::parse_material(const MaterialDesc& base) {
  Token open = expect_sym("{", "after material");
  MaterialDesc m = base;
  if (auto v = take_declared(Value::Kind::Texture)) m = *v->texture;
  for (;;) {
    Token t = next();
    if (t.sym("}")) return m;
    Transform step;
    if (try_transform(t, step)) {
      m.pigment.transform = m.pigment.transform.then(step);
    } else if (t.ident("texture")) {
      InteriorDesc keep = m.interior;
      m = parse_texture(m);
      m.interior = keep;
    } else if (t.ident("interior")) {
      m.interior = parse_interior(m.interior);
    } else {
      fail(t.loc, "unexpected '" + t.text + "' in material");
    }
  }
  (void)open;
}

}  // namespace lucent::pov
