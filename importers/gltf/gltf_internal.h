// Internal pieces of the glTF importer shared by its source files: the
// loading context (the parsed tinygltf model, the file, errors with JSON
// paths), bounds-checked accessor reading, mesh, material and scene-graph
// conversion. Not part of the importer's public interface.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "core/base/error.h"
#include "core/desc/scene_desc.h"
#include "core/image/decoded_image.h"
#include "importers/gltf/gltf_importer.h"

namespace lucent::gltf {

struct Context {
  const tinygltf::Model& model;
  std::string file;
  const GltfOptions& opts;

  void warn(const std::string& message) const;
  // Throws Error "<file>: <json_path>: <message>".
  [[noreturn]] void fail(const std::string& json_path, const std::string& message) const;
  SourceLoc loc() const { return SourceLoc{file, 0, 0}; }
};

// "name[i]".
inline std::string at(const std::string& name, size_t i) {
  return name + "[" + std::to_string(i) + "]";
}

// Numbers from the JSON (a literal like 1e400 reads as infinity) must be
// finite: NaN or infinity is an error naming `path` and the index.
inline void require_finite(const Context& ctx, const std::string& path,
                           const std::vector<double>& values) {
  for (size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      ctx.fail(path, "number " + std::to_string(i) + " is not finite (NaN or infinity)");
}

// ---- Accessors (gltf_accessor.cpp) ----------------------------------------
// An accessor's elements as doubles, `components` per element (SCALAR 1,
// VEC2..VEC4 2..4, MAT2..MAT4 4/9/16), normalized integers mapped to [0, 1]
// or [-1, 1] as glTF says, sparse substitutions applied.
struct AccessorData {
  int components = 0;
  size_t count = 0;
  int component_type = 0;
  bool normalized = false;
  std::vector<double> values;  // count * components

  double at(size_t element, int component) const {
    return values[element * size_t(components) + size_t(component)];
  }
};

// Reads accessor `index`, every byte it touches checked against its
// bufferView and buffer; `path` names where the accessor was referenced
// (e.g. "meshes[0].primitives[1].attributes.POSITION").
AccessorData read_accessor(const Context& ctx, int index, const std::string& path);

// Index buffers: SCALAR unsigned byte/short/int, each < vertex_count.
std::vector<uint32_t> read_indices(const Context& ctx, int index, const std::string& path,
                                   size_t vertex_count);

// ---- Materials and images (gltf_materials.cpp) -------------------------------
// Converts glTF materials into SceneDesc materials on demand, and the images
// their textures use (decoded from the bytes tinygltf kept).
class MaterialTable {
 public:
  MaterialTable(const Context& ctx, SceneDesc& out) : ctx_(ctx), out_(out) {}
  // The SceneDesc material of glTF material `index` (-1: glTF's default
  // material); `path` names the reference for errors.
  int material(int index, const std::string& path);
  // The glTF material's normal texture uv set, or -1 when it has none.
  int normal_texcoord(int index) const;

 private:
  TextureRef texture(const tinygltf::TextureInfo& info, const std::string& path);
  TextureRef texture_ref(int texture, int texcoord, const tinygltf::ExtensionMap& ext,
                         const std::string& path);
  int image(int index, const std::string& path);

  const Context& ctx_;
  SceneDesc& out_;
  std::vector<int> materials_;  // glTF index -> SceneDesc index (-2: not yet)
  int default_material_ = -1;
  std::vector<int> images_;  // glTF image index -> SceneDesc image (-2: not yet)
};

// Decodes an encoded image (PNG with libpng; JPEG, ... with the OpenImageIO plugin),
// values as stored. `name` is for messages and ImageDesc::name.
ImageDesc decode_image(const std::vector<unsigned char>& bytes, const std::string& mime_type,
                       const std::string& name);

// A decoded image's values taken over in their own precision (8-bit ones
// decoded with keep_bytes, or widened: both become bytes again).
ImagePixels stored_pixels(DecodedImage&& decoded);

// ---- Meshes (gltf_mesh.cpp) --------------------------------------------------
// Converts glTF mesh `index` into a MeshDesc (not yet added). Points and
// lines are skipped with a warning; a mesh may come back with no triangles.
MeshDesc convert_mesh(const Context& ctx, int index, MaterialTable& materials);

// Lengyel's per-vertex tangents for the triangles of `mesh` whose vertices
// lie in [first_vertex, end_vertex), from uv set `uv_set` (0 or 1). Writes
// mesh.tangents (resized to the vertex count as needed).
void generate_tangents(MeshDesc& mesh, size_t first_vertex, size_t end_vertex, size_t first_index,
                       size_t end_index, int uv_set);

// ---- Scene graph, cameras and lights (gltf_scene.cpp) -----------------------
void convert_scene(const Context& ctx, SceneDesc& out);

// glTF node's local transform (matrix or T * R * S).
Mat4 node_matrix(const Context& ctx, int node);

}  // namespace lucent::gltf
