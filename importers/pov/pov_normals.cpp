// SDL normals: `normal { [NORMAL_ID] pattern [, bump_size] modifiers }` with
// the patterns of PatternKind (bumps, dents, wrinkles, ripples and waves have
// their own perturbations; the others perturb by their slope), block patterns
// with listed normals, bump_size, accuracy, no_bump_scale, slope_map and
// normal_map, plus the pattern modifiers and transforms shared with pigments.
// Normal-only patterns Lucent lacks (facets, quilted, bump_map, average) warn
// once and leave the surface normal as is (a normal of pattern Solid), as does
// a normal without a pattern.
#include "core/base/error.h"
#include "core/materials/pattern.h"
#include "importers/pov/pov_parser.h"

namespace lucent::pov {

std::shared_ptr<NormalDesc> Parser::parse_normal(const std::shared_ptr<NormalDesc>& current) {
  Token open = expect_sym("{", "after normal");
  NormalDesc base;
  if (current) base = *current;
  else if (default_material_.normal) base = *default_material_.normal;
  else base.pattern = PatternKind::Solid;  // no pattern yet
  return std::make_shared<NormalDesc>(parse_normal_body(base, "}", open.loc));
}

NormalDesc Parser::parse_normal_body(const NormalDesc& base, const char* close, const SourceLoc& open) {
  NestingGuard guard(*this, open);
  NormalDesc n = base;
  n.loc = open;
  if (auto v = take_declared(Value::Kind::Normal)) n = *v->normal;
  bool unsupported_seen = false;
  for (;;) {
    Token t = next();
    if (t.sym(close)) {
      // No pattern (as in `#default { normal { bump_size 2 } }`) or an
      // unsupported one: a normal that leaves the surface normal as is.
      if (unsupported_seen) n.pattern = PatternKind::Solid;
      return n;
    }
    if (t.kind == TokenKind::End) fail(t.loc, std::string("missing '") + close + "' in normal");
    Transform step;
    if (try_transform(t, step)) {
      n.transform = n.transform.then(step);
      continue;
    }
    if (t.kind != TokenKind::Ident) fail(t.loc, "unexpected '" + t.text + "' in normal");
    const std::string& k = t.text;
    if (auto kind = pattern_keyword(k)) {
      n.pattern = *kind;
      n.map.clear();
      n.slope_map.clear();
      if (n.pattern == PatternKind::Gradient) n.params.gradient = parse_vector();
      int count = block_pattern_entries(n.pattern);
      if (count > 0) {
        n.accuracy = 0.02;
        for (int i = 0; i < count && peek().ident("normal"); ++i) {
          next();
          n.map.push_back({double(i), parse_normal(nullptr)});
          accept_sym(",");
        }
        while (!n.map.empty() && int(n.map.size()) < count) {
          auto flat = std::make_shared<NormalDesc>();
          flat->pattern = PatternKind::Solid;
          n.map.push_back({double(n.map.size()), flat});
        }
      }
      accept_sym(",");
      if (starts_float(peek())) n.amount = parse_float();
    } else if (k == "bump_size") {
      n.amount = parse_float();
    } else if (k == "accuracy") {
      n.accuracy = parse_float();
      if (!(n.accuracy > 0.0)) fail(t.loc, "accuracy must be positive");
    } else if (k == "no_bump_scale") {
      n.no_bump_scale = parse_bool_optional(true);
    } else if (k == "slope_map") {
      expect_sym("{", "after slope_map");
      n.slope_map.clear();
      for (;;) {
        Token e = next();
        if (e.sym("}")) break;
        if (!e.sym("[")) fail(e.loc, "expected '[' or '}' in slope_map, found '" + e.text + "'");
        SlopeMapEntry s;
        // `[0 <0, 1>]`: the value is read without comparisons, as POV-Ray does.
        Token vat = peek();
        Value value = numeric(parse_sum(false), vat.loc);
        if (value.kind != Value::Kind::Float) fail(vat.loc, "expected a float slope_map value");
        s.value = value.v[0];
        accept_sym(",");
        Token at = peek();
        Value hs = numeric(parse_expression(), at.loc);
        s.height = hs.v[0];
        s.slope = hs.terms > 1 ? hs.v[1] : hs.v[0];
        expect_sym("]", "after a slope_map entry");
        n.slope_map.push_back(s);
      }
    } else if (k == "normal_map" && unsupported_seen) {
      skip_block_after(t);  // the map of an unsupported pattern (average)
    } else if (k == "normal_map") {
      expect_sym("{", "after normal_map");
      n.map.clear();
      for (;;) {
        Token e = next();
        if (e.sym("}")) break;
        if (!e.sym("[")) fail(e.loc, "expected '[' or '}' in normal_map, found '" + e.text + "'");
        double value = parse_float();
        accept_sym(",");
        NormalDesc fresh;
        if (default_material_.normal) fresh = *default_material_.normal;
        else fresh.pattern = PatternKind::Solid;
        NormalDesc entry = parse_normal_body(fresh, "]", e.loc);
        n.map.push_back({value, std::make_shared<NormalDesc>(entry)});
      }
    } else if (try_pattern_modifier(n.params, t)) {
      continue;
    } else if (k == "bump_map" || k == "facets" || k == "quilted" || k == "average" ||
               unsupported_pattern_words().count(k)) {
      unsupported(t.loc, "normal '" + k + "'");
      unsupported_seen = true;
      skip_feature_argument();
      accept_sym(",");
      if (starts_float(peek())) parse_float();  // its bump_size
    } else {
      fail(t.loc, "unexpected '" + k + "' in normal");
    }
  }
}

}  // namespace lucent::pov
