// libFuzzer target: the glTF 2.0 importer (lucent::load_gltf_scene) and the
// scene build that decodes its images. An input that starts with the GLB
// magic "glTF" is written as scene.glb, any other as scene.gltf, in a
// per-process temporary folder; GltfOptions::sandbox_dir confines external
// URIs (buffers, images) to that folder. Nothing is rendered.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/base/error.h"
#include "core/scene/scene.h"
#include "importers/gltf/gltf_importer.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lucent::fuzz::clear_sandbox();
  bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  std::string path = lucent::fuzz::write_input(glb ? "scene.glb" : "scene.gltf", data, size);
  std::vector<std::string> warnings;
  lucent::GltfOptions opts;
  opts.sandbox_dir = lucent::fuzz::sandbox();
  opts.warnings = &warnings;
  opts.image_width = 8;
  opts.image_height = 8;
  try {
    lucent::SceneDesc desc = lucent::load_gltf_scene(path, opts);
    // Building the render-ready scene decodes the images and checks the
    // meshes; a SceneDesc the importer accepted must build or fail cleanly.
    auto scene = lucent::Scene::build(desc);
    (void)scene;
  } catch (const lucent::Error&) {
    // A clear error is the expected outcome; any other exception is a finding.
  }
  return 0;
}
