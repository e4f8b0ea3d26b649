// The built-in scene catalogue of scene_catalog.h.
#include "apps/scene_catalog.h"

#include "apps/demo_scene.h"

namespace lucent::cli {

namespace {

std::vector<CatalogScene>& catalog() {
  static std::vector<CatalogScene> scenes = {
      {"demo", "the default scene, after Whitted (1980)", &make_demo_scene}};
  return scenes;
}

}  // namespace

const std::vector<CatalogScene>& catalog_scenes() {
  return catalog();
}

const CatalogScene* find_catalog_scene(std::string_view name) {
  for (const CatalogScene& s : catalog())
    if (s.name == name) return &s;
  return nullptr;
}

void add_catalog_scenes(const std::vector<CatalogScene>& scenes) {
  for (const CatalogScene& s : scenes) {
    bool replaced = false;
    for (CatalogScene& have : catalog())
      if (have.name == s.name) have = s, replaced = true;
    if (!replaced) catalog().push_back(s);
  }
}

}  // namespace lucent::cli
