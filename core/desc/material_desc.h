// Plain-data description of POV-Ray style materials: pigment (with patterns),
// finish and interior. Importers and the C ABI fill these; the scene builder
// turns them into render-ready materials. Defaults are POV-Ray 3.7's.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/base/source_loc.h"
#include "core/math/transform.h"
#include "core/math/types.h"
#include "core/desc/pbr_desc.h"

namespace lucent {

// A colour with POV-Ray's filter and transmit channels (linear RGB).
struct ColorFT {
  Color rgb{0.0};
  double filter = 0.0;
  double transmit = 0.0;
};

// The patterns a pigment can use (POV-Ray 3.7's names). Solid has no
// pattern. Block patterns (Checker, Hexagon, Brick) give a whole entry index
// (0/1, 0/1/2, mortar 0 / brick 1); the others give a value that a colour or
// pigment map blends through.
enum class PatternKind {
  Solid,
  Checker,
  Hexagon,
  Brick,
  Gradient,
  Radial,
  Onion,
  Leopard,
  Boxed,
  Spherical,
  Cylindrical,
  Bozo,
  Spotted,
  Bumps,
  Dents,
  Marble,
  Wood,
  Agate,
  Granite,
  Wrinkles,
  Ripples,
  Waves,
};
// The number of kinds: the pattern table (core/materials/pattern_table.cpp)
// has one row for each. Keep Waves the last kind, or move this along.
constexpr size_t kPatternKindCount = size_t(PatternKind::Waves) + 1;

// POV-Ray's wave types: how a pattern's value (after frequency and phase)
// is reshaped before the map lookup.
enum class WaveType { Ramp, Sine, Triangle, Scallop, Cubic, Poly };

// The pattern modifiers of POV-Ray's TPATTERN, with its defaults.
struct PatternParams {
  // Classic turbulence (`turbulence <v>`, `octaves`, `omega`, `lambda`).
  // Marble and wood fold it into the pattern; agate uses octaves/omega/lambda
  // for its own turbulence; every other pattern has its point displaced by
  // the vector turbulence scaled by `turbulence` (zero: no displacement).
  Vec3 turbulence{0.0};
  int octaves = 6;  // POV-Ray clamps it to 1..10
  double omega = 0.5;
  double lambda = 2.0;
  // The value goes through fmod(v * frequency + phase, 1.00001) unless
  // frequency is 0 (block patterns never do this); a negative value is then
  // wrapped into [0, 1).
  double frequency = 1.0;
  double phase = 0.0;
  // WaveType::Ramp except marble and wood, whose default is Triangle: leave
  // it unset to get the pattern's own default.
  std::optional<WaveType> wave;
  double poly_exponent = 1.0;  // `poly_wave E`
  // `noise_generator`: 1 original, 2 range-corrected (POV-Ray 3.7 default).
  int noise_generator = 2;
  // `gradient <v>`, as written: the pattern normalises it (POV-Ray's parser
  // does), so <0, 2, 0> is the same as y.
  Vec3 gradient{1.0, 0.0, 0.0};
  // `brick_size` and `mortar`.
  Vec3 brick_size{8.0, 3.0, 4.5};
  double mortar = 0.5;
  double agate_turb = 1.0;  // `agate_turb`
  // Waves and ripples: the scene's `global_settings { number_of_waves N }`
  // (POV-Ray's default 10), copied here by whoever builds the pigment.
  int number_of_waves = 10;
};

struct PigmentDesc;

struct PigmentMapEntry {
  double value = 0.0;                    // position in the map (block index for blocks)
  std::shared_ptr<PigmentDesc> pigment;  // a solid colour for colour maps
};

struct PigmentDesc {
  PatternKind pattern = PatternKind::Solid;
  ColorFT color{};       // for Solid
  PatternParams params;  // modifiers of the pattern
  // For patterns; empty means POV-Ray's default map for the pattern (checker
  // blue/green, bozo's bands, wood's browns, grey ramp for most, ...).
  std::vector<PigmentMapEntry> map;
  Transform transform;  // pattern space to world space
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

