// The pattern table (core/materials/pattern_table.h): one row per
// PatternKind, in order, and the parser, the evaluator, the normal and the
// default maps read it.
#include <gtest/gtest.h>

#include "core/materials/pattern_table.h"
#include "core/materials/pigment.h"

namespace lucent {
namespace {

TEST(PatternTable, OneRowPerKindInOrder) {
  const auto& t = pattern_table();
  ASSERT_EQ(t.size(), kPatternKindCount);
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(size_t(t[i].kind), i) << t[i].name;
    EXPECT_EQ(&pattern_info(PatternKind(i)), &t[i]);
    if (t[i].kind == PatternKind::Solid) {
      EXPECT_EQ(t[i].make, nullptr);
      continue;
    }
    ASSERT_NE(t[i].make, nullptr) << t[i].name;
    EXPECT_NE(t[i].make(PatternParams{}), nullptr) << t[i].name;
    EXPECT_EQ(find_pattern(t[i].name), &t[i]) << t[i].name;
    EXPECT_FALSE(t[i].default_map.empty()) << t[i].name;
  }
  EXPECT_EQ(find_pattern("crackle"), nullptr);  // not rendered yet
  EXPECT_EQ(find_pattern(""), nullptr);
}

TEST(PatternTable, BlockPatternsHaveAMapEntryPerValue) {
  for (const PatternInfo& p : pattern_table()) {
    EXPECT_EQ(is_block_pattern(p.kind), p.block_entries > 0) << p.name;
    if (p.block_entries > 0) {
      EXPECT_EQ(int(p.default_map.size()), p.block_entries) << p.name;
    }
  }
  EXPECT_EQ(block_pattern_entries(PatternKind::Hexagon), 3);
}

TEST(PatternTable, DefaultPigmentMapsComeFromTheTable) {
  std::vector<PigmentMapEntry> m = default_pigment_map(PatternKind::Checker);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].pigment->color.rgb, Color(0, 0, 1));  // POV-Ray's checker: blue, then green
  EXPECT_EQ(m[1].pigment->color.rgb, Color(0, 1, 0));
  EXPECT_TRUE(default_pigment_map(PatternKind::Solid).empty());
  EXPECT_EQ(default_pigment_map(PatternKind::Onion).size(), 2u);  // black to white
}

}  // namespace
}  // namespace lucent
