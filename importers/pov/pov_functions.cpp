// The SDL built-in functions (maths, vectors, strings, rand/seed with
// POV-Ray's own generator, defined/dimensions) and the reserved-word check
// (pov_keywords.h holds the words).
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/base/error.h"
#include "importers/pov/pov_keywords.h"
#include "importers/pov/pov_parser.h"

namespace lucent::pov {

namespace {


}  // namespace

bool Parser::is_keyword(const std::string& s) const {
  return has_role(s, kReserved);
}

double Parser::next_rand(int stream, const SourceLoc& loc) {
  if (stream < 0 || size_t(stream) >= rand_streams_.size()) fail(loc, "illegal random number generator");
  uint32_t& s = rand_streams_[size_t(stream)];
  s = s * 1812433253u + 12345u;
  return double(s) / double(0xFFFFFFFFu);
}

bool Parser::try_function(const Token& t, Value& out) {
  const std::string& n = t.text;
  if (!has_role(n, kFunction)) return false;
  expect_sym("(", ("after " + n).c_str());
  if (n == "defined" || n == "dimensions" || n == "dimension_size") {
    Token id = next();
    if (id.kind != TokenKind::Ident) fail(id.loc, "expected an identifier in " + n + "()");
    const Value* v = lookup(id.text);
    if (n == "defined") {
      expect_sym(")");
      out = Value::number(v || is_open_file(id.text) ? 1.0 : 0.0);
      return true;
    }
    if (!v || v->kind != Value::Kind::Array) fail(id.loc, "'" + id.text + "' is not an array");
    if (n == "dimensions") {
      expect_sym(")");
      out = Value::number(double(v->array->dims.size()));
      return true;
    }
    expect_sym(",");
    int d = parse_int();
    expect_sym(")");
    if (d < 1 || d > int(v->array->dims.size())) fail(id.loc, "dimension_size: no such dimension");
    out = Value::number(double(v->array->dims[size_t(d - 1)]));
    return true;
  }
  std::vector<Value> a;
  std::vector<SourceLoc> at;
  if (!peek_raw().sym(")")) {
    do {
      at.push_back(peek().loc);
      a.push_back(parse_expression());
    } while (accept_sym(","));
  }
  expect_sym(")", ("after the arguments of " + n).c_str());
  auto need = [&](size_t lo, size_t hi) {
    if (a.size() < lo || a.size() > hi)
      fail(t.loc, n + "() takes " + std::to_string(lo) + (hi != lo ? " or more" : "") + " arguments");
  };
  auto f = [&](size_t i) {
    if (a[i].kind != Value::Kind::Float) fail(at[i], n + "(): expected a float argument");
    return a[i].v[0];
  };
  auto vec = [&](size_t i) {
    numeric(a[i], at[i]);
    return a[i].vec3();
  };
  auto s = [&](size_t i) -> const std::string& {
    if (a[i].kind != Value::Kind::String) fail(at[i], n + "(): expected a string argument");
    return a[i].str;
  };
  using F1 = double (*)(double);
  static const std::map<std::string, F1> kUnary = {
      {"abs", [](double x) { return std::fabs(x); }},   {"acos", [](double x) { return std::acos(x); }},
      {"acosh", [](double x) { return std::acosh(x); }}, {"asin", [](double x) { return std::asin(x); }},
      {"asinh", [](double x) { return std::asinh(x); }}, {"atan", [](double x) { return std::atan(x); }},
      {"atanh", [](double x) { return std::atanh(x); }}, {"ceil", [](double x) { return std::ceil(x); }},
      {"cos", [](double x) { return std::cos(x); }},     {"cosh", [](double x) { return std::cosh(x); }},
      {"degrees", [](double x) { return x * 180.0 / M_PI; }},
      {"exp", [](double x) { return std::exp(x); }},     {"floor", [](double x) { return std::floor(x); }},
      {"int", [](double x) { return std::trunc(x); }},   {"ln", [](double x) { return std::log(x); }},
      {"log", [](double x) { return std::log10(x); }},
      {"radians", [](double x) { return x * M_PI / 180.0; }},
      {"sin", [](double x) { return std::sin(x); }},     {"sinh", [](double x) { return std::sinh(x); }},
      {"sqrt", [](double x) { return std::sqrt(x); }},   {"tan", [](double x) { return std::tan(x); }},
      {"tanh", [](double x) { return std::tanh(x); }}};
  if (auto u = kUnary.find(n); u != kUnary.end()) {
    need(1, 1);
    double x = f(0);
    // POV-Ray's parse errors for these (with its wording), and an error for
    // any other NaN a finite argument gives (acos(2), ...).
    char num[64];
    std::snprintf(num, sizeof num, "%f", x);
    if (n == "sqrt" && x < 0.0) fail(at[0], "sqrt of negative number " + std::string(num));
    if ((n == "ln" || n == "log") && x <= 0.0) fail(at[0], n + " of negative number " + std::string(num));
    double r = u->second(x);
    if (std::isnan(r) && !std::isnan(x))
      fail(at[0], n + "(" + std::string(num) + ") is not a number (outside the function's domain)");
    out = Value::number(r);
  } else if (n == "seed") {
    need(1, 1);
    if (!(std::fabs(f(0)) < 9.2e18)) fail(at[0], "seed(): the seed must be a finite number");
    rand_streams_.push_back(uint32_t(int64_t(f(0))));
    out = Value::number(double(rand_streams_.size() - 1));
  } else if (n == "rand") {
    need(1, 1);
    out = Value::number(next_rand(int_of(f(0), at[0]), t.loc));
  } else if (n == "atan2" || n == "div" || n == "mod" || n == "pow") {
    need(2, 2);
    double x = f(0), y = f(1);
    if ((n == "div" || n == "mod") && y == 0.0) fail(t.loc, n + "(): division by zero");
    out = Value::number(n == "atan2" ? std::atan2(x, y)
                        : n == "div" ? std::trunc(x / y)
                        : n == "mod" ? std::fmod(x, y)
                                     : std::pow(x, y));
  } else if (n == "bitwise_and" || n == "bitwise_or" || n == "bitwise_xor") {
    need(2, 1000);
    long r = long(f(0));
    for (size_t i = 1; i < a.size(); ++i) {
      long b = long(f(i));
      r = n == "bitwise_and" ? (r & b) : n == "bitwise_or" ? (r | b) : (r ^ b);
    }
    out = Value::number(double(r));
  } else if (n == "min" || n == "max") {
    need(1, 1000);
    double r = f(0);
    for (size_t i = 1; i < a.size(); ++i) r = n == "min" ? std::min(r, f(i)) : std::max(r, f(i));
    out = Value::number(r);
  } else if (n == "select") {
    need(3, 4);
    double c = f(0);
    out = a.size() == 3 ? (c < 0 ? a[1] : a[2]) : (c < 0 ? a[1] : c == 0 ? a[2] : a[3]);
  } else if (n == "vdot") {
    need(2, 2);
    out = Value::number(glm::dot(vec(0), vec(1)));
  } else if (n == "vlength") {
    need(1, 1);
    out = Value::number(glm::length(vec(0)));
  } else if (n == "vcross") {
    need(2, 2);
    out = Value::vector(glm::cross(vec(0), vec(1)));
  } else if (n == "vnormalize") {
    need(1, 1);
    Vec3 v = vec(0);
    double l = glm::length(v);
    if (l == 0.0) fail(t.loc, "vnormalize() of a zero vector");
    out = Value::vector(v / l);
  } else if (n == "vrotate") {
    need(2, 2);
    out = Value::vector(Transform::rotate(vec(1)).vector(vec(0)));
  } else if (n == "vaxis_rotate") {
    need(3, 3);
    Vec3 axis = vec(1);
    if (glm::length(axis) == 0.0) fail(t.loc, "vaxis_rotate() about a zero axis");
    out = Value::vector(Transform::rotate_axis(axis, f(2)).vector(vec(0)));
  } else if (n == "strcmp") {
    need(2, 2);
    int c = s(0).compare(s(1));
    out = Value::number(c < 0 ? -1.0 : c > 0 ? 1.0 : 0.0);
  } else if (n == "strlen") {
    need(1, 1);
    out = Value::number(double(s(0).size()));
  } else if (n == "asc") {
    need(1, 1);
    out = Value::number(s(0).empty() ? 0.0 : double(static_cast<unsigned char>(s(0)[0])));
  } else if (n == "val") {
    need(1, 1);
    out = Value::number(std::strtod(s(0).c_str(), nullptr));
  } else if (n == "file_exists") {
    need(1, 1);
    out = Value::number(readable_file(s(0)) ? 1.0 : 0.0);
  } else if (n == "chr") {
    need(1, 1);
    int c = int_of(f(0), at[0]);
    if (c < 1 || c > 255) fail(at[0], "chr(): code out of range");
    out = Value::string(std::string(1, char(c)));
  } else if (n == "concat") {
    need(1, 1000);
    // A cap, so that a string doubled in a loop or a recursive macro stops
    // with a message instead of taking all memory.
    constexpr size_t kMaxString = size_t(16) << 20;
    std::string r;
    for (size_t i = 0; i < a.size(); ++i) {
      if (r.size() + s(i).size() > kMaxString)
        fail(t.loc, "concat(): the string would be longer than 16 MiB");
      r += s(i);
    }
    out = Value::string(r);
  } else if (n == "strlwr" || n == "strupr") {
    need(1, 1);
    std::string r = s(0);
    for (char& c : r) c = char(n == "strlwr" ? std::tolower(static_cast<unsigned char>(c)) : std::toupper(static_cast<unsigned char>(c)));
    out = Value::string(r);
  } else if (n == "substr") {
    need(3, 3);
    const std::string& str = s(0);
    int p = int_of(f(1), at[1]), l = int_of(f(2), at[2]);
    if (p < 1 || l < 0 || size_t(p - 1 + l) > str.size()) fail(t.loc, "substr(): range outside the string");
    out = Value::string(str.substr(size_t(p - 1), size_t(l)));
  } else if (n == "str" || n == "vstr") {
    // str(F, L, P): at least |L| characters (zero-padded when L < 0), P
    // decimals (6 when P < 0). vstr(N, V, Sep, L, P) joins N terms.
    size_t li = n == "str" ? 1 : 3;
    need(li + 2, li + 2);
    int l = int_of(f(li), at[li]), p = int_of(f(li + 1), at[li + 1]);
    if (p < 0) p = 6;
    auto fmt = [&](double x) {
      char buf[512];
      if (l < 0) std::snprintf(buf, sizeof buf, "%0*.*f", std::min(-l, 200), std::min(p, 100), x);
      else std::snprintf(buf, sizeof buf, "%*.*f", std::min(l, 200), std::min(p, 100), x);
      return std::string(buf);
    };
    if (n == "str") {
      out = Value::string(fmt(f(0)));
    } else {
      int terms = int_of(f(0), at[0]);
      numeric(a[1], at[1]);
      std::string r;
      for (int i = 0; i < terms && i < 5; ++i) {
        if (i) r += s(2);
        r += fmt(i < a[1].terms ? a[1].v[size_t(i)] : 0.0);
      }
      out = Value::string(r);
    }
  }
  return true;
}

}  // namespace lucent::pov
