// The POV-Ray lexer: token kinds, numbers, strings with escapes, nested
// comments, directives, locations, and errors at the start of what is
// unterminated.
#include <gtest/gtest.h>

#include "core/base/error.h"
#include "importers/pov/pov_lexer.h"

namespace lucent::pov {
namespace {

TEST(PovLexer, KindsAndLocations) {
  auto t = lex_pov("sphere { <1, 2.5>, .5e1 }\n  #declare A_1 = \"x\";", "f.pov");
  ASSERT_EQ(t->size(), 16u);
  EXPECT_TRUE((*t)[0].ident("sphere"));
  EXPECT_TRUE((*t)[1].sym("{"));
  EXPECT_TRUE((*t)[2].sym("<"));
  EXPECT_EQ((*t)[3].kind, TokenKind::Number);
  EXPECT_EQ((*t)[3].number, 1.0);
  EXPECT_EQ((*t)[5].number, 2.5);
  EXPECT_EQ((*t)[8].number, 5.0);
  EXPECT_EQ((*t)[10].kind, TokenKind::Directive);
  EXPECT_EQ((*t)[10].text, "declare");
  EXPECT_EQ((*t)[10].loc.line, 2);
  EXPECT_EQ((*t)[10].loc.column, 3);
  EXPECT_EQ((*t)[10].loc.file, "f.pov");
  EXPECT_TRUE((*t)[11].ident("A_1"));
  EXPECT_EQ((*t)[13].kind, TokenKind::String);
  EXPECT_EQ((*t)[13].text, "x");
  EXPECT_EQ(t->back().kind, TokenKind::End);
  for (size_t i = 0; i < t->size(); ++i) EXPECT_EQ((*t)[i].index, i);
}

TEST(PovLexer, TwoCharacterSymbols) {
  auto t = lex_pov("a<=b>=c!=d<e", "f");
  EXPECT_TRUE((*t)[1].sym("<="));
  EXPECT_TRUE((*t)[3].sym(">="));
  EXPECT_TRUE((*t)[5].sym("!="));
  EXPECT_TRUE((*t)[7].sym("<"));
}

TEST(PovLexer, StringEscapes) {
  auto t = lex_pov(R"("a\nb\t\"q\"\\")", "f");
  EXPECT_EQ((*t)[0].text, "a\nb\t\"q\"\\");
}

TEST(PovLexer, CommentsNestAndVanish) {
  auto t = lex_pov("1 // line\n/* outer /* inner */ still comment */ 2 # declare", "f");
  ASSERT_EQ(t->size(), 4u);
  EXPECT_EQ((*t)[0].number, 1.0);
  EXPECT_EQ((*t)[1].number, 2.0);
  EXPECT_EQ((*t)[1].loc.line, 2);
  EXPECT_EQ((*t)[2].text, "declare");
}

TEST(PovLexer, UnterminatedCommentIsAnErrorAtItsStart) {
  try {
    lex_pov("1\n  /* open /* nested */ never closed", "f.pov");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.loc().line, 2);
    EXPECT_EQ(e.loc().column, 3);
    EXPECT_NE(std::string(e.what()).find("f.pov:2:3: unterminated block comment"), std::string::npos);
  }
}

TEST(PovLexer, UnterminatedStringIsAnErrorAtItsStart) {
  try {
    lex_pov("#include \"colors.inc\n", "g.pov");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.loc().line, 1);
    EXPECT_EQ(e.loc().column, 10);
  }
}

TEST(PovLexer, StrayCharacter) {
  EXPECT_THROW(lex_pov("sphere @", "f"), Error);
  EXPECT_THROW(lex_pov("# 5", "f"), Error);
}

}  // namespace
}  // namespace lucent::pov
