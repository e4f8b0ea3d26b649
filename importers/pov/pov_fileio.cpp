// SDL file input and output: #fopen Handle "name" read|write|append, #write
// (strings as they are, floats as %g, vectors as <a,b,c> with a trailing
// space, as POV-Ray writes them), #read (comma-separated floats, vectors and
// strings; the handle becomes undefined at the end of the file, so
// `#while (defined(Handle))` works) and #fclose. Files are opened relative to
// the folder of the file being parsed; writes stay inside the scene's own
// folder (or the current one), so a scene cannot write elsewhere; reads
// only from the folders #include may read (Parser::may_read). With
// PovOptions::sandbox_dir both stay inside that folder.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/base/error.h"
#include "importers/pov/pov_parser.h"

namespace lucent::pov {

namespace fs = std::filesystem;

struct PovFile {
  bool writing = false;
  std::ofstream out;
  std::shared_ptr<const TokenList> tokens;  // reading: the file lexed as SDL
  size_t pos = 0;
};

namespace {

std::string format_g(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

bool inside_folder(const fs::path& p, const fs::path& folder) {
  std::error_code ec;
  fs::path rel = fs::weakly_canonical(p, ec).lexically_relative(fs::weakly_canonical(folder, ec));
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

bool Parser::is_open_file(const std::string& handle) const { return files_.count(handle) > 0; }

void Parser::directive_fileio(const Token& t) {
  const std::string& d = t.text;
  if (d == "fopen") {
    Token h = raw_next();
    if (h.kind != TokenKind::Ident) fail(h.loc, "expected a file handle name after #fopen");
    Token at = peek();
    Value name = parse_expression();
    if (name.kind != Value::Kind::String) fail(at.loc, "#fopen needs a file name string");
    Token mode = next();
    if (!mode.ident("read") && !mode.ident("write") && !mode.ident("append"))
      fail(mode.loc, "expected read, write or append after the #fopen file name");
    fs::path here = sources_.empty() ? fs::path() : fs::path(sources_.back().file).parent_path();
    fs::path scene_dir = sources_.empty() ? fs::path() : fs::path(sources_.front().file).parent_path();
    fs::path path = fs::path(name.str).is_absolute() ? fs::path(name.str) : here / name.str;
    auto f = std::make_shared<PovFile>();
    if (mode.ident("read")) {
      // Reads obey #include's rule (POV-Ray's "restricted" file I/O): a regular file inside the
      // scene's, the current file's or an include folder; never a device or a FIFO, which
      // would block or never end.
      std::error_code ec;
      if (!fs::is_regular_file(path, ec))
        fail(at.loc, "cannot open '" + name.str + "' for reading: " +
                         (fs::exists(path, ec) ? "not a regular file" : "no such file"));
      if (!may_read(path.string()))
        fail(at.loc, "refusing to read '" + name.str + "': it lies outside the include paths");
      std::ifstream in(path, std::ios::binary);
      if (!in) fail(at.loc, "cannot open '" + name.str + "' for reading");
      note_read_file(path.string());
      std::stringstream ss;
      ss << in.rdbuf();
      f->tokens = lex_pov(ss.str(), path.string());
    } else {
      fs::path cwd = fs::current_path();
      bool allowed = opts_.sandbox_dir.empty()
                         ? inside_folder(path, scene_dir.empty() ? fs::path(".") : scene_dir) ||
                               inside_folder(path, cwd)
                         : inside_folder(path, opts_.sandbox_dir);
      if (!allowed)
        fail(at.loc, "refusing to write '" + name.str + "': it lies outside the scene's folder");
      if (was_read(path.string()))
        fail(at.loc, "refusing to write '" + name.str + "': the scene has read it (a scene file, "
                     "include or data file is never overwritten)");
      f->writing = true;
      f->out.open(path, mode.ident("append") ? std::ios::app : std::ios::trunc);
      if (!f->out) fail(at.loc, "cannot open '" + name.str + "' for writing");
    }
    files_[h.text] = f;
    return;
  }
  if (d == "fclose") {
    Token h = raw_next();
    if (h.kind != TokenKind::Ident) fail(h.loc, "expected a file handle after #fclose");
    files_.erase(h.text);  // closing a file that reached its end is fine
    return;
  }
  expect_sym("(", ("after #" + d).c_str());
  Token h = next();
  if (h.kind != TokenKind::Ident) fail(h.loc, "expected a file handle in #" + d);
  auto it = files_.find(h.text);
  if (it == files_.end()) fail(h.loc, "'" + h.text + "' is not an open file");
  // Held for the whole directive: its arguments are read through next(), which
  // runs directives, and a nested #read at the end of the file or an #fclose
  // removes the handle from files_ (a use after free before; found by fuzz_sdl,
  // tests/fuzz/regressions/fuzz_sdl/nested-read-closes-the-file).
  std::shared_ptr<PovFile> held = it->second;
  PovFile& f = *held;
  auto still_open = [&] {
    auto now = files_.find(h.text);
    return now != files_.end() && now->second == held;
  };
  if (d == "write") {
    if (!f.writing) fail(h.loc, "'" + h.text + "' was opened for reading");
    for (;;) {
      Token n = peek();
      if (n.sym(")")) {
        next();
        break;
      }
      if (n.sym(",")) {
        next();
        continue;
      }
      if (n.kind == TokenKind::End) fail(t.loc, "#write( is not closed");
      Value v = parse_expression();
      if (v.kind == Value::Kind::String) {
        f.out << v.str;
      } else if (v.numeric() && v.terms == 1) {
        f.out << format_g(v.v[0]);
      } else if (v.numeric()) {
        f.out << "<";
        for (int i = 0; i < v.terms; ++i) f.out << (i ? "," : "") << format_g(v.v[size_t(i)]);
        f.out << "> ";
      } else {
        fail(n.loc, std::string("#write takes strings, floats and vectors, not a ") + kind_name(v.kind));
      }
    }
    return;
  }
  // #read(Handle, Var, ...)
  if (f.writing) fail(h.loc, "'" + h.text + "' was opened for writing");
  const TokenList& toks = *f.tokens;
  auto at_end = [&] { return f.pos + 1 >= toks.size(); };
  auto skip_commas = [&] {
    while (!at_end() && toks[f.pos].sym(",")) ++f.pos;
  };
  auto read_number = [&](const Token& var) {
    double sign = 1.0;
    while (!at_end() && (toks[f.pos].sym("-") || toks[f.pos].sym("+"))) {
      if (toks[f.pos].sym("-")) sign = -sign;
      ++f.pos;
    }
    if (at_end() || toks[f.pos].kind != TokenKind::Number)
      fail(var.loc, "#read: expected a number in " + toks[std::min(f.pos, toks.size() - 1)].loc.str());
    return sign * toks[f.pos++].number;
  };
  for (;;) {
    Token n = next();
    if (n.sym(")")) break;
    if (n.sym(",")) continue;
    if (n.kind != TokenKind::Ident) fail(n.loc, "expected an identifier to #read into");
    skip_commas();
    if (at_end()) {
      if (still_open()) files_.erase(h.text);  // the end of the file: the handle is undefined now
      skip_braced_paren();
      return;
    }
    const Token& first = toks[f.pos];
    Value v;
    if (first.kind == TokenKind::String) {
      v = Value::string(first.text);
      ++f.pos;
    } else if (first.sym("<")) {
      ++f.pos;
      v.kind = Value::Kind::Vector;
      v.terms = 0;
      for (;;) {
        if (v.terms == 5) fail(n.loc, "#read: a vector has at most 5 terms");
        v.v[size_t(v.terms++)] = read_number(n);
        skip_commas();
        if (!at_end() && toks[f.pos].sym(">")) {
          ++f.pos;
          break;
        }
        if (at_end()) fail(n.loc, "#read: unterminated vector in " + h.text);
      }
      if (v.terms < 2) fail(n.loc, "#read: a vector needs at least 2 terms");
    } else {
      v = Value::number(read_number(n));
    }
    declare(n.text, v, false, n.loc);
    skip_commas();
  }
  if (still_open() && at_end()) files_.erase(h.text);
}

void Parser::skip_braced_paren() {
  for (int depth = 1; depth > 0;) {
    Token a = next();
    if (a.kind == TokenKind::End) fail(a.loc, "missing ')' before the end of the input");
    if (a.sym("(")) ++depth;
    if (a.sym(")")) --depth;
  }
}

}  // namespace lucent::pov
