// One table of the SDL's words and what each one is to the parser: reserved
// (cannot be #declared), a shape Lucent renders or skips, a pattern word or
// modifier it skips, a built-in function, a word that starts a float or a
// colour, a directive. The parser's word lists, the reserved-word check and
// the fuzzing dictionary (tests/fuzz/sdl.dict, written by make_sdl_dict) all
// read this table, so they cannot drift apart.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace lucent::pov {

enum KeywordRole : uint32_t {
  kReserved = 1u << 0,            // POV-Ray refuses `#declare WORD = ...`
  kShape = 1u << 1,               // starts an object Lucent renders
  kUnsupportedShape = 1u << 2,    // starts an object Lucent skips with a warning
  kUnsupportedPattern = 1u << 3,  // a pattern (or its modifier) Lucent skips with a warning
  kPatternModifier = 1u << 4,     // of those, a word that modifies a pattern rather than names one
  kFunction = 1u << 5,            // a built-in function: NAME(...)
  kFloatStart = 1u << 6,          // can start a float expression
  kColourStart = 1u << 7,         // can start a colour
  kDirective = 1u << 8,           // #NAME
  kKnown = 1u << 31,              // set by keyword_roles() for every word in the table
};

struct Keyword {
  std::string_view word;
  uint32_t roles;
};

// Every word, sorted.
const std::vector<Keyword>& keyword_table();

// The word's roles (with kKnown), or 0 when the table does not hold it.
uint32_t keyword_roles(std::string_view word);
inline bool has_role(std::string_view word, uint32_t role) {
  return (keyword_roles(word) & role) != 0;
}

// The words that have `role`, in table order.
std::vector<std::string_view> keywords_with(uint32_t role);

}  // namespace lucent::pov
