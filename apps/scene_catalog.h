// The scenes that `lucent render --demo / --builtin NAME / --list-builtins`
// know, built in code rather than read from a file. The shipped `lucent`
// holds only the demo scene; `lucent-ref` (reference/, built with the tests
// and used by the report tool) adds the C++ twins of the reference scenes.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/desc/scene_desc.h"

namespace lucent::cli {

struct CatalogScene {
  std::string name;
  std::string description;  // one line
  SceneDesc (*build)();
};

// The demo scene first, then whatever add_catalog_scenes() added.
const std::vector<CatalogScene>& catalog_scenes();
const CatalogScene* find_catalog_scene(std::string_view name);

// Adds scenes (a name already there is replaced). Call before run_cli().
void add_catalog_scenes(const std::vector<CatalogScene>& scenes);

}  // namespace lucent::cli
