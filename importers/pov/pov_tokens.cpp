// The SDL token stream: a stack of sources (files and macro bodies), the
// skipping of inactive #if branches, #include resolution, macro calls, the
// symbol scopes, and warnings.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/base/error.h"
#include "core/base/input_files.h"
#include "core/base/memory_budget.h"
#include "importers/pov/pov_parser.h"

namespace lucent::pov {

namespace fs = std::filesystem;

NestingGuard::NestingGuard(Parser& p, const SourceLoc& loc) : p_(p) {
  if (++p_.nesting_ > kMaxNesting) {
    --p_.nesting_;
    p_.fail(loc, "nesting too deep (more than " + std::to_string(kMaxNesting) + " levels)");
  }
}

const char* kind_name(Value::Kind k) {
  switch (k) {
    case Value::Kind::Float: return "float";
    case Value::Kind::Vector: return "vector";
    case Value::Kind::Color: return "colour";
    case Value::Kind::String: return "string";
    case Value::Kind::Object: return "object";
    case Value::Kind::Texture: return "texture";
    case Value::Kind::Pigment: return "pigment";
    case Value::Kind::Finish: return "finish";
    case Value::Kind::Interior: return "interior";
    case Value::Kind::Camera: return "camera";
    case Value::Kind::Light: return "light_source";
    case Value::Kind::Array: return "array";
    case Value::Kind::Macro: return "macro";
    case Value::Kind::Transform: return "transform";
    case Value::Kind::Function: return "function";
    case Value::Kind::ColorMap: return "color_map";
    case Value::Kind::Normal: return "normal";
    case Value::Kind::SkySphere: return "sky_sphere";
    case Value::Kind::Fog: return "fog";
    case Value::Kind::Spline: return "spline";
  }
  return "value";
}

Parser::Parser(const PovOptions& opts) : opts_(opts) {
  scopes_.emplace_back();
  scope_refs_.emplace_back();
  scene_.globals.assumed_gamma = 1.0;
}

void Parser::fail(const SourceLoc& loc, const std::string& msg) const {
  throw Error(loc, msg);
}

void Parser::warn(const SourceLoc& loc, const std::string& msg) {
  if (opts_.warning_sink) {
    opts_.warning_sink({loc, msg});
  } else {
    std::fprintf(stderr, "%s: warning: %s\n", loc.str().c_str(), msg.c_str());
  }
}

void Parser::unsupported(const SourceLoc& loc, const std::string& feature) {
  if (opts_.strict) fail(loc, feature + " is not supported yet");
  if (warned_.insert(feature).second) warn(loc, feature + " is not supported yet; ignored");
}

// ---- sources -------------------------------------------------------------

void Parser::push_text(const std::string& text, const std::string& name, const SourceLoc& from) {
  if (sources_.size() >= size_t(opts_.max_include_depth) + size_t(macro_depth_))
    fail(from.known() ? from : last_.loc,
         "include files nested too deep (more than " + std::to_string(opts_.max_include_depth) +
             "; PovOptions::max_include_depth)");
  Source s;
  s.file = name;
  s.from = from;
  s.what = "file " + name + " included from";
  try {
    s.tokens = lex_pov(text, name);
  } catch (const Error& e) {
    if (sources_.empty()) throw;
    chain_added_ = true;
    throw with_chain(e, call_chain(&s));
  }
  s.end = s.tokens->size() - 1;  // before the End token
  s.file = name;
  s.pops_scope = !sources_.empty();
  if (s.pops_scope) {
    scopes_.emplace_back();
    scope_refs_.emplace_back();
  }
  sources_.push_back(std::move(s));
}

void Parser::push_file(const std::string& path, const SourceLoc& from) {
  note_read_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(from, "cannot open '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  push_text(ss.str(), path, from);
}

void Parser::note_read_file(const std::string& path) {
  record_input_file(path);
  read_files_.push_back(path);
}

bool Parser::was_read(const std::string& path) const {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const std::string& f : read_files_)
    if (fs::equivalent(path, f, ec)) return true;
  return false;
}

void Parser::account(uint64_t bytes, const SourceLoc& loc) {
  charge_memory(bytes, "scene data", loc);  // the memory budget (--max-memory)
  scene_bytes_ += bytes;
  if (scene_bytes_ > opts_.max_scene_bytes)
    fail(loc, "the scene needs more than " + std::to_string(opts_.max_scene_bytes >> 20) +
                  " MiB (PovOptions::max_scene_bytes)");
}

Error Parser::with_chain(const Error& e, const std::string& chain) {
  std::string message = e.what();
  std::string prefix = e.loc().known() ? e.loc().str() + ": " : std::string();
  if (!prefix.empty() && message.compare(0, prefix.size(), prefix) == 0) message = message.substr(prefix.size());
  return e.loc().known() ? Error(e.loc(), message + chain) : Error(message + chain);
}

std::string Parser::call_chain(const Source* extra) const {
  std::string out;
  auto add = [&out](const Source& s) {
    if (!s.what.empty()) out += "\n  in " + s.what + " " + s.from.str();
  };
  if (extra) add(*extra);
  for (size_t i = sources_.size(); i-- > 1;) add(sources_[i]);
  return out;
}

int Parser::int_of(double v, const SourceLoc& loc) const {
  if (!(v > -2147483648.0 && v < 2147483648.0)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    fail(loc, std::string("expected an integer, not ") + buf);
  }
  return int(v);
}

int Parser::parse_int() {
  SourceLoc loc = peek().loc;
  return int_of(parse_float(), loc);
}

std::vector<fs::path> Parser::read_roots() const {
  std::vector<fs::path> roots;
  std::string here = sources_.empty() ? std::string() : sources_.front().file;
  roots.push_back(fs::path(here).parent_path());
  if (!sources_.empty()) {
    fs::path cur = fs::path(sources_.back().file).parent_path();
    if (cur != roots.front()) roots.push_back(cur);
  }
  for (const std::string& p : opts_.include_paths) roots.emplace_back(p);
  if (!opts_.system_include_path.empty()) roots.emplace_back(opts_.system_include_path);
  std::error_code ec;
  std::vector<fs::path> canon_roots;
  for (fs::path r : roots) {
    if (r.empty()) r = ".";
    canon_roots.push_back(fs::weakly_canonical(fs::absolute(r, ec), ec));
  }
  return canon_roots;
}

namespace {

bool lies_inside(const fs::path& canonical, const fs::path& root) {
  auto rel = canonical.lexically_relative(root);
  return !rel.empty() && *rel.begin() != ".." && !rel.is_absolute();
}

}  // namespace

bool Parser::may_read(const std::string& path) const {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) return false;
  if (!opts_.sandbox_dir.empty() &&
      !lies_inside(p, fs::weakly_canonical(fs::absolute(opts_.sandbox_dir, ec), ec)))
    return false;
  for (const fs::path& r : read_roots())
    if (lies_inside(p, r)) return true;
  return false;
}

