// Noise-based patterns: bozo, spotted, bumps, dents, wrinkles, granite,
// marble, wood, agate, ripples and waves.
//
// POV-Ray facts (pattern.cpp, texture.cpp):
//  * bozo, spotted and bumps are the noise itself; dents is noise cubed.
//  * wrinkles: ten octaves (lambda 2, omega 0.5 fixed) of noise, each mapped
//    to clamp(2n - 0.5, 0, 1) with generator > 1, summed and halved.
//  * granite: six octaves of |1 - 2 n(4 p f)| capped at 0.5 (generator 1:
//    |0.5 - n|), each divided by f = 1, 2, 4, ...
//  * marble: x + turbulence.x * turbulence(p); triangle wave by default.
//  * wood: with t = vector_turbulence(p), the distance from the z axis of
//    (x + cycloidal((x + t.x) * turbulence.x), y + cycloidal((y + t.y) *
//    turbulence.y)); triangle wave by default.
//  * agate: n = (cycloidal(1.3 * agate_turb * turbulence(p) + 1.1 z) + 1) / 2,
//    clamped, then n^0.77 (its turbulence always exists, with octaves,
//    omega and lambda; the vector turbulence still displaces the point).
//  * waves and ripples use N sources: the normalised vector noise at
//    (i, 0, 0), and for waves a frequency ((r >> 16) & 0x7FFF) / 32767 +
//    0.01 from the LCG r = r * 1812433253 + 12345 seeded with -560851967.
//    ripples: (1 + mean cycloidal(d_i * frequency + phase)) / 2; waves:
//    (2.5 + mean cycloidal(d_i * frequency * f_i + phase) / f_i) / 5, d_i
//    being the distance to source i (1 if 0). frequency and phase are also
//    applied again by the evaluator, as in POV-Ray.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/materials/pattern.h"

namespace lucent {

WaveSources::WaveSources(int count) {
  uint32_t r = uint32_t(-560851967);
  for (int i = 0; i < count; ++i) {
    Vec3 d = vector_noise(Vec3(double(i), 0.0, 0.0));
    double l = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    centres.push_back(l != 0.0 ? Vec3(d.x / l, d.y / l, d.z / l) : d);
    r = r * 1812433253u + 12345u;
    int bits = int(uint32_t(int32_t(r) >> 16) & 0x7FFFu);
    frequencies.push_back(double(bits) * 0.000030518509476 + 0.01);
  }
}

namespace {

double length(const Vec3& v) {
  return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
}

class NoisePattern final : public Pattern {
 public:
  NoisePattern(int generator, bool cubed) : generator_(generator), cubed_(cubed) {}
  double value(const Vec3& p) const override {
    double n = noise(p, generator_);
    return cubed_ ? n * n * n : n;
  }

 private:
  int generator_;
  bool cubed_;
};

class WrinklesPattern final : public Pattern {
 public:
  explicit WrinklesPattern(int generator) : generator_(generator) {}
  double value(const Vec3& p) const override {
    auto octave = [&](const Vec3& q) {
      double n = noise(q, generator_);
      return generator_ > 1 ? std::clamp(n * 2.0 - 0.5, 0.0, 1.0) : n;
    };
    double v = octave(p);
    double scale = 2.0, weight = 0.5;
    for (int i = 1; i < 10; ++i) {
      v += weight * octave(p * scale);
      scale *= 2.0;
      weight *= 0.5;
    }
    return v / 2.0;
  }

 private:
  int generator_;
};

class GranitePattern final : public Pattern {
 public:
  explicit GranitePattern(int generator) : generator_(generator) {}
  double value(const Vec3& p) const override {
    Vec3 base = p * 4.0;
    double sum = 0.0, f = 1.0;
    for (int i = 0; i < 6; ++i, f *= 2.0) {
      double n = noise(base * f, generator_);
      double t = generator_ == 1 ? std::fabs(0.5 - n) : std::min(std::fabs(1.0 - 2.0 * n), 0.5);
      sum += t / f;
    }
    return sum;
  }

 private:
  int generator_;
};

class MarblePattern final : public Pattern {
 public:
  explicit MarblePattern(const PatternParams& q)
      : amount_(q.turbulence.x),
        octaves_{std::clamp(q.octaves, 1, 10), q.omega, q.lambda},
        generator_(q.noise_generator) {}
  double value(const Vec3& p) const override {
    double t = amount_ != 0.0 ? amount_ * turbulence(p, octaves_, generator_) : 0.0;
    return p.x + t;
  }

