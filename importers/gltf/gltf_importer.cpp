// load_gltf_scene: parses the file with tinygltf (text or binary, told apart
// by the GLB magic), keeps images encoded for core/image/decoded_image.h, refuses
// unsupported required extensions (Draco among them) by name, then converts
// the chosen scene (gltf_scene.cpp).
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/base/input_files.h"
#include "importers/gltf/gltf_internal.h"

namespace lucent {

namespace gltf {

void Context::warn(const std::string& message) const {
  std::string text = file + ": warning: " + message;
  if (opts.warnings)
    opts.warnings->push_back(text);
  else
    std::fprintf(stderr, "%s\n", text.c_str());
}

void Context::fail(const std::string& json_path, const std::string& message) const {
  throw Error(loc(), json_path + ": " + message);
}

namespace {

// tinygltf's image callback: keep the encoded bytes; decode_image (libpng or the OpenImageIO plugin) decodes
// the images a material uses later.
bool keep_encoded(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                  const unsigned char* bytes, int size, void*) {
  if (size > 0) image->image.assign(bytes, bytes + size);
  image->width = image->height = image->component = -1;
  image->as_is = true;
  return true;
}

const char* const kSupported[] = {"KHR_materials_transmission", "KHR_materials_ior",
                                  "KHR_materials_volume",       "KHR_materials_emissive_strength",
                                  "KHR_texture_transform",      "KHR_mesh_quantization",
                                  "KHR_lights_punctual"};

bool supported(const std::string& ext) {
  return std::find(std::begin(kSupported), std::end(kSupported), ext) != std::end(kSupported);
}

std::string not_supported(const std::string& ext) {
  if (ext == "KHR_draco_mesh_compression")
    return "extension 'KHR_draco_mesh_compression' (Draco-compressed meshes) is not supported; "
           "re-export the file without Draco compression";
  if (ext == "EXT_meshopt_compression" || ext == "KHR_meshopt_compression")
    return "extension '" + ext + "' (meshopt-compressed buffers) is not supported";
  return "extension '" + ext + "' is required by the file but not supported";
}

bool is_glb(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {0, 0, 0, 0};
  in.read(magic, 4);
  return in.gcount() == 4 && magic[0] == 'g' && magic[1] == 'l' && magic[2] == 'T' &&
         magic[3] == 'F';
}

// The file's extensionsRequired, read with a JSON parser of our own: used
// when tinygltf refuses a file, which it does for Draco files before the
// extension can be named (their accessors have no bufferView).
std::vector<std::string> required_extensions(const std::string& path, bool binary) {
  std::vector<std::string> out;
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (binary) {  // header (12 bytes), then the JSON chunk: length, type, data
    if (text.size() < 20) return out;
    uint32_t len = 0;
    std::memcpy(&len, text.data() + 12, 4);
    if (len > text.size() - 20) return out;
    text = text.substr(20, len);
  }
  nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_object() && doc.contains("extensionsRequired") && doc["extensionsRequired"].is_array())
    for (const auto& e : doc["extensionsRequired"])
      if (e.is_string()) out.push_back(e.get<std::string>());
  return out;
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace
}  // namespace gltf

bool is_gltf_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".gltf" || ext == ".glb";
}

SceneDesc load_gltf_scene(const std::string& path, const GltfOptions& opts) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw Error("cannot open glTF file '" + path + "': no such file");
  if (std::filesystem::is_directory(path, ec))
    throw Error("cannot open glTF file '" + path + "': is a directory");
  if (opts.image_width <= 0 || opts.image_height <= 0)
    throw Error("load_gltf_scene: the image size must be positive");

  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(gltf::keep_encoded, nullptr);
  std::string err, warn;
  bool binary = gltf::is_glb(path);
  bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                   : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  SourceLoc loc{path, 0, 0};
  if (!ok) {
    std::vector<std::string> required = gltf::required_extensions(path, binary);
    for (size_t i = 0; i < required.size(); ++i)
      if (!gltf::supported(required[i]))
        throw Error(loc,
                    gltf::at("extensionsRequired", i) + ": " + gltf::not_supported(required[i]));
    std::string msg = gltf::trim(err.empty() ? warn : err);
    throw Error(loc, "cannot load glTF: " + (msg.empty() ? std::string("tinygltf failed") : msg));
  }
  // The files read besides this one (so that no output is written over them).
  record_input_file(path);
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  for (const tinygltf::Buffer& b : model.buffers)
    if (!b.uri.empty() && b.uri.rfind("data:", 0) != 0) record_input_file((dir / b.uri).string());
  for (const tinygltf::Image& im : model.images)
    if (!im.uri.empty() && im.uri.rfind("data:", 0) != 0) record_input_file((dir / im.uri).string());
  gltf::Context ctx{model, path, opts};
  if (!warn.empty()) ctx.warn("tinygltf: " + gltf::trim(warn));
  for (size_t i = 0; i < model.extensionsRequired.size(); ++i)
    if (!gltf::supported(model.extensionsRequired[i]))
      ctx.fail(gltf::at("extensionsRequired", i), gltf::not_supported(model.extensionsRequired[i]));
  for (const std::string& e : model.extensionsUsed)
    if (!gltf::supported(e) &&
        std::find(model.extensionsRequired.begin(), model.extensionsRequired.end(), e) ==
            model.extensionsRequired.end())
      ctx.warn("extension '" + e + "' is not supported and is ignored");

  SceneDesc out;
  out.source = path;
  gltf::convert_scene(ctx, out);
  return out;
}

}  // namespace lucent