  bool reflects() const {
    return max_component(reflection_max) > 0.0 || max_component(reflection_min) > 0.0;
  }
};

struct InteriorDesc {
  double ior = 1.0;
  double fade_distance = 0.0;  // 0 = no absorption
  double fade_power = 0.0;
  Color fade_color{0.0};
  SourceLoc loc;
};

// A POV-Ray normal perturbation (`normal { pattern [bump_size] ... }`).
// Bumps, dents, wrinkles, ripples and waves have their own perturbation
// functions; every other pattern perturbs by the slope of its value sampled
// at four points `accuracy` apart (through `slope_map` when given). With a
// `normal_map` (or a block pattern's listed normals) the pattern picks and
// blends the entries' perturbed normals instead.
struct NormalDesc;

struct NormalMapEntry {
  double value = 0.0;
  std::shared_ptr<NormalDesc> normal;
};

struct SlopeMapEntry {
  double value = 0.0;
  double height = 0.0;
  double slope = 0.0;
};

struct NormalDesc {
  PatternKind pattern = PatternKind::Bumps;
  PatternParams params;
  double amount = 0.5;     // bump_size (POV-Ray's default 0.5)
  double accuracy = 0.02;  // sample spacing of slope normals
  bool no_bump_scale = false;
  std::vector<NormalMapEntry> map;
  std::vector<SlopeMapEntry> slope_map;
  Transform transform;  // pattern space to world space
  SourceLoc loc;
};

// One texture of a layered or patterned POV-Ray texture. Plain (pattern
// Solid): pigment, finish and optional normal. Patterned (texture_map or a
// block pattern of textures): the pattern picks and blends the entries, each a
// stack of plain layers (or one patterned texture), evaluated at the point in
// this texture's pattern space.
struct TextureDesc;

struct TextureMapEntry {
  double value = 0.0;
  std::vector<TextureDesc> layers;  // bottom first
};

struct TextureDesc {
  PigmentDesc pigment = PigmentDesc::solid(Color(0.0));
  FinishDesc finish;
  std::shared_ptr<NormalDesc> normal;  // null: the surface normal as is
  PatternKind pattern = PatternKind::Solid;
  PatternParams params;
  Transform transform;  // patterned only
  std::vector<TextureMapEntry> map;
  SourceLoc loc;
};

// One material: a POV-Ray texture (pigment + finish + normal) and an
// interior. When `layers` is non-empty it is the whole texture (layers bottom
// first, or a single patterned texture) and pigment/finish/normal are unused.
// A physically based material (glTF) sets `pbr`; the POV-Ray texture fields
// are then unused by the path tracer (the Whitted integrator shades it with
// an approximation built by the scene builder).
struct MaterialDesc {
  std::string name;
  PigmentDesc pigment = PigmentDesc::solid(Color(0.0));  // POV-Ray's default pigment is black
  FinishDesc finish;
  std::shared_ptr<NormalDesc> normal;
  std::vector<TextureDesc> layers;
  InteriorDesc interior;
  std::shared_ptr<const PbrMaterialDesc> pbr;
  SourceLoc loc;
};

// The material's texture as layers, bottom first (one plain layer when
// `layers` is empty).
std::vector<TextureDesc> texture_layers(const MaterialDesc& m);

// A POV-Ray texture that shows a physically based material under the
// Whitted integrator: base colour as pigment, diffuse by (1 - metallic),
// mirror reflection for smooth metals and emission; an approximation.
MaterialDesc whitted_stand_in(const PbrMaterialDesc& p);

// Moves a material's texture by `t` (applied after its current transforms):
// pigments, normals and the patterns of patterned textures (whose entries
// follow through the pattern space). Shared sub-descriptions are copied
// before they change.
void transform_material(MaterialDesc& m, const Transform& t);
void transform_normal(std::shared_ptr<NormalDesc>& n, const Transform& t);
void transform_texture(TextureDesc& tex, const Transform& t);

// Calls `f` on the pattern parameters of every pattern in the material
// (pigments, pigment maps, normals, normal maps, texture patterns and
// entries), copying shared parts first.
void for_each_pattern_params(MaterialDesc& m, const std::function<void(PatternParams&)>& f);

}  // namespace lucent
