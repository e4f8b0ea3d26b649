// One table of the patterns (PatternKind), one row each: the SDL keyword,
// its evaluator, whether it is a block pattern and with how many entries,
// whether it folds turbulence into itself, how a normal uses it (the slope of
// its value, or a perturbation of its own), its default colour map, and the
// colour the export gives a pigment that uses that default map. The parser,
// the pigment, the normal, the evaluator and the export read it; adding a
// pattern is a row here and its evaluator (patterns_*.cpp).
#pragma once

#include <memory>
#include <string_view>
#include <utility>
#include <vector>

#include "core/desc/material_desc.h"
#include "core/materials/pattern.h"

namespace lucent {

// How `normal { PATTERN }` perturbs the normal.
enum class PatternNormal {
  Slope,            // by the slope of the pattern's value (POV-Ray's default)
  OwnPerturbation,  // by the pattern's own formula (bumps, dents, wrinkles, ripples, waves)
};

struct PatternInfo {
  PatternKind kind;
  const char* name;     // the SDL keyword ("" for Solid)
  int block_entries;    // map entries of a block pattern (checker 2, hexagon 3, brick 2); 0:
                        // continuous
  bool own_turbulence;  // marble, wood: turbulence inside the pattern, and a triangle wave by
                        // default
  PatternNormal normal;
  std::unique_ptr<Pattern> (*make)(const PatternParams&);  // null for Solid
  // POV-Ray's colour map for a pigment with this pattern and no map.
  std::vector<std::pair<double, Color>> default_map;
  // The export's colour for such a pigment (core/export/export_mapping.cpp).
  Color export_average;
};

// Every kind, in PatternKind order (table[size_t(kind)].kind == kind).
const std::vector<PatternInfo>& pattern_table();
const PatternInfo& pattern_info(PatternKind kind);
// The pattern with this SDL keyword, or null.
const PatternInfo* find_pattern(std::string_view name);

}  // namespace lucent
