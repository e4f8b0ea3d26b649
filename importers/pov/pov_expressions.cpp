// The SDL expression evaluator: precedence climbing over ?:, |, &,
// comparisons, + -, * /, unary operators, `.x`-style component access, and
// the primaries (numbers, strings, vectors, colours, identifiers, arrays);
// plus colour parsing and the right-hand sides of #declare.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/base/error.h"
#include "importers/pov/pov_keywords.h"
#include "importers/pov/pov_parser.h"

namespace lucent::pov {

namespace {

bool truthy(const Value& v) {
  return std::fabs(v.v[0]) > 1e-10;
}

// Both operands brought to the same number of terms, POV-Ray style: a float
// fills every term, a shorter vector is padded with zeros.
void promote(Value& a, Value& b) {
  int n = std::max(a.terms, b.terms);
  auto widen = [n](Value& x) {
    if (x.terms == n) return;
    if (x.terms == 1)
      for (int i = 1; i < n; ++i) x.v[size_t(i)] = x.v[0];
    else
      for (int i = x.terms; i < n; ++i) x.v[size_t(i)] = 0.0;
    x.terms = n;
  };
  widen(a);
  widen(b);
  Value::Kind k = (a.kind == Value::Kind::Color || b.kind == Value::Kind::Color) ? Value::Kind::Color
                  : n > 1                                                      ? Value::Kind::Vector
                                                                               : Value::Kind::Float;
  a.kind = b.kind = k;
  if (k == Value::Kind::Color) {
    for (int i = n; i < 5; ++i) a.v[size_t(i)] = b.v[size_t(i)] = 0.0;
    a.terms = b.terms = 5;
  }
}

double srgb_decode(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

bool is_color_keyword(const std::string& s) {
  return s == "rgb" || s == "rgbf" || s == "rgbt" || s == "rgbft" || s == "srgb" || s == "srgbf" ||
         s == "srgbt" || s == "srgbft" || s == "red" || s == "green" || s == "blue" ||
         s == "filter" || s == "transmit" || s == "color" || s == "colour";
}

}  // namespace

Value Parser::numeric(const Value& v, const SourceLoc& loc) const {
  if (!v.numeric()) fail(loc, std::string("expected a number or vector, found a ") + kind_name(v.kind));
  return v;
}

Value Parser::parse_expression() {
  Token at = peek();
  NestingGuard guard(*this, at.loc);
  return parse_conditional(false);
}

double Parser::parse_float_any() {
  Token at = peek();
  Value v = parse_expression();
  if (v.kind != Value::Kind::Float)
    fail(at.loc, std::string("expected a float, found a ") + kind_name(v.kind));
  return v.v[0];
}

// A NaN or infinite number in a scene's values (sizes, positions, colours,
// transforms, the camera, ...) would poison the render: an error where the
// expression starts. (POV-Ray goes on with them; only conditions may be
// infinite, through parse_float_any.)
void Parser::require_finite(const Value& v, const SourceLoc& loc) {
  for (int i = 0; i < std::max(v.terms, 1); ++i)
    if (!std::isfinite(v.v[size_t(i)]))
      fail(loc, std::string("expected a finite number, but this ") + (v.terms > 1 ? "vector's component " +
                std::to_string(i) + " is " : "value is ") +
                (std::isnan(v.v[size_t(i)]) ? "NaN" : "infinite") +
                " (a division by zero, or an overflow such as 1e400 or pow(10, 400))");
}

double Parser::parse_float() {
  Token at = peek();
  Value v = parse_expression();
  if (v.kind != Value::Kind::Float)
    fail(at.loc, std::string("expected a float, found a ") + kind_name(v.kind));
  require_finite(v, at.loc);
  return v.v[0];
}

Vec3 Parser::parse_normal_vector() {
  Token at = peek();
  Value v = numeric(parse_expression(), at.loc);
  Vec3 n = v.terms == 1 ? Vec3(v.v[0]) : Vec3(v.v[0], v.v[1], v.terms > 2 ? v.v[2] : 0.0);
  if (!is_finite(n)) {
    // Sanitised: treated as a zero-length normal (which the mesh code replaces).
    warn(at.loc, "a mesh normal is not finite (NaN or infinity); it is treated as a zero-length normal");
    return Vec3(0.0);
  }
  return n;
}

Vec3 Parser::parse_vector() {
  Token at = peek();
  Value v = numeric(parse_expression(), at.loc);
  require_finite(v, at.loc);
  if (v.terms == 1) return Vec3(v.v[0]);
  return Vec3(v.v[0], v.v[1], v.terms > 2 ? v.v[2] : 0.0);
}

bool Parser::starts_float(const Token& t) const {
  if (t.kind == TokenKind::Number || t.sym("(") || t.sym("-") || t.sym("+") || t.sym("!")) return true;
  if (t.kind != TokenKind::Ident) return false;
  if (has_role(t.text, kFloatStart)) return true;
  const Value* v = lookup(t.text);
  return v && (v->kind == Value::Kind::Float || v->kind == Value::Kind::Macro ||
               v->kind == Value::Kind::Function);
}

bool Parser::parse_bool_optional(bool dflt) {
  if (!starts_float(peek_raw())) return dflt;
  return std::fabs(parse_float()) > 1e-10;
}

Value Parser::parse_conditional(bool in_vector) {
  Value c = parse_or(in_vector);
  if (!peek_raw().sym("?")) return c;
  Token q = next();
  numeric(c, q.loc);
  Value a = parse_conditional(in_vector);
  expect_sym(":", "in a ?: expression");
  Value b = parse_conditional(in_vector);
  return truthy(c) ? a : b;
}

Value Parser::parse_or(bool in_vector) {
  Value l = parse_and(in_vector);
  while (peek_raw().sym("|")) {
    Token op = next();
    Value r = parse_and(in_vector);
    l = Value::number(truthy(numeric(l, op.loc)) || truthy(numeric(r, op.loc)) ? 1.0 : 0.0);
  }
  return l;
}

Value Parser::parse_and(bool in_vector) {
  Value l = parse_relation(in_vector);
  while (peek_raw().sym("&")) {
    Token op = next();
    Value r = parse_relation(in_vector);
    l = Value::number(truthy(numeric(l, op.loc)) && truthy(numeric(r, op.loc)) ? 1.0 : 0.0);
  }
  return l;
}

Value Parser::parse_relation(bool in_vector) {
  Value l = parse_sum(in_vector);
  for (;;) {
    Token op = peek_raw();
    if (op.kind != TokenKind::Symbol) return l;
    const std::string& s = op.text;
    bool rel = s == "<" || s == "<=" || s == "=" || s == "!=" || s == ">=" || (s == ">" && !in_vector);
    // `<a> <b>`: a vector right after a vector literal starts the next value.
    if (s == "<" && last_.sym(">")) rel = false;
    if (!rel) return l;
    next();
    Value r = parse_sum(in_vector);
    auto cmp = [&s](double d) {
      if (s == "<") return d < 0;
      if (s == "<=") return d <= 0;
      if (s == "=") return d == 0;
      if (s == "!=") return d != 0;
      if (s == ">=") return d >= 0;
      return d > 0;
    };
    if (l.kind == Value::Kind::String || r.kind == Value::Kind::String) {
      if (l.kind != r.kind) fail(op.loc, "cannot compare a string with a " + std::string(kind_name(l.kind == Value::Kind::String ? r.kind : l.kind)));
      int c = l.str.compare(r.str);
      l = Value::number(cmp(c) ? 1.0 : 0.0);
      continue;
    }
    numeric(l, op.loc);
    numeric(r, op.loc);
    promote(l, r);
    for (int i = 0; i < l.terms; ++i) {
      double d = l.v[size_t(i)] - r.v[size_t(i)];
      if (s == "=" || s == "!=") d = std::fabs(d) < 1e-10 ? 0.0 : d;
      l.v[size_t(i)] = cmp(d) ? 1.0 : 0.0;
    }
  }
}

Value Parser::parse_sum(bool in_vector) {
  Value l = parse_product(in_vector);
  for (;;) {
    Token op = peek_raw();
    if (!op.sym("+") && !op.sym("-")) return l;
    next();
    Value r = parse_product(in_vector);
    numeric(l, op.loc);
    numeric(r, op.loc);
    promote(l, r);
    for (int i = 0; i < l.terms; ++i)
      l.v[size_t(i)] += op.text == "+" ? r.v[size_t(i)] : -r.v[size_t(i)];
  }
}

Value Parser::parse_product(bool in_vector) {
  Value l = parse_unary(in_vector);
  for (;;) {
    Token op = peek_raw();
    if (!op.sym("*") && !op.sym("/")) return l;
    next();
    Value r = parse_unary(in_vector);
    numeric(l, op.loc);
    numeric(r, op.loc);
    promote(l, r);
    for (int i = 0; i < l.terms; ++i) {
      double& a = l.v[size_t(i)];
      double b = r.v[size_t(i)];
      if (op.text == "*") {
        a *= b;
      } else if (b == 0.0) {
        a = HUGE_VAL;
        if (warned_.insert("divide by zero").second) warn(op.loc, "divide by zero");
      } else {
        a /= b;
      }
    }
  }
}

Value Parser::parse_unary(bool in_vector) {
  Token t = next();
  if (t.sym("-") || t.sym("+") || t.sym("!")) {
    NestingGuard guard(*this, t.loc);
    Value v = numeric(parse_unary(in_vector), t.loc);
    if (t.text == "-")
      for (int i = 0; i < v.terms; ++i) v.v[size_t(i)] = -v.v[size_t(i)];
    if (t.text == "!") v = Value::number(truthy(v) ? 0.0 : 1.0);
    return v;
  }
  unget(t);
  return parse_postfix(parse_primary());
}

Value Parser::parse_postfix(Value v) {
  while (peek_raw().sym(".")) {
    Token dot = next();
    Token c = next();
    int i = -1;
    if (c.ident("x") || c.ident("u") || c.ident("red")) i = 0;
    else if (c.ident("y") || c.ident("v") || c.ident("green")) i = 1;
    else if (c.ident("z") || c.ident("blue")) i = 2;
    else if (c.ident("t") || c.ident("filter")) i = 3;
    else if (c.ident("transmit")) i = 4;
    else if (c.ident("gray") || c.ident("grey")) {
      numeric(v, c.loc);
      v = Value::number(0.297 * v.v[0] + 0.589 * v.v[1] + 0.114 * v.v[2]);
      continue;
    } else {
      fail(c.loc, "expected x, y, z, t, u, v or a colour component after '.'");
    }
    numeric(v, dot.loc);
    if (i >= v.terms) fail(c.loc, "'." + c.text + "' of a value with " + std::to_string(v.terms) + " terms");
    v = Value::number(v.v[size_t(i)]);
  }
  return v;
}

Value Parser::parse_primary() {
  Token t = next();
  NestingGuard guard(*this, t.loc);
  switch (t.kind) {
    case TokenKind::Number: return Value::number(t.number);
    case TokenKind::String: return Value::string(t.text);
    case TokenKind::End: fail(t.loc, "expected an expression, found the end of the input");
    default: break;
  }
  if (t.sym("(")) {
    Value v = parse_conditional(false);
    expect_sym(")", "to close '('");
    return v;
  }
  if (t.sym("<")) {
    Value v;
    v.kind = Value::Kind::Vector;
    v.terms = 0;
    for (;;) {
      Token at = peek();
      Value c = parse_conditional(true);
      if (c.kind != Value::Kind::Float) fail(at.loc, std::string("vector terms must be floats, found a ") + kind_name(c.kind));
      if (v.terms == 5) fail(at.loc, "a vector has at most 5 terms");
      v.v[size_t(v.terms++)] = c.v[0];
      Token sep = next();
      if (sep.sym(">")) break;
      if (sep.sym(",")) {
        if (peek_raw().sym(">")) {  // a trailing comma: <0.2, 0.1, 0.5,>
          next();
          break;
        }
        continue;
      }
      // POV-Ray allows the commas between terms to be left out: <-1 0 0>.
      if (sep.kind == TokenKind::End || sep.sym(";") || sep.sym("}") || sep.sym(")"))
        fail(sep.loc, "expected ',' or '>' in a vector, found '" + sep.text + "'");
      unget(sep);
    }
    if (v.terms < 2) fail(t.loc, "a vector needs at least 2 terms");
    return v;
  }
  if (t.kind != TokenKind::Ident) fail(t.loc, "expected an expression, found '" + t.text + "'");
  const std::string& s = t.text;
  if (is_color_keyword(s)) {
    unget(t);
    ColorFT c = parse_color();
    return Value::color(c.rgb.r, c.rgb.g, c.rgb.b, c.filter, c.transmit);
  }
  if (s == "x") return Value::vector({1, 0, 0});
  if (s == "y") return Value::vector({0, 1, 0});
  if (s == "z") return Value::vector({0, 0, 1});
  if (s == "t" || s == "u" || s == "v") {
    Value r;
    r.kind = Value::Kind::Vector;
    r.terms = s == "t" ? 4 : 2;
    if (s == "t") r.v[3] = 1.0;
    else r.v[s == "u" ? 0 : 1] = 1.0;
    return r;
  }
  if (s == "pi") return Value::number(M_PI);
  if (s == "tau") return Value::number(2.0 * M_PI);
  if (s == "true" || s == "yes" || s == "on") return Value::number(1.0);
  if (s == "false" || s == "no" || s == "off") return Value::number(0.0);
  if (s == "clock") return Value::number(opts_.clock);
  if (s == "clock_delta") return Value::number(opts_.clock_delta);
  if (s == "clock_on") return Value::number(opts_.clock_on ? 1.0 : 0.0);
  if (s == "frame_number") return Value::number(opts_.frame_number);
  if (s == "initial_frame") return Value::number(opts_.initial_frame);
  if (s == "final_frame") return Value::number(opts_.final_frame);
  if (s == "initial_clock") return Value::number(opts_.initial_clock);
  if (s == "final_clock") return Value::number(opts_.final_clock);
  if (s == "version") return Value::number(version_);
  if (s == "image_width") return Value::number(double(opts_.image_width));
  if (s == "image_height") return Value::number(double(opts_.image_height));
  Value q;
  if (try_object_query(t, q)) return q;
  Value f;
  if (try_function(t, f)) return f;
  return parse_identifier_value(t);
}

Value Parser::parse_identifier_value(const Token& t) {
  const Value* found = lookup(t.text);
  if (!found) {
    if (is_keyword(t.text)) fail(t.loc, "expected an expression, found the keyword '" + t.text + "'");
    fail(t.loc, "undeclared identifier '" + t.text + "'");
  }
  Value v = *found;
  if (v.kind == Value::Kind::Function) {
    if (!peek_raw().sym("(")) return v;  // the function itself (passed to a macro, say)
    return call_function(t, *v.function);
  }
  if (v.kind == Value::Kind::Spline) {
    if (!peek_raw().sym("(")) return v;
    return call_spline(t, *v.spline);
  }
  while (v.kind == Value::Kind::Array && peek_raw().sym("[")) {
    std::vector<int> index;
    while (index.size() < v.array->dims.size() && accept_sym("[")) {
      double i = parse_float();
      expect_sym("]");
      index.push_back(int(i));
    }
    const PovArray& a = *v.array;
    if (index.size() != a.dims.size()) fail(t.loc, "wrong number of subscripts for array " + t.text);
    size_t flat = 0;
    for (size_t i = 0; i < index.size(); ++i) {
      if (index[i] < 0 || index[i] >= a.dims[i])
        fail(t.loc, "subscript " + std::to_string(index[i]) + " out of range for array " + t.text);
      flat = flat * size_t(a.dims[i]) + size_t(index[i]);
    }
    if (!a.items[flat]) fail(t.loc, "array element of " + t.text + " is not initialised");
    v = *a.items[flat];
  }
  return v;
}

ColorFT Parser::parse_color() {
  Value c = Value::color(0, 0, 0);
  bool any = false;
  for (;;) {
    Token t = any ? peek_raw() : peek();
    std::string k = t.kind == TokenKind::Ident ? t.text : std::string();
    if (k == "color" || k == "colour") {
      if (any) break;  // the next colour starts here
      next();
      continue;
    }
    bool form_word = k.rfind("rgb", 0) == 0 || k.rfind("srgb", 0) == 0;
    if (form_word && any) break;  // as POV-Ray: a second rgb... starts the next colour
    if (!is_color_keyword(k)) {
      if (any) break;
      Token at = peek();
      Value e = numeric(parse_expression(), at.loc);
      require_finite(e, at.loc);
      if (e.kind == Value::Kind::Color) {
        c = e;
      } else if (e.terms == 1) {
        c.v[0] = c.v[1] = c.v[2] = e.v[0];
      } else {
        for (int i = 0; i < e.terms && i < 5; ++i) c.v[size_t(i)] = e.v[size_t(i)];
      }
      any = true;
      continue;
    }
    next();
    any = true;
    if (k == "red" || k == "green" || k == "blue" || k == "filter" || k == "transmit") {
      int i = k == "red" ? 0 : k == "green" ? 1 : k == "blue" ? 2 : k == "filter" ? 3 : 4;
      c.v[size_t(i)] = parse_float();
      continue;
    }
    bool srgb = k[0] == 's';
    std::string form = srgb ? k.substr(1) : k;
    Token at = peek();
    Value e = numeric(parse_expression(), at.loc);
      require_finite(e, at.loc);
    size_t need = form == "rgb" ? 3 : form == "rgbft" ? 5 : 4;
    if (e.terms == 1) {
      for (size_t i = 0; i < need; ++i) e.v[i] = e.v[0];
    } else if (size_t(e.terms) < need) {
      fail(at.loc, k + " needs a vector of " + std::to_string(need) + " terms");
    }
    c.v[0] = e.v[0];
    c.v[1] = e.v[1];
    c.v[2] = e.v[2];
    if (form == "rgbf") c.v[3] = e.v[3];
    if (form == "rgbt") c.v[4] = e.v[3];
    if (form == "rgbft") {
      c.v[3] = e.v[3];
      c.v[4] = e.v[4];
    }
    if (srgb)  // sRGB to linear, then into the working gamma (POV-Ray's workingGammaToSRGB)
      for (size_t i = 0; i < 3; ++i) {
        c.v[i] = srgb_decode(c.v[i]);
        double g = scene_.globals.assumed_gamma;
        if (!scene_.globals.gamma_off && std::fabs(g - 1.0) > 1e-9 && c.v[i] > 0.0)
          c.v[i] = std::pow(c.v[i], 1.0 / g);
      }
  }
  ColorFT out;
  out.rgb = Color(c.v[0], c.v[1], c.v[2]);
  out.filter = c.v[3];
  out.transmit = c.v[4];
  return out;
}

Value Parser::parse_array_decl(const SourceLoc& loc) {
  // Array initialisers may hold arrays: count the nesting like any block.
  NestingGuard guard(*this, loc);
  auto arr = std::make_shared<PovArray>();
  while (peek_raw().sym("[")) {
    next();
    double n = parse_float();
    expect_sym("]");
    if (!(n >= 1) || n > double(opts_.max_array_elements)) {
      char given[64];
      std::snprintf(given, sizeof given, "%.15g", n);
      fail(loc, "array size must be between 1 and " + std::to_string(opts_.max_array_elements) +
                    " (PovOptions::max_array_elements), not " + given);
    }
    arr->dims.push_back(int(n));
  }
  if (arr->dims.empty()) fail(loc, "array needs a size, as array[N]");
  double total = 1;
  for (int d : arr->dims) total *= double(d);
  if (total > double(opts_.max_array_elements))
    fail(loc, "array of " + std::to_string(uint64_t(total)) + " elements is larger than " +
                  std::to_string(opts_.max_array_elements) + " (PovOptions::max_array_elements)");
  account(uint64_t(total) * (sizeof(std::shared_ptr<Value>) + sizeof(Value)), loc);
  arr->items.resize(size_t(total));
  if (peek_raw().sym("{")) {
    // Nested braces per dimension; elements fill in row-major order.
    size_t filled = 0;
    std::function<void(size_t)> fill = [&](size_t dim) {
      Token open = expect_sym("{", "in the array initialiser");
      for (int i = 0; i < arr->dims[dim]; ++i) {
        if (i > 0) accept_sym(",");  // optional, as everywhere POV-Ray uses Parse_Comma
        if (dim + 1 < arr->dims.size()) {
          fill(dim + 1);
        } else {
          arr->items[filled++] = std::make_shared<Value>(parse_rvalue());
        }
      }
      accept_sym(",");
      expect_sym("}", "after the array elements (too many?)");
      (void)open;
    };
    fill(0);
  }
  Value v;
  v.kind = Value::Kind::Array;
  v.array = arr;
  return v;
}

}  // namespace lucent::pov