 private:
  double amount_;
  OctaveParams octaves_;
  int generator_;
};

class WoodPattern final : public Pattern {
 public:
  explicit WoodPattern(const PatternParams& q)
      : amount_(q.turbulence), octaves_{std::clamp(q.octaves, 1, 10), q.omega, q.lambda} {}
  double value(const Vec3& p) const override {
    double x = p.x, y = p.y;
    if (amount_ != Vec3(0.0)) {
      Vec3 t = vector_turbulence(p, octaves_);
      x += cycloidal((p.x + t.x) * amount_.x);
      y += cycloidal((p.y + t.y) * amount_.y);
    }
    return std::sqrt(x * x + y * y);
  }

 private:
  Vec3 amount_;
  OctaveParams octaves_;
};

class AgatePattern final : public Pattern {
 public:
  explicit AgatePattern(const PatternParams& q)
      : scale_(q.agate_turb),
        octaves_{std::clamp(q.octaves, 1, 10), q.omega, q.lambda},
        generator_(q.noise_generator) {}
  double value(const Vec3& p) const override {
    double t = scale_ * turbulence(p, octaves_, generator_);
    double n = 0.5 * (cycloidal(1.3 * t + 1.1 * p.z) + 1.0);
    if (n < 0.0) return 0.0;
    return std::pow(std::min(1.0, n), 0.77);
  }

 private:
  double scale_;
  OctaveParams octaves_;
  int generator_;
};

class WavesPattern final : public Pattern {
 public:
  WavesPattern(const PatternParams& q, bool ripples)
      : sources_(std::max(1, q.number_of_waves)),
        frequency_(q.frequency),
        phase_(q.phase),
        ripples_(ripples) {}
  double value(const Vec3& p) const override {
    double sum = 0.0;
    const size_t n = sources_.centres.size();
    for (size_t i = 0; i < n; ++i) {
      double d = length(p - sources_.centres[i]);
      if (d == 0.0) d = 1.0;
      if (ripples_) {
        sum += cycloidal(d * frequency_ + phase_);
      } else {
        double f = sources_.frequencies[i];
        sum += cycloidal(d * frequency_ * f + phase_) / f;
      }
    }
    return ripples_ ? 0.5 * (1.0 + sum / double(n)) : 0.2 * (2.5 + sum / double(n));
  }

 private:
  WaveSources sources_;
  double frequency_, phase_;
  bool ripples_;
};

}  // namespace

std::unique_ptr<Pattern> make_bozo_pattern(const PatternParams& q) {
  return std::make_unique<NoisePattern>(q.noise_generator, false);
}

std::unique_ptr<Pattern> make_spotted_pattern(const PatternParams& q) {
  return std::make_unique<NoisePattern>(q.noise_generator, false);
}

std::unique_ptr<Pattern> make_bumps_pattern(const PatternParams& q) {
  return std::make_unique<NoisePattern>(q.noise_generator, false);
}

std::unique_ptr<Pattern> make_dents_pattern(const PatternParams& q) {
  return std::make_unique<NoisePattern>(q.noise_generator, true);
}

std::unique_ptr<Pattern> make_wrinkles_pattern(const PatternParams& q) {
  return std::make_unique<WrinklesPattern>(q.noise_generator);
}

std::unique_ptr<Pattern> make_granite_pattern(const PatternParams& q) {
  return std::make_unique<GranitePattern>(q.noise_generator);
}

std::unique_ptr<Pattern> make_marble_pattern(const PatternParams& q) {
  return std::make_unique<MarblePattern>(q);
}

std::unique_ptr<Pattern> make_wood_pattern(const PatternParams& q) {
  return std::make_unique<WoodPattern>(q);
}

std::unique_ptr<Pattern> make_agate_pattern(const PatternParams& q) {
  return std::make_unique<AgatePattern>(q);
}

std::unique_ptr<Pattern> make_ripples_pattern(const PatternParams& q) {
  return std::make_unique<WavesPattern>(q, true);
}

std::unique_ptr<Pattern> make_waves_pattern(const PatternParams& q) {
  return std::make_unique<WavesPattern>(q, false);
}


}  // namespace lucent