bool Parser::readable_file(const std::string& name) const {
  std::error_code ec;
  for (const fs::path& r : read_roots()) {
    fs::path cand = fs::weakly_canonical(r / name, ec);
    if (fs::is_regular_file(cand, ec) && may_read(cand.string())) return true;
  }
  return false;
}

std::string Parser::resolve_include(const std::string& name, const SourceLoc& loc) const {
  std::error_code ec;
  for (const fs::path& r : read_roots()) {
    fs::path cand = fs::weakly_canonical(r / name, ec);
    if (fs::is_regular_file(cand, ec)) {
      if (!may_read(cand.string()))
        fail(loc, "refusing to include '" + name + "': it lies outside the include paths");
      return cand.string();
    }
  }
  fail(loc, "cannot find include file '" + name + "'");
}

void Parser::pop_source() {
  size_t idx = sources_.size() - 1;
  if (!controls_.empty() && controls_.back().source == idx)
    fail(controls_.back().loc, "this block has no #end before the end of its file or macro");
  if (sources_.back().pops_scope) {
    scopes_.pop_back();
    scope_refs_.pop_back();
  }
  if (sources_.back().macro) --macro_depth_;
  sources_.pop_back();
}

Token Parser::raw_next() {
  if (!pushback_.empty()) {
    Token t = pushback_.back();
    pushback_.pop_back();
    return t;
  }
  while (!sources_.empty()) {
    Source& s = sources_.back();
    if (s.pos < s.end) {
      if (++tokens_read_ > opts_.max_tokens)
        fail((*s.tokens)[s.pos].loc, "more than " + std::to_string(opts_.max_tokens) +
                                         " tokens read (a runaway loop? PovOptions::max_tokens)");
      last_ = (*s.tokens)[s.pos++];
      return last_;
    }
    if (sources_.size() == 1) {
      if (!controls_.empty()) fail(controls_.back().loc, "this block has no #end before the end of the file");
      Token end = (*s.tokens)[s.end];
      return end;
    }
    pop_source();
  }
  Token end;
  end.loc = last_.loc;
  return end;
}

