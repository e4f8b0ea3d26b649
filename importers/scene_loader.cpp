// The importer registry of scene_loader.h: a table from file extensions to
// importers.
#include "importers/scene_loader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/base/error.h"

namespace lucent {

namespace {

struct Importer {
  SceneFormat format;
  const char* name;                     // for messages
  std::vector<const char*> extensions;  // lower case, with the dot
  SceneDesc (*load)(const std::string& path, const LoadOptions& options);
};

const std::vector<Importer>& importers() {
  static const std::vector<Importer> table = {
      {SceneFormat::PovRay,
       "POV-Ray .pov",
       {".pov"},
       [](const std::string& p, const LoadOptions& o) { return load_pov_scene(p, o.pov); }},
      {SceneFormat::Gltf,
       "glTF .gltf/.glb",
       {".gltf", ".glb"},
       [](const std::string& p, const LoadOptions& o) { return load_gltf_scene(p, o.gltf); }},
  };
  return table;
}

const Importer* importer_for(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  for (const Importer& i : importers())
    for (const char* e : i.extensions)
      if (ext == e) return &i;
  return nullptr;
}

}  // namespace

SceneFormat scene_format(const std::string& path) {
  const Importer* i = importer_for(path);
  return i ? i->format : SceneFormat::Unknown;
}

std::string loadable_formats() {
  std::string s;
  const auto& all = importers();
  for (size_t k = 0; k < all.size(); ++k) s += (k == 0 ? "" : " and ") + std::string(all[k].name);
  return s + " scenes";
}

SceneDesc load_scene(const std::string& path, const LoadOptions& options) {
  const Importer* i = importer_for(path);
  if (!i)
    throw Error("cannot load '" + path + "': no importer for this file type (" +
                loadable_formats() + ")");
  return i->load(path, options);
}

}  // namespace lucent
