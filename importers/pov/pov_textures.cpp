// SDL textures: plain texture blocks (pigment, finish, normal, transforms),
// patterned textures (a pattern with listed `texture {}` entries for block
// patterns, or a texture_map of texture bodies), layered textures (several
// textures in a row, the last on top) and material blocks, each starting from
// a declared identifier when one comes first.
//
// POV-Ray facts (parse.cpp Link_Textures, parstxtr.cpp): a texture written
// after another on an object is layered on top of it; a patterned texture
// can neither be layered over nor lie over other layers; pigment, normal and
// finish given directly on an object change its top layer; texture_map
// entries are texture bodies (`[0.5 T_Gold]`, `[0.5 pigment {..} finish {..}]`).
#include "core/base/error.h"
#include "core/materials/pattern.h"
#include "importers/pov/pov_keywords.h"
#include "importers/pov/pov_parser.h"

namespace lucent::pov {

namespace {

// The unsupported words that modify a pattern rather than name one.
bool is_modifier_word(const std::string& k) {
  return has_role(k, kPatternModifier);
}

bool patterned(const MaterialDesc& m) {
  return m.layers.size() == 1 && m.layers[0].pattern != PatternKind::Solid;
}

}  // namespace

Parser::PlainFields Parser::top_fields(MaterialDesc& m, const SourceLoc& loc) {
  if (m.layers.empty()) return {m.pigment, m.finish, m.normal};
  TextureDesc& top = m.layers.back();
  if (top.pattern != PatternKind::Solid)
    fail(loc, "a patterned texture has no pigment, finish or normal of its own to change");
  return {top.pigment, top.finish, top.normal};
}

void Parser::layer_texture(MaterialDesc& below, const MaterialDesc& above, const SourceLoc& loc) {
  std::vector<TextureDesc> lo = texture_layers(below), hi = texture_layers(above);
  if (lo.back().pattern != PatternKind::Solid) fail(loc, "cannot layer over a patterned texture");
  if (hi.back().pattern != PatternKind::Solid)
    fail(loc, "cannot layer a patterned texture over another texture");
  lo.insert(lo.end(), hi.begin(), hi.end());
  below.layers = std::move(lo);
}

MaterialDesc Parser::parse_layered_textures(const MaterialDesc& first) {
  MaterialDesc m = first;
  while (peek_raw().ident("texture")) {
    Token layer = next();
    MaterialDesc above = parse_texture(default_material_);
    layer_texture(m, above, layer.loc);
  }
  return m;
}

MaterialDesc Parser::parse_texture(const MaterialDesc& base) {
  Token open = expect_sym("{", "after texture");
  return parse_texture_body(base, "}", open.loc);
}

MaterialDesc Parser::parse_texture_body(const MaterialDesc& base, const char* close,
                                        const SourceLoc& open) {
  NestingGuard guard(*this, open);
  MaterialDesc m = base;
  m.loc = open;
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
    if (t.sym(close)) return m;
    if (t.kind == TokenKind::End) fail(t.loc, std::string("missing '") + close + "' in texture");
    Transform step;
    if (try_transform(t, step)) {
      transform_material(m, step);
      continue;
    }
    if (t.kind != TokenKind::Ident) fail(t.loc, "unexpected '" + t.text + "' in texture");
    const std::string& k = t.text;
    if (k == "pigment") {
      PigmentDesc& p = top_fields(m, t.loc).pigment;
      p = parse_pigment(p);
    } else if (k == "finish") {
      FinishDesc& f = top_fields(m, t.loc).finish;
      f = parse_finish(f);
    } else if (k == "normal") {
      std::shared_ptr<NormalDesc>& n = top_fields(m, t.loc).normal;
      n = parse_normal(n);
    } else if (auto kind = pattern_keyword(k)) {
      TextureDesc pt;
      pt.pattern = *kind;
      pt.loc = t.loc;
      if (pt.pattern == PatternKind::Gradient) pt.params.gradient = parse_vector();
      int count = block_pattern_entries(pt.pattern);
      for (int i = 0; i < count; ++i) {
        TextureMapEntry e{double(i), texture_layers(default_material_)};
        if (peek().ident("texture")) {
          next();
          e.layers = texture_layers(parse_texture(default_material_));
          accept_sym(",");
        }
        pt.map.push_back(std::move(e));
      }
      m.layers = {std::move(pt)};
    } else if (k == "texture_map") {
      if (!patterned(m) || block_pattern_entries(m.layers[0].pattern) > 0)
        fail(t.loc, "texture_map needs a continuous pattern before it in the texture");
      expect_sym("{", "after texture_map");
      std::vector<TextureMapEntry> map;
      for (;;) {
        Token e = next();
        if (e.sym("}")) break;
        if (!e.sym("[")) fail(e.loc, "expected '[' or '}' in texture_map, found '" + e.text + "'");
        double value = parse_float();
        accept_sym(",");
        MaterialDesc entry = parse_texture_body(default_material_, "]", e.loc);
        map.push_back({value, texture_layers(entry)});
      }
      if (map.empty()) fail(t.loc, "texture_map without entries");
      m.layers[0].map = std::move(map);
    } else if (patterned(m) && try_pattern_modifier(m.layers[0].params, t)) {
      continue;
    } else if (!patterned(m) && try_pattern_modifier(top_fields(m, t.loc).pigment.params, t)) {
      continue;
    } else if (k == "uv_mapping") {
      unsupported(t.loc, "uv_mapping");
    } else if (k == "material_map" || k == "tiles" || unsupported_pattern_words().count(k)) {
      unsupported(t.loc, "texture " + k);
      skip_feature_argument();
      if (!is_modifier_word(k)) {
        // An unsupported pattern: the rest of the texture depends on it, so
        // the texture stays as it was before it.
        skip_until(close);
        return m;
      }
    } else {
      fail(t.loc, "unexpected '" + k + "' in texture");
    }
  }
}

MaterialDesc Parser::parse_material(const MaterialDesc& base) {
  Token open = expect_sym("{", "after material");
  MaterialDesc m = base;
  if (auto v = take_declared(Value::Kind::Texture)) m = *v->texture;
  bool textured = false;  // the first texture replaces the base's, later ones layer on it
  for (;;) {
    Token t = next();
    if (t.sym("}")) return m;
    Transform step;
    if (try_transform(t, step)) {
      transform_material(m, step);
    } else if (t.ident("texture")) {
      InteriorDesc keep = m.interior;
      MaterialDesc tex = parse_texture(default_material_);
      if (textured) {
        layer_texture(m, tex, t.loc);
      } else {
        m = tex;
        textured = true;
      }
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
