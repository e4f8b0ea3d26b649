// The POV-Ray SDL lexer (see pov_lexer.h).
#include "importers/pov/pov_lexer.h"

#include <cctype>
#include <cstdlib>

#include "core/base/error.h"

namespace lucent::pov {

namespace {

class Lexer {
 public:
  Lexer(const std::string& text, const std::string& file) : s_(text), file_(file) {}

  std::shared_ptr<const TokenList> run() {
    auto out = std::make_shared<TokenList>();
    for (;;) {
      skip_space_and_comments();
      Token t;
      t.loc = here();
      if (i_ >= s_.size()) {
        t.kind = TokenKind::End;
        t.index = out->size();
        out->push_back(std::move(t));
        return out;
      }
      char c = s_[i_];
      if (std::isdigit(uc(c)) || (c == '.' && i_ + 1 < s_.size() && std::isdigit(uc(s_[i_ + 1])))) {
        lex_number(t);
      } else if (std::isalpha(uc(c)) || c == '_') {
        t.kind = TokenKind::Ident;
        t.text = word();
      } else if (c == '"') {
        lex_string(t);
      } else if (c == '#') {
        advance();
        while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) advance();
        // A '#' alone at the end of a line is ignored, as POV-Ray does.
        if (i_ >= s_.size() || s_[i_] == '\n' || s_[i_] == '\r') continue;
        if (!(std::isalpha(uc(s_[i_])) || s_[i_] == '_'))
          throw Error(t.loc, "expected a directive name after '#'");
        t.kind = TokenKind::Directive;
        t.text = word();
      } else {
        lex_symbol(t);
      }
      t.index = out->size();
      out->push_back(std::move(t));
    }
  }

 private:
  static unsigned char uc(char c) { return static_cast<unsigned char>(c); }

  SourceLoc here() const { return SourceLoc{file_, line_, col_}; }

  void advance() {
    if (s_[i_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++i_;
  }

  void skip_space_and_comments() {
    while (i_ < s_.size()) {
      char c = s_[i_];
      if (std::isspace(uc(c))) {
        advance();
      } else if (c == '/' && i_ + 1 < s_.size() && s_[i_ + 1] == '/') {
        while (i_ < s_.size() && s_[i_] != '\n') advance();
      } else if (c == '/' && i_ + 1 < s_.size() && s_[i_ + 1] == '*') {
        SourceLoc start = here();
        int depth = 0;
        do {
          if (i_ + 1 >= s_.size()) throw Error(start, "unterminated block comment");
          if (s_[i_] == '/' && s_[i_ + 1] == '*') {
            ++depth;
            advance();
          } else if (s_[i_] == '*' && s_[i_ + 1] == '/') {
            --depth;
            advance();
          }
          advance();
        } while (depth > 0);
      } else {
        return;
      }
    }
  }

  std::string word() {
    size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(uc(s_[i_])) || s_[i_] == '_')) advance();
    return s_.substr(start, i_ - start);
  }

  void lex_number(Token& t) {
    size_t start = i_;
    while (i_ < s_.size() && std::isdigit(uc(s_[i_]))) advance();
    if (i_ < s_.size() && s_[i_] == '.') {
      advance();
      while (i_ < s_.size() && std::isdigit(uc(s_[i_]))) advance();
    }
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      size_t j = i_ + 1;
      if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
      if (j < s_.size() && std::isdigit(uc(s_[j]))) {
        while (i_ < j) advance();
        while (i_ < s_.size() && std::isdigit(uc(s_[i_]))) advance();
      }
    }
    t.kind = TokenKind::Number;
    t.text = s_.substr(start, i_ - start);
    t.number = std::strtod(t.text.c_str(), nullptr);
  }

  void lex_string(Token& t) {
    advance();  // opening quote
    t.kind = TokenKind::String;
    for (;;) {
      if (i_ >= s_.size()) throw Error(t.loc, "unterminated string");  // POV-Ray strings may span lines
      char c = s_[i_];
      if (c == '"') {
        advance();
        return;
      }
      if (c == '\\' && i_ + 1 < s_.size()) {
        advance();
        char e = s_[i_];
        switch (e) {
          case 'n': t.text += '\n'; break;
          case 't': t.text += '\t'; break;
          case 'r': t.text += '\r'; break;
          case 'a': t.text += '\a'; break;
          case 'b': t.text += '\b'; break;
          case 'f': t.text += '\f'; break;
          case 'v': t.text += '\v'; break;
          case '\\': t.text += '\\'; break;
          case '"': t.text += '"'; break;
          case '\'': t.text += '\''; break;
          default: t.text += '\\'; t.text += e; break;
        }
        advance();
        continue;
      }
      t.text += c;
      advance();
    }
  }

  void lex_symbol(Token& t) {
    static const char* kTwo[] = {"<=", ">=", "!="};
    t.kind = TokenKind::Symbol;
    for (const char* two : kTwo) {
      if (s_.compare(i_, 2, two) == 0) {
        t.text = two;
        advance();
        advance();
        return;
      }
    }
    static const std::string kOne = "{}()[]<>,;=+-*/!?:.&|";
    if (kOne.find(s_[i_]) == std::string::npos)
      throw Error(t.loc, std::string("unexpected character '") + s_[i_] + "'");
    t.text = std::string(1, s_[i_]);
    advance();
  }

  const std::string& s_;
  std::string file_;
  size_t i_ = 0;
  int line_ = 1, col_ = 1;
};

}  // namespace

std::shared_ptr<const TokenList> lex_pov(const std::string& text, const std::string& file) {
  return Lexer(text, file).run();
}

}  // namespace lucent::pov
