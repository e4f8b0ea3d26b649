// Plain-data description of POV-Ray style materials: pigment (with patterns),
// finish and interior. Importers and the C ABI fill these; the scene builder
// turns them into render-ready materials. Defaults are POV-Ray 3.7's.
#pragma once

#include <memory>
#include <vector>

#include "core/base/source_loc.h"
#include "core/math/transform.h"
#include "core/math/types.h"

namespace lucent {

// A colour with POV-Ray's filter and transmit channels (linear RGB).
struct ColorFT {
  Color rgb{0.0};
  double filter = 0.0;
  double transmit = 0.0;
};

// The patterns a pigment can use. Solid has no pattern; block patterns
// (Checker) select one map entry by index, continuous ones (to come) map a
// value in [0, 1] through the entries.
enum class PatternKind { Solid, Checker };

struct PigmentDesc;

struct PigmentMapEntry {
  double value = 0.0;                    // position in the map (block index for blocks)
  std::shared_ptr<PigmentDesc> pigment;  // a solid colour for colour maps
};

struct PigmentDesc {
  PatternKind pattern = PatternKind::Solid;
  ColorFT color{};                     // for Solid
  std::vector<PigmentMapEntry> map;    // for patterns; Checker defaults to blue/green
  Transform transform;                 // pattern space to world space
  SourceLoc loc;

  static PigmentDesc solid(const Color& rgb, double filter = 0.0, double transmit = 0.0) {
    PigmentDesc p;
    p.color = {rgb, filter, transmit};
    return p;
  }
  static PigmentDesc checker(const PigmentDesc& a, const PigmentDesc& b) {
    PigmentDesc p;
    p.pattern = PatternKind::Checker;
    p.map = {{0.0, std::make_shared<PigmentDesc>(a)}, {1.0, std::make_shared<PigmentDesc>(b)}};
    return p;
  }
};

struct FinishDesc {
  Color ambient{0.1};
  Color emission{0.0};
  double diffuse = 0.6;
  double diffuse_back = 0.0;  // POV-Ray 3.7 `diffuse A, B`: light from behind
  double brilliance = 1.0;
  double phong = 0.0;
  double phong_size = 40.0;
  double specular = 0.0;
  double roughness = 0.05;
  double metallic = 0.0;  // highlight tint by the pigment (0 = off)
  // Reflection: `reflection R` sets min = max = R. `reflection { min, max
  // falloff F exponent E metallic M fresnel }`.
  Color reflection_min{0.0};
  Color reflection_max{0.0};
  double reflection_falloff = 1.0;
  double reflection_exponent = 1.0;  // as written: the reflected colour is raised to 1/exponent
  double reflection_metallic = 0.0;
  bool reflection_fresnel = false;
  bool conserve_energy = false;
  SourceLoc loc;

  bool reflects() const { return max_component(reflection_max) > 0.0 || max_component(reflection_min) > 0.0; }
};

struct InteriorDesc {
  double ior = 1.0;
  double fade_distance = 0.0;  // 0 = no absorption
  double fade_power = 0.0;
  Color fade_color{0.0};
  SourceLoc loc;
};

// One material: a POV-Ray texture (pigment + finish) and an interior.
// (The glTF metallic-roughness model joins it in a later issue.)
struct MaterialDesc {
  std::string name;
  PigmentDesc pigment = PigmentDesc::solid(Color(0.0));  // POV-Ray's default pigment is black
  FinishDesc finish;
  InteriorDesc interior;
  SourceLoc loc;
};

}  // namespace lucent
