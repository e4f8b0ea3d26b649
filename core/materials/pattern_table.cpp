// The pattern table (pattern_table.h): one row per PatternKind. Default maps
// are POV-Ray 3.7's (pattern.cpp's Default_Map values); the export averages
// are the ones the export has used (a pigment with the default map): the
// mean of the map's colours for checker and hexagon, white and red for brick,
// and mid grey for the rest, which is the black-to-white map's mean.
#include "core/materials/pattern_table.h"

#include <string>

namespace lucent {

// The evaluators, one per kind (patterns_block.cpp, patterns_shape.cpp,
// patterns_noise.cpp).
std::unique_ptr<Pattern> make_checker_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_hexagon_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_brick_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_gradient_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_radial_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_onion_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_leopard_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_boxed_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_spherical_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_cylindrical_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_bozo_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_spotted_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_bumps_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_dents_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_marble_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_wood_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_agate_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_granite_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_wrinkles_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_ripples_pattern(const PatternParams&);
std::unique_ptr<Pattern> make_waves_pattern(const PatternParams&);

namespace {

const Color kRed(1, 0, 0), kGreen(0, 1, 0), kBlue(0, 0, 1), kWhite(1), kBlack(0), kGrey(0.5);
const std::vector<std::pair<double, Color>> kBlackToWhite = {{0.0, kBlack}, {1.0, kWhite}};
constexpr auto kSlope = PatternNormal::Slope;
constexpr auto kOwn = PatternNormal::OwnPerturbation;

std::vector<PatternInfo> make_table() {
  using K = PatternKind;
  std::vector<PatternInfo> t = {
      {K::Solid, "", 0, false, kSlope, nullptr, {}, kGrey},
      {K::Checker, "checker", 2, false, kSlope, &make_checker_pattern, {{0.0, kBlue}, {1.0, kGreen}},
       Color(0.0, 0.5, 0.5)},
      {K::Hexagon, "hexagon", 3, false, kSlope, &make_hexagon_pattern,
       {{0.0, kBlue}, {1.0, kGreen}, {2.0, kRed}}, Color(1.0 / 3.0)},
      {K::Brick, "brick", 2, false, kSlope, &make_brick_pattern, {{0.0, Color(0.5)}, {1.0, {0.6, 0.15, 0.15}}},
       Color(1.0, 0.5, 0.5)},
      {K::Gradient, "gradient", 0, false, kSlope, &make_gradient_pattern, kBlackToWhite, kGrey},
      {K::Radial, "radial", 0, false, kSlope, &make_radial_pattern,
       {{0.0, {0, 1, 1}}, {0.333, {1, 1, 0}}, {0.666, {1, 0, 1}}, {1.0, {0, 1, 1}}}, kGrey},
      {K::Onion, "onion", 0, false, kSlope, &make_onion_pattern, kBlackToWhite, kGrey},
      {K::Leopard, "leopard", 0, false, kSlope, &make_leopard_pattern, kBlackToWhite, kGrey},
      {K::Boxed, "boxed", 0, false, kSlope, &make_boxed_pattern, kBlackToWhite, kGrey},
      {K::Spherical, "spherical", 0, false, kSlope, &make_spherical_pattern, kBlackToWhite, kGrey},
      {K::Cylindrical, "cylindrical", 0, false, kSlope, &make_cylindrical_pattern, kBlackToWhite, kGrey},
      {K::Bozo, "bozo", 0, false, kSlope, &make_bozo_pattern,
       {{0.4, kWhite}, {0.4, kGreen}, {0.6, kGreen}, {0.6, kBlue}, {0.8, kBlue}, {0.8, kRed}}, kGrey},
      {K::Spotted, "spotted", 0, false, kSlope, &make_spotted_pattern, kBlackToWhite, kGrey},
      {K::Bumps, "bumps", 0, false, kOwn, &make_bumps_pattern, kBlackToWhite, kGrey},
      {K::Dents, "dents", 0, false, kOwn, &make_dents_pattern, kBlackToWhite, kGrey},
      {K::Marble, "marble", 0, true, kSlope, &make_marble_pattern,
       {{0.0, {0.9, 0.8, 0.8}}, {0.9, {0.9, 0.08, 0.08}}, {0.9, kBlack}}, kGrey},
      {K::Wood, "wood", 0, true, kSlope, &make_wood_pattern,
       {{0.6, {0.666, 0.312, 0.2}}, {0.6, {0.4, 0.1333, 0.066}}}, kGrey},
      {K::Agate, "agate", 0, false, kSlope, &make_agate_pattern,
       {{0.0, kWhite},
        {0.5, {0.95, 0.75, 0.5}},
        {0.5, {0.9, 0.7, 0.5}},
        {0.6, {0.9, 0.7, 0.4}},
        {0.6, {1.0, 0.7, 0.4}},
        {1.0, {0.6, 0.3, 0.0}}},
       kGrey},
      {K::Granite, "granite", 0, false, kSlope, &make_granite_pattern, kBlackToWhite, kGrey},
      {K::Wrinkles, "wrinkles", 0, false, kOwn, &make_wrinkles_pattern, kBlackToWhite, kGrey},
      {K::Ripples, "ripples", 0, false, kOwn, &make_ripples_pattern, kBlackToWhite, kGrey},
      {K::Waves, "waves", 0, false, kOwn, &make_waves_pattern, kBlackToWhite, kGrey},
  };
  return t;
}

}  // namespace

const std::vector<PatternInfo>& pattern_table() {
  static const std::vector<PatternInfo> table = make_table();
  return table;
}

const PatternInfo& pattern_info(PatternKind kind) { return pattern_table().at(size_t(kind)); }

const PatternInfo* find_pattern(std::string_view name) {
  if (name.empty()) return nullptr;
  for (const PatternInfo& p : pattern_table())
    if (name == p.name) return &p;
  return nullptr;
}

}  // namespace lucent
