// The SDL directives, executed inside the token stream: #declare/#local/
// #undef, #if/#ifdef/#ifndef/#else/#elseif/#end, #while, #for, #switch/#case/
// #range/#break, #macro, #include, #version, #default and #debug/#warning/
// #error (file I/O directives are in pov_fileio.cpp).
#include <cmath>
#include <cstdio>

#include "core/base/error.h"
#include "importers/pov/pov_parser.h"

namespace lucent::pov {

namespace {

bool truthy(double x) {
  return std::fabs(x) > 1e-10;
}

}  // namespace

void Parser::rewind_pushback() {
  if (pushback_.empty() || sources_.empty()) return;
  Source& s = sources_.back();
  size_t lowest = s.pos;
  for (const Token& t : pushback_) {
    if (t.kind == TokenKind::End) continue;  // the end of the input: nothing to give back
    if (t.index >= s.pos || t.loc.file != (*s.tokens)[t.index].loc.file)
      fail(t.loc, "internal: cannot rewind the token stream here");
    lowest = std::min(lowest, t.index);
  }
  s.pos = lowest;
  pushback_.clear();
}

void Parser::directive(const Token& t) {
  const std::string& d = t.text;
  if (d == "declare" || d == "local") return directive_declare(t, d == "local");
  if (d == "undef") {
    Token name = raw_next();
    if (name.kind != TokenKind::Ident) fail(name.loc, "expected an identifier after #undef");
    undeclare(name.text);
    return;
  }
  if (d == "if") return directive_if(t, false, false);
  if (d == "ifdef") return directive_if(t, true, false);
  if (d == "ifndef") return directive_if(t, true, true);
  if (d == "else" || d == "elseif") return directive_else(t);
  if (d == "end") return directive_end(t);
  if (d == "while") return directive_while(t);
  if (d == "for") return directive_for(t);
  if (d == "switch") return directive_switch(t);
  if (d == "case" || d == "range") {
    // Reached while a case runs: POV-Ray falls through into this one.
    if (controls_.empty() || controls_.back().kind != Control::Kind::Switch)
      fail(t.loc, "#" + d + " outside a #switch");
    if (d == "case") {
      parse_float();
    } else {
      expect_sym("(", "after #range");
      parse_float();
      expect_sym(",", "in #range");
      parse_float();
      expect_sym(")", "after #range");
    }
    return;
  }
  if (d == "break") return directive_break(t);
  if (d == "macro") return directive_macro(t);
  if (d == "include") {
    Value name = parse_expression();
    if (name.kind != Value::Kind::String) fail(t.loc, "#include needs a file name string");
    rewind_pushback();
    push_file(resolve_include(name.str, t.loc), t.loc);
    return;
  }
  if (d == "version") {
    version_ = parse_float();
    if (peek_raw().sym(";")) next();
    return;
  }
  if (d == "default") return directive_default(t);
  if (d == "debug" || d == "warning" || d == "error" || d == "render" || d == "statistics") {
    std::string text = message_text();
    if (d == "error") fail(t.loc, "#error: " + text);
    if (d == "warning") {
      warn(t.loc, text);
    } else if (opts_.warning_sink) {
      opts_.warning_sink({t.loc, text});
    } else {
      std::fputs(text.c_str(), stderr);
    }
    return;
  }
  if (d == "fopen" || d == "fclose" || d == "read" || d == "write") return directive_fileio(t);
  fail(t.loc, "unknown directive #" + d);
}

std::string Parser::message_text() {
  Token at = peek();
  Value v = parse_expression();
  if (v.kind != Value::Kind::String) fail(at.loc, "expected a string");
  return v.str;
}

void Parser::directive_declare(const Token& t, bool local) {
  Token name = raw_next();
  if (name.ident("deprecated")) {  // #declare deprecated [once] ["message"] Name = ...
    name = raw_next();
    if (name.ident("once")) name = raw_next();
    if (name.kind == TokenKind::String) name = raw_next();
  }
  if (name.kind != TokenKind::Ident) fail(name.loc, "expected an identifier after #" + t.text);
  std::vector<int> index;
  Token eq = next();
  while (eq.sym("[")) {
    index.push_back(parse_int());
    expect_sym("]");
    eq = next();
  }
  if (!eq.sym("=")) fail(eq.loc, "expected '=' after #" + t.text + " " + name.text);
  // #local belongs to the scope the directive is in, not to that of a macro
  // called for the value (`#local V = Macro(...)` leaves the macro's scope
  // open until the statement ends).
  size_t scope = scopes_.size() - 1;
  Value v = parse_rvalue();
  // Store first, then take an optional ';' that is really next: looking past
  // the value may end a macro body (and its scope) or reach a directive.
  if (index.empty()) {
    if (local && scopes_.size() - 1 > scope) {
      if (is_keyword(name.text)) fail(name.loc, "'" + name.text + "' is a reserved word and cannot be declared");
      scopes_[scope][name.text] = v;
    } else {
      declare(name.text, v, local, name.loc);
    }
    if (peek_raw().sym(";")) next();
    return;
  }
  const Value* a = lookup(name.text);
  if (!a || a->kind != Value::Kind::Array) fail(name.loc, "'" + name.text + "' is not an array");
  PovArray& arr = *a->array;
  if (index.size() != arr.dims.size()) fail(name.loc, "wrong number of array subscripts");
  size_t flat = 0;
  for (size_t i = 0; i < index.size(); ++i) {
    if (index[i] < 0 || index[i] >= arr.dims[i]) fail(name.loc, "array subscript out of range");
    flat = flat * size_t(arr.dims[i]) + size_t(index[i]);
  }
  arr.items[flat] = std::make_shared<Value>(v);
  if (peek_raw().sym(";")) next();
}

bool Parser::defined_test() {
  expect_sym("(", "after #ifdef");
  Token name = raw_next();
  if (name.kind != TokenKind::Ident) fail(name.loc, "expected an identifier");
  const Value* v = lookup(name.text);
  bool defined = v != nullptr || is_open_file(name.text);
  std::vector<int> index;
  while (accept_sym("[")) {
    index.push_back(parse_int());
    expect_sym("]");
  }
  if (!index.empty()) {
    if (!v || v->kind != Value::Kind::Array) fail(name.loc, "'" + name.text + "' is not an array");
    size_t flat = 0;
    for (size_t i = 0; i < index.size() && i < v->array->dims.size(); ++i) {
      if (index[i] < 0 || index[i] >= v->array->dims[i]) fail(name.loc, "array subscript out of range");
      flat = flat * size_t(v->array->dims[i]) + size_t(index[i]);
    }
    defined = v->array->items[flat] != nullptr;
  }
  expect_sym(")");
  return defined;
}

void Parser::directive_if(const Token& t, bool defined_kind, bool negate) {
  bool c = defined_kind ? defined_test() : truthy(parse_float_any());
  if (negate) c = !c;
  for (;;) {
    if (c) {
      controls_.push_back({Control::Kind::If, sources_.size() - 1, 0, {}, 0, 0, 0, 0, t.loc});
      return;
    }
    Token stop = skip_inactive(t.loc, true, false);
    if (stop.text == "end") return;
    c = stop.text == "else" ? true : truthy(parse_float_any());
  }
}

void Parser::directive_else(const Token& t) {
  if (controls_.empty()) fail(t.loc, "#" + t.text + " without #if");
  Control& c = controls_.back();
  if (c.kind == Control::Kind::Switch) return;  // falls through into the default
  if (c.kind != Control::Kind::If) fail(t.loc, "#" + t.text + " without #if");
  skip_inactive(c.loc, false, false);
  controls_.pop_back();
}

void Parser::directive_end(const Token& t) {
  if (controls_.empty() || controls_.back().source != sources_.size() - 1)
    fail(t.loc, "#end without a matching #if, #while, #for, #switch or #macro");
  Control c = controls_.back();
  auto count = [&](const TokenList* list) {
    long& n = loop_counts_[{list, c.loop_pos}];
    if (++n > opts_.max_loop_iterations)
      fail(c.loc, "loop ran more than " + std::to_string(opts_.max_loop_iterations) +
                      " times (PovOptions::max_loop_iterations)");
  };
  Source& s = sources_.back();
  switch (c.kind) {
    case Control::Kind::If:
    case Control::Kind::Switch:
      controls_.pop_back();
      return;
    case Control::Kind::While:
      controls_.pop_back();
      count(s.tokens.get());
      pushback_.clear();
      s.pos = c.loop_pos;
      return;
    case Control::Kind::For: {
      const Value* v = lookup(c.var);
      if (!v || v->kind != Value::Kind::Float) fail(c.loc, "#for variable " + c.var + " is no longer a float");
      double x = v->v[0] + c.step;
      declare(c.var, Value::number(x), false, c.loc);
      if (c.step > 0 ? x <= c.end + 1e-10 : x >= c.end - 1e-10) {
        count(s.tokens.get());
        pushback_.clear();
        s.pos = c.loop_pos;
      } else {
        loop_counts_.erase({s.tokens.get(), c.loop_pos});
        controls_.pop_back();
      }
      return;
    }
  }
}

void Parser::directive_while(const Token& t) {
  bool c = truthy(parse_float_any());
  const TokenList* list = sources_.back().tokens.get();
  if (c) {
    controls_.push_back({Control::Kind::While, sources_.size() - 1, t.index, {}, 0, 0, 0, 0, t.loc});
    return;
  }
  loop_counts_.erase({list, t.index});
  skip_inactive(t.loc, false, false);
}

void Parser::directive_for(const Token& t) {
  expect_sym("(", "after #for");
  Token name = next();
  if (name.kind != TokenKind::Ident) fail(name.loc, "expected the loop variable");
  expect_sym(",", "after the #for variable");
  double start = parse_float();
  expect_sym(",", "after the #for start");
  double end = parse_float();
  double step = 1.0;
  if (accept_sym(",")) step = parse_float();
  Token close = expect_sym(")", "after #for");
  if (step == 0.0) fail(t.loc, "#for step is zero");
  declare(name.text, Value::number(start), false, name.loc);
  if (step > 0 ? start <= end + 1e-10 : start >= end - 1e-10) {
    Control c{Control::Kind::For, sources_.size() - 1, close.index + 1, name.text, end, step, 0, 0, t.loc};
    controls_.push_back(c);
    return;
  }
  skip_inactive(t.loc, false, false);
}

void Parser::directive_switch(const Token& t) {
  double value = parse_float();
  Control sw{Control::Kind::Switch, sources_.size() - 1, 0, {}, 0, 0, value, 0, t.loc};
  controls_.push_back(sw);
  for (;;) {
    Token stop = skip_inactive(t.loc, false, true);
    if (stop.text == "end") {
      controls_.pop_back();
      return;
    }
    if (stop.text == "else") return;
    if (stop.text == "case") {
      if (std::fabs(parse_float() - value) < 1e-10) return;
    } else {
      expect_sym("(", "after #range");
      double lo = parse_float();
      expect_sym(",", "in #range");
      double hi = parse_float();
      expect_sym(")", "after #range");
      if (value >= lo && value <= hi) return;
    }
  }
}

void Parser::directive_break(const Token& t) {
  while (!controls_.empty() && controls_.back().kind == Control::Kind::If &&
         controls_.back().source == sources_.size() - 1) {
    skip_inactive(t.loc, false, false);
    controls_.pop_back();
  }
  if (controls_.empty() || controls_.back().source != sources_.size() - 1)
    fail(t.loc, "#break outside #switch, #while or #for");
  Control c = controls_.back();
  skip_inactive(t.loc, false, false);
  controls_.pop_back();
  loop_counts_.erase({sources_.back().tokens.get(), c.loop_pos});
}

void Parser::directive_macro(const Token& t) {
  auto m = std::make_shared<MacroDef>();
  Token name = raw_next();
  if (name.kind != TokenKind::Ident) fail(name.loc, "expected the macro name");
  m->name = name.text;
  m->loc = t.loc;
  Token open = raw_next();
  if (!open.sym("(")) fail(open.loc, "expected '(' after #macro " + name.text);
  Token p = raw_next();
  if (!p.sym(")")) {
    for (;;) {
      bool optional = false;
      if (p.ident("optional")) {
        optional = true;
        p = raw_next();
      }
      if (p.kind != TokenKind::Ident) fail(p.loc, "expected a parameter name");
      for (const std::string& q : m->params)
        if (q == p.text) fail(p.loc, "macro " + name.text + " has two parameters named '" + p.text + "'");
      m->params.push_back(p.text);
      m->optional.push_back(optional);
      p = raw_next();
      if (p.sym(")")) break;
      if (p.kind == TokenKind::Ident) continue;  // POV-Ray lets the comma be left out
      if (!p.sym(",")) fail(p.loc, "expected ',' or ')' in the macro parameters");
      p = raw_next();
      if (p.sym(")")) break;  // POV-Ray accepts a trailing comma
    }
  }
  rewind_pushback();
  m->tokens = sources_.back().tokens;
  m->body_begin = sources_.back().pos;
  Token end = skip_inactive(t.loc, false, false);
  m->body_end = end.index;
  Value v;
  v.kind = Value::Kind::Macro;
  v.macro = m;
  if (is_keyword(m->name)) fail(name.loc, "'" + m->name + "' is a reserved word");
  scopes_.front()[m->name] = v;
}

void Parser::directive_default(const Token& t) {
  expect_sym("{", "after #default");
  for (;;) {
    Token k = next();
    if (k.sym("}")) return;
    if (k.ident("texture")) {
      default_material_ = parse_texture(default_material_);
    } else if (k.ident("pigment")) {
      if (!default_material_.layers.empty()) fail(k.loc, "the default texture cannot be layered or patterned");
      default_material_.pigment = parse_pigment(default_material_.pigment);
    } else if (k.ident("finish")) {
      default_material_.finish = parse_finish(default_material_.finish);
    } else if (k.ident("normal")) {
      default_material_.normal = parse_normal(default_material_.normal);
    } else {
      fail(k.loc, "expected texture, pigment, finish or normal in #default, found '" + k.text + "'");
    }
  }
  (void)t;
}

}  // namespace lucent::pov
