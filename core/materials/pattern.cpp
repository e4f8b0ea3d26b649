// PatternEvaluator, the wave helpers and the pattern factory (through the
// pattern table, pattern_table.h); see pattern.h.
//
// POV-Ray facts used here (pattern.cpp, warps.cpp, parstxtr.cpp):
//  * A pigment's transforms come first in its warp list and classic
//    turbulence last, so turbulence displaces the point in pattern space by
//    vector_turbulence(p) scaled per axis by the `turbulence` vector. Marble
//    and wood skip that displacement and use the turbulence themselves.
//  * After the raw value, Evaluate_TPat applies fmod(v * frequency + phase,
//    1.00001) when frequency is non-zero (the parser sets it to 0 for the
//    block patterns), then wraps a negative value by subtracting its floor,
//    then the wave: sine (1 + cycloidal(v)) / 2, triangle, scallop
//    |cycloidal(v / 2)|, cubic v^2 (3 - 2v), poly v^exponent.
//  * cycloidal takes the fractional part f of v (for v < 0, of -v, with the
//    sign flipped), rounds f * 50000 / 50000 through doubles and returns
//    sin(f * 2 pi).
#include "core/materials/pattern.h"

#include "core/materials/pattern_table.h"

#include <algorithm>
#include <cmath>

namespace lucent {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766560;
}  // namespace

double cycloidal(double v) {
  if (v >= 0.0) return std::sin((v - std::floor(v)) * 50000.0 / 50000.0 * kTwoPi);
  return 0.0 - std::sin((0.0 - (v + std::floor(0.0 - v))) * 50000.0 / 50000.0 * kTwoPi);
}

double triangle_wave(double v) {
  double f = v >= 0.0 ? v - std::floor(v) : v + 1.0 + std::floor(std::fabs(v));
  return f >= 0.5 ? 2.0 * (1.0 - f) : 2.0 * f;
}

void search_blend_map(const std::vector<double>& values, double v, size_t& prev, size_t& cur) {
  const size_t last = values.size() - 1;
  cur = prev = last;
  if (v >= values[last]) return;
  cur = prev = 0;
  while (v > values[cur]) prev = cur++;
  if (v == values[cur]) prev = cur;
}

int block_pattern_entries(PatternKind kind) { return pattern_info(kind).block_entries; }

bool is_block_pattern(PatternKind kind) { return block_pattern_entries(kind) > 0; }

std::unique_ptr<Pattern> make_pattern(PatternKind kind, const PatternParams& params) {
  const PatternInfo& info = pattern_info(kind);
  return info.make ? info.make(params) : nullptr;
}

PatternEvaluator::PatternEvaluator(PatternKind kind, const PatternParams& params)
    : pattern_(make_pattern(kind, params)),
      block_(is_block_pattern(kind)),
      turbulence_(params.turbulence),
      octaves_{std::clamp(params.octaves, 1, 10), params.omega, params.lambda},
      frequency_(block_ ? 0.0 : params.frequency),
      phase_(params.phase),
      exponent_(params.poly_exponent) {
  bool own_turbulence = pattern_info(kind).own_turbulence;
  displaces_ = !own_turbulence && turbulence_ != Vec3(0.0);
  WaveType own_wave = own_turbulence ? WaveType::Triangle : WaveType::Ramp;
  wave_ = params.wave.value_or(own_wave);
}

Vec3 PatternEvaluator::warp(const Vec3& p) const {
  if (!displaces_) return p;
  return p + vector_turbulence(p, octaves_) * turbulence_;
}

double PatternEvaluator::value(const Vec3& warped) const {
  double v = pattern_->value(warped);
  if (frequency_ != 0.0) v = std::fmod(v * frequency_ + phase_, 1.00001);
  if (v < 0.0) v -= std::floor(v);
  switch (wave_) {
    case WaveType::Ramp:
      break;
    case WaveType::Sine:
      v = (1.0 + cycloidal(v)) * 0.5;
      break;
    case WaveType::Triangle:
      v = triangle_wave(v);
      break;
    case WaveType::Scallop:
      v = std::fabs(cycloidal(v * 0.5));
      break;
    case WaveType::Cubic:
      v = v * v * (-2.0 * v + 3.0);
      break;
    case WaveType::Poly:
      v = std::pow(v, exponent_);
      break;
  }
  return v;
}

}  // namespace lucent