Token Parser::next() {
  for (;;) {
    Token t = raw_next();
    if (t.kind == TokenKind::Directive) {
      directive(t);
      continue;
    }
    if (t.kind == TokenKind::Ident) {
      const Value* v = lookup(t.text);
      if (v && v->kind == Value::Kind::Macro) {
        auto m = v->macro;
        call_macro(*m, t.loc);
        continue;
      }
    }
    return t;
  }
}

const Token& Parser::peek_raw() {
  if (!pushback_.empty()) return pushback_.back();
  // Looks through finished sources without leaving them: a macro's scope
  // must live until the statement that ends its body is complete, and an
  // #include at the end of an included file must not pop that file first.
  for (size_t i = sources_.size(); i-- > 0;) {
    const Source& s = sources_[i];
    if (s.pos < s.end) return (*s.tokens)[s.pos];
  }
  end_token_ = Token();
  end_token_.loc = last_.loc;
  return end_token_;
}

Token Parser::peek() {
  Token t = next();
  unget(t);
  return t;
}

bool Parser::accept_sym(const char* s) {
  Token t = next();
  if (t.sym(s)) return true;
  unget(t);
  return false;
}

bool Parser::accept_ident(const char* s) {
  Token t = next();
  if (t.ident(s)) return true;
  unget(t);
  return false;
}

Token Parser::expect_sym(const char* s, const char* what) {
  Token t = next();
  if (!t.sym(s)) {
    std::string found = t.kind == TokenKind::End ? "the end of the input" : "'" + t.text + "'";
    fail(t.loc, std::string("expected '") + s + "'" + (what ? std::string(" ") + what : "") +
                    ", found " + found);
  }
  return t;
}

void Parser::skip_braced() {
  int depth = 1;
  while (depth > 0) {
    Token t = next();
    if (t.kind == TokenKind::End) fail(t.loc, "missing '}' before the end of the input");
    if (t.sym("{")) ++depth;
    if (t.sym("}")) --depth;
  }
}

void Parser::skip_until(const char* close) {
  int depth = 0;
  for (;;) {
    Token t = next();
    if (t.kind == TokenKind::End) fail(t.loc, std::string("missing '") + close + "' before the end of the input");
    if (depth == 0 && t.sym(close)) return;
    if (t.sym("{")) ++depth;
    if (t.sym("}")) --depth;
  }
}

void Parser::skip_block_after(const Token& keyword) {
  Token t = next();
  if (!t.sym("{")) fail(t.loc, "expected '{' after " + keyword.text);
  skip_braced();
}

// Skips raw tokens of an inactive branch up to the directive that ends it at
// this nesting level: #end always, #else/#elseif when stop_at_else, #case,
// #range, #else when stop_at_case. Returns that directive, consumed.
Token Parser::skip_inactive(const SourceLoc& from, bool stop_at_else, bool stop_at_case) {
  int depth = 0;
  std::vector<Token> ahead;
  ahead.swap(pushback_);
  Source& s = sources_.back();
  while (!ahead.empty() || s.pos < s.end) {
    Token t;
    if (!ahead.empty()) {
      t = ahead.back();
      ahead.pop_back();
    } else {
      t = (*s.tokens)[s.pos++];
    }
    if (t.kind != TokenKind::Directive) continue;
    const std::string& d = t.text;
    if (d == "if" || d == "ifdef" || d == "ifndef" || d == "while" || d == "for" || d == "switch" ||
        d == "macro") {
      ++depth;
    } else if (d == "end") {
      if (depth == 0) return t;
      --depth;
    } else if (depth == 0 && stop_at_else && (d == "else" || d == "elseif")) {
      return t;
    } else if (depth == 0 && stop_at_case && (d == "case" || d == "range" || d == "else")) {
      return t;
    }
  }
  fail(from, "this block has no #end");
}

