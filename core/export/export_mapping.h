// The nearest physically based reading of POV-Ray materials and lights, for a
// host application's importer (lucent_scene_export). POV-Ray's finish model
// and its unit-less light colours have no exact physical equivalent, so each
// mapping says what it approximated.
//
// Materials: base colour = the pigment's colour (a patterned pigment: the
// average of its map's colours); metallic = finish metallic (or, for an
// untinted mirror, the reflection amount); roughness from the highlight:
// Phong exponent p (phong_size) -> GGX alpha^2 = 2 / (p + 2), POV's specular
// roughness r -> p = 1 / r, perceptual roughness = sqrt(alpha); a reflecting
// surface is sharp (roughness 0); no highlight: roughness 1 and no dielectric
// specular layer. filter + transmit with an ior > 1: transmission; without
// refraction: alpha (BLEND). ambient > 0.3 (POV-Ray's glow idiom) or
// finish emission: emission = pigment * ambient + emission.
//
// Lights: POV-Ray's light colour c lights a surface facing it with c * diffuse
// * pigment at any distance (no falloff unless fade_distance is given). A
// physical point light of intensity I gives a Lambertian surface of albedo
// rho the radiance rho * I / (pi d^2), so the light is matched at one
// reference distance d (the light's distance to the centre of the exported
// geometry): I = c * 0.6 * pi * d^2 * fade(d), 0.6 being POV-Ray's default
// diffuse and fade(d) = 2 / (1 + (d / fade_distance)^fade_power) when given.
// Parallel lights: irradiance E = c * 0.6 * pi. Spots: POV-Ray's radius and
// falloff half-angles become the inner and outer cone. Area lights: a sphere
// light of radius half the larger axis.
#pragma once

#include <string>
#include <vector>

#include "core/desc/scene_desc.h"

namespace lucent {

struct MappedMaterial {
  PbrMaterialDesc pbr;              // textures unset
  bool exact = true;                // false: see notes
  std::vector<std::string> notes;   // what was approximated
};

// POV-Ray's default diffuse: the light conversion's reference albedo scale.
constexpr double kPovDefaultDiffuse = 0.6;
// Ambient above this is read as a glowing surface (emission).
constexpr double kAmbientAsEmission = 0.3;

// The nearest physically based material of `m` (a glTF material's pbr is
// copied; its textures are dropped with a note).
MappedMaterial map_material(const MaterialDesc& m, const GlobalSettings& globals);

// A POV-Ray light as a physical one (see the top of this file); `reference_distance`
// is d. Notes go to `notes`.
PhysicalLightDesc map_light(const LightDesc& l, double reference_distance, std::vector<std::string>& notes);

// The average colour (with filter and transmit) of a pigment; `patterned` is
// set when it is not a solid colour.
ColorFT average_pigment(const PigmentDesc& p, bool& patterned);

}  // namespace lucent
