// The importer registry: one load_scene() that picks the importer for a file
// by its type (POV-Ray SDL, glTF 2.0), for the command line and the C ABI
// alike. A new importer adds one entry to the table in scene_loader.cpp.
#pragma once

#include <string>
#include <vector>

#include "core/desc/scene_desc.h"
#include "importers/gltf/gltf_importer.h"
#include "importers/pov/pov_importer.h"

namespace lucent {

enum class SceneFormat { Unknown, PovRay, Gltf };

// Options for every importer; each reads its own.
struct LoadOptions {
  PovOptions pov;
  GltfOptions gltf;
};

// The format of `path` from its extension (case ignored): .pov is POV-Ray
// SDL, .gltf and .glb are glTF.
SceneFormat scene_format(const std::string& path);

// "POV-Ray .pov and glTF .gltf/.glb scenes": what the registry can load, for
// messages.
std::string loadable_formats();

// Loads `path` with the importer for its format. Throws lucent::Error
// "cannot load '<path>': no importer for this file type (...)" for an
// unknown type, and whatever the importer throws for bad content
// (locations included).
SceneDesc load_scene(const std::string& path, const LoadOptions& options);

}  // namespace lucent
