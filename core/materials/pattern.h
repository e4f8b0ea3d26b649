// Pattern: a scalar function of a point in pattern space, the base of every
// POV-Ray pattern, and PatternEvaluator, which adds what POV-Ray does around
// it before a map lookup: the classic-turbulence warp, frequency and phase,
// and the wave type. Block patterns (checker, hexagon, brick) return the
// index of the map entry to use; continuous ones return a value that a colour
// or pigment map blends through.
#pragma once

#include <memory>
#include <vector>

#include "core/materials/noise.h"
#include "core/math/types.h"
#include "core/desc/material_desc.h"

namespace lucent {

class Pattern {
 public:
  virtual ~Pattern() = default;
  // The raw pattern value at p (POV-Ray's per-pattern functions), p being
  // the point after the pattern's transform and warps.
  virtual double value(const Vec3& p) const = 0;
};

// The raw pattern for a kind; nullptr for Solid. Each kind's evaluator is
// named in the pattern table (pattern_table.h); they live by family in
// patterns_block.cpp, patterns_shape.cpp and patterns_noise.cpp.
std::unique_ptr<Pattern> make_pattern(PatternKind kind, const PatternParams& params);

// True for the patterns whose value is a map entry index.
bool is_block_pattern(PatternKind kind);
// How many entries a block pattern takes (checker 2, hexagon 3, brick 2); 0
// for the others.
int block_pattern_entries(PatternKind kind);

// POV-Ray's periodic helpers: cycloidal(v) is sin(2 pi v) computed on the
// fractional part of v (odd-symmetric for v < 0); triangle_wave(v) rises
// 0 -> 1 over the first half of each unit and falls back over the second.
double cycloidal(double v);
double triangle_wave(double v);

// POV-Ray's Search_Blend_Map over entry values in increasing order: a value
// at or above the last entry takes the last; otherwise the first entry not
// below it is `cur` and the one before it `prev` (a value below the first
// entry, or equal to an entry, takes that entry alone: prev == cur).
void search_blend_map(const std::vector<double>& values, double v, size_t& prev, size_t& cur);

// The wave sources and frequencies POV-Ray sets up for waves and ripples
// (pigment patterns and normals alike).
struct WaveSources {
  explicit WaveSources(int count);
  std::vector<Vec3> centres;
  std::vector<double> frequencies;
};

// A pattern with its modifiers, evaluated as POV-Ray's Compute_Pigment does.
class PatternEvaluator {
 public:
  PatternEvaluator(PatternKind kind, const PatternParams& params);

  // The point the pattern (and a pigment map's entries) see: p displaced by
  // the classic turbulence, except for marble and wood, which use it inside
  // the pattern.
  Vec3 warp(const Vec3& p) const;
  // The value handed to the map lookup for a warped point: the raw value,
  // then fmod(v * frequency + phase, 1.00001) when frequency is not 0,
  // negative values wrapped into [0, 1), then the wave type.
  double value(const Vec3& warped) const;
  bool is_block() const { return block_; }

 private:
  std::unique_ptr<Pattern> pattern_;
  bool block_ = false;
  bool displaces_ = false;  // whether warp() moves the point
  Vec3 turbulence_{0.0};
  OctaveParams octaves_;
  double frequency_ = 1.0;
  double phase_ = 0.0;
  WaveType wave_ = WaveType::Ramp;
  double exponent_ = 1.0;
};

}  // namespace lucent