void Parser::call_macro(const MacroDef& m, const SourceLoc& loc) {
  if (macro_depth_ >= opts_.max_macro_depth)
    fail(loc, "macro calls nested too deep (more than " + std::to_string(opts_.max_macro_depth) +
                  "; runaway recursion? PovOptions::max_macro_depth)");
  Token open = next();
  if (!open.sym("(")) fail(open.loc, "expected '(' after macro name " + m.name);
  std::map<std::string, Value> locals;
  std::map<std::string, std::string> refs;
  auto is_optional = [&](size_t k) { return k < m.optional.size() && m.optional[k]; };
  size_t i = 0;
  if (!accept_sym(")")) {
    for (;;) {
      Token at = peek();
      if (i >= m.params.size())
        fail(at.loc, "too many arguments for macro " + m.name + " (takes " + std::to_string(m.params.size()) + ")");
      if (at.sym(",") || at.sym(")")) {
        // Left out: allowed for an `optional` parameter, which stays undefined.
        if (!is_optional(i))
          fail(at.loc, "macro " + m.name + ": argument " + std::to_string(i + 1) + " (" + m.params[i] +
                           ") is missing and not optional");
      } else {
        Value v = parse_rvalue();
        // A bare identifier is passed by reference: #declare of the parameter
        // inside the macro changes the caller's identifier (POV-Ray semantics).
        bool bare = at.kind == TokenKind::Ident && lookup(at.text) && last_.loc.line == at.loc.line &&
                    last_.loc.column == at.loc.column && last_.loc.file == at.loc.file;
        if (bare) refs[m.params[i]] = at.text;
        locals[m.params[i]] = v;
      }
      ++i;
      if (accept_sym(",")) continue;
      expect_sym(")", "after the macro arguments");
      break;
    }
  }
  for (size_t k = i; k < m.params.size(); ++k)
    if (!is_optional(k))
      fail(loc, "macro " + m.name + " takes " + std::to_string(m.params.size()) + " arguments, given " +
                    std::to_string(i) + " (" + m.params[k] + " is not optional)");
  // Tokens already read ahead belong after the macro's expansion.
  rewind_pushback();
  Source s;
  s.tokens = m.tokens;
  s.pos = m.body_begin;
  s.end = m.body_end;
  s.macro = true;
  s.pops_scope = true;
  s.file = m.loc.file;
  s.what = "macro " + m.name + " called from";
  s.from = loc;
  scopes_.push_back(std::move(locals));
  scope_refs_.push_back(std::move(refs));
  sources_.push_back(std::move(s));
  ++macro_depth_;
}

// ---- symbols ---------------------------------------------------------------

const Value* Parser::lookup(const std::string& name) const {
  for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
    auto f = it->find(name);
    if (f != it->end()) return &f->second;
  }
  return nullptr;
}

bool Value::numeric_or_numeric_array() const {
  if (kind != Kind::Array) return numeric();
  for (const auto& item : array->items)
    if (item) return item->numeric();
  return false;
}

std::optional<Value> Parser::take_declared(Value::Kind kind) {
  Token first = peek();
  if (first.kind != TokenKind::Ident) return std::nullopt;
  const Value* v = lookup(first.text);
  if (v && v->kind == Value::Kind::Array) {
    // An array element (`material { MArr[I] }`). POV-Ray arrays hold one
    // kind, so the kind of any element that is set decides, before any token
    // is consumed; another kind is left for the caller's expression parser.
    const Value* sample = nullptr;
    for (const auto& item : v->array->items)
      if (item && item->kind != Value::Kind::Array) {
        sample = item.get();
        break;
      }
    if (!sample || sample->kind != kind) return std::nullopt;
    Token name = next();
    if (!peek_raw().sym("[")) {
      unget(name);
      return std::nullopt;
    }
    Value element = parse_identifier_value(name);
    if (element.kind != kind)
      fail(name.loc, "array element of " + name.text + " is a " + kind_name(element.kind) +
                         ", expected a " + kind_name(kind));
    return element;
  }
  if (!v || v->kind != kind) return std::nullopt;
  Value copy = *v;
  next();
  return copy;
}

void Parser::declare(const std::string& name, const Value& v, bool local, const SourceLoc& loc) {
  if (is_keyword(name)) fail(loc, "'" + name + "' is a reserved word and cannot be declared");
  if (local) {
    scopes_.back()[name] = v;
    return;
  }
  for (size_t i = scopes_.size(); i-- > 0;) {
    auto f = scopes_[i].find(name);
    if (f == scopes_[i].end()) continue;
    f->second = v;
    // A by-reference parameter: the caller's identifier changes too.
    std::string target = name;
    for (size_t j = i; j > 0;) {
      auto r = scope_refs_[j].find(target);
      if (r == scope_refs_[j].end()) break;
      target = r->second;
      bool found = false;
      while (j-- > 0) {
        auto g = scopes_[j].find(target);
        if (g != scopes_[j].end()) {
          g->second = v;
          found = true;
          break;
        }
      }
      if (!found) break;
    }
    return;
  }
  scopes_.front()[name] = v;
}

void Parser::undeclare(const std::string& name) {
  for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it)
    if (it->erase(name)) return;
}

}  // namespace lucent::pov
