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

// Deeper JSON is refused: no glTF needs it, and tinygltf converts values recursively.
constexpr size_t kMaxJsonDepth = 512;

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

// How deeply the JSON text nests arrays and objects (strings skipped).
size_t json_depth(const std::string& text) {
  size_t depth = 0, deepest = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

// Checks what tinygltf does not before it parses: a GLB's version, and JSON
// nesting deep enough to overflow the stack in tinygltf's recursive
// conversion of `extras` and `extensions` values.
void check_container(const std::string& path, bool binary, const SourceLoc& loc) {
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (binary && text.size() >= 12) {
    uint32_t version = 0;
    std::memcpy(&version, text.data() + 4, 4);
    if (version != 2)
      throw Error(loc, "GLB version " + std::to_string(version) + " is not supported (only 2)");
  }
  if (binary) {  // only the JSON chunk: the BIN chunk's bytes are no JSON
    uint32_t len = 0;
    if (text.size() >= 20) std::memcpy(&len, text.data() + 12, 4);
    text = text.size() >= 20 && len <= text.size() - 20 ? text.substr(20, len) : std::string();
  }
  if (json_depth(text) > kMaxJsonDepth)
    throw Error(loc, "the JSON nests arrays and objects more than " +
                         std::to_string(kMaxJsonDepth) + " levels deep");
}

// tinygltf's file callbacks: every file it reads (the glTF itself, .bin
// buffers, images) must be a regular file (never a device or a FIFO, which
// would block or never end) and, with GltfOptions::sandbox_dir, lie inside
// that folder; it never writes.
bool may_read(const std::string& path, void* user) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  const std::string* sandbox = static_cast<const std::string*>(user);
  if (sandbox->empty()) return true;
  namespace fs = std::filesystem;
  fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  fs::path root = fs::weakly_canonical(fs::absolute(*sandbox, ec), ec);
  fs::path rel = p.lexically_relative(root);
  return !ec && !rel.empty() && *rel.begin() != ".." && !rel.is_absolute();
}

bool file_exists(const std::string& path, void* user) { return may_read(path, user); }

std::string expand_path(const std::string& path, void*) { return path; }

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void* user) {
  if (!may_read(path, user)) {
    if (err) *err += "refusing to read '" + path + "': not a regular file in the allowed folder\n";
    return false;
  }
  return tinygltf::ReadWholeFile(out, err, path, nullptr);
}

bool write_whole_file(std::string* err, const std::string& path, const std::vector<unsigned char>&,
                      void*) {
  if (err) *err += "refusing to write '" + path + "'\n";
  return false;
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
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error("cannot open glTF file '" + path + "': not a regular file");
  if (opts.image_width <= 0 || opts.image_height <= 0)
    throw Error("load_gltf_scene: the image size must be positive");

  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(gltf::keep_encoded, nullptr);
  std::string sandbox = opts.sandbox_dir;
  loader.SetFsCallbacks({gltf::file_exists, gltf::expand_path, gltf::read_whole_file,
                         gltf::write_whole_file, &sandbox});
  std::string err, warn;
  bool binary = gltf::is_glb(path);
  gltf::check_container(path, binary, SourceLoc{path, 0, 0});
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
  if (model.asset.version.empty() || model.asset.version[0] != '2' ||
      (model.asset.version.size() > 1 && model.asset.version[1] != '.'))
    ctx.fail("asset.version",
             "glTF version '" + model.asset.version + "' is not supported (only 2.x)");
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
