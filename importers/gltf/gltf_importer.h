// The glTF 2.0 importer: reads a .gltf (with external .bin and images), a
// .glb or a file of data: URIs into the neutral SceneDesc, with glTF
// metallic-roughness materials (MaterialDesc::pbr), image textures, cameras,
// KHR_lights_punctual lights and an environment.
//
// Scene graph: each node's TRS or matrix is composed down the hierarchy; one
// glTF mesh becomes one MeshDesc (its triangle primitives concatenated, the
// material per triangle), placed by one ObjectDesc {MeshRefDesc} per node
// that uses it. Only the meshes the chosen scene uses are converted.
//
// Light units. Lucent's units are Cycles' (core/desc/pbr_desc.h). glTF gives
// point and spot intensity in candela and directional illuminance in lux.
// Blender 3.4's exporter (io_scene_gltf2, lighting mode "SPEC", the default)
// writes a point or spot light of P watts as P / (4 pi) * 683 cd
// (PBR_WATTS_TO_LUMENS = 683) and a sun of S W/m^2 as S * 683 lux. Cycles
// gives a point light of P watts a radiant intensity of P / (4 pi) W/sr, and
// a sun of strength S an irradiance of S W/m^2. So the importer divides by
// 683: intensity [W/sr] = candela / 683, irradiance [W/m^2] = lux / 683, times
// the light's colour. The exporter writes no light radius, so radius is 0.
// `range` is ignored (Cycles has no cut-off either).
//
// Environment: --env FILE (an equirectangular .hdr/.exr) and/or --env-color
// give one; otherwise a scene without punctual lights gets a constant white
// environment (radiance 1), as glTF viewers light such scenes, and a scene
// with lights gets none. --env-strength scales whichever is used.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/desc/scene_desc.h"

namespace lucent {

// glTF's photometric-to-radiometric factor used by Blender's exporter.
constexpr double kGltfWattsToLumens = 683.0;

struct GltfOptions {
  int scene = -1;  // --gltf-scene N; -1: the file's `scene`, else scene 0
  int camera =
      -1;  // --camera N (index into `cameras`); -1: the first camera a node of the scene places
  std::string env_file;            // --env FILE: equirectangular image (linear)
  std::optional<Color> env_color;  // --env-color R,G,B
  double env_strength = 1.0;       // --env-strength S
  // The render's size, for a perspective camera without aspectRatio.
  int image_width = 320, image_height = 240;
  // When set, the only folder the importer reads from: buffers and images
  // outside it (a "../" or absolute URI) are refused.
  std::string sandbox_dir;
  // Warnings (points/lines skipped, tinygltf's warnings, ...) are appended
  // here when set, else printed to stderr.
  std::vector<std::string>* warnings = nullptr;
};

// Throws lucent::Error "<file>: <json path>: <message>" on bad input.
SceneDesc load_gltf_scene(const std::string& path, const GltfOptions& opts = {});

// True for the extensions load_gltf_scene handles (.gltf, .glb; case ignored).
bool is_gltf_path(const std::string& path);

}  // namespace lucent
