// The POV-Ray SDL lexer: turns the text of one file into tokens that carry
// their source locations. Comments are dropped here; directives (`#declare`)
// become single tokens so the token stream can execute them.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/base/source_loc.h"

namespace lucent::pov {

enum class TokenKind {
  End,        // end of the source
  Number,     // 1, 2.5, .5e-3
  String,     // "text" with escapes decoded
  Ident,      // identifiers and keywords alike
  Symbol,     // { } ( ) [ ] < > , ; = + - * / ! ? : . & | <= >= !=
  Directive,  // #declare: text is "declare"
};

struct Token {
  TokenKind kind = TokenKind::End;
  std::string text;     // identifier, symbol, directive name or decoded string
  double number = 0.0;  // for Number
  size_t index = 0;     // position in its file's token list
  SourceLoc loc;

  bool is(TokenKind k, const char* t) const { return kind == k && text == t; }
  bool sym(const char* t) const { return is(TokenKind::Symbol, t); }
  bool ident(const char* t) const { return is(TokenKind::Ident, t); }
};

using TokenList = std::vector<Token>;

// Lexes `text` (the contents of `file`). The list always ends with an End
// token. Throws lucent::Error at the start of an unterminated comment or
// string, and at any character SDL does not use.
std::shared_ptr<const TokenList> lex_pov(const std::string& text, const std::string& file);

}  // namespace lucent::pov
