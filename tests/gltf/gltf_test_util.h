// Helpers for the glTF tests: a binary buffer builder, base64 data URIs,
// .gltf/.glb writers into a per-test temporary folder, and a minimal valid
// document to start from. The tests make every file they read.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "importers/gltf/gltf_importer.h"

namespace lucent::gltf_test {

using nlohmann::json;

// Little-endian bytes appended with 4-byte alignment.
struct Bin {
  std::vector<unsigned char> bytes;

  template <class T>
  size_t add(const std::vector<T>& v) {
    while (bytes.size() % 4) bytes.push_back(0);
    size_t off = bytes.size();
    bytes.resize(off + v.size() * sizeof(T));
    if (!v.empty()) std::memcpy(bytes.data() + off, v.data(), v.size() * sizeof(T));
    return off;
  }
};

inline std::string base64(const std::vector<unsigned char>& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    uint32_t v = uint32_t(in[i]) << 16 | uint32_t(in[i + 1]) << 8 | in[i + 2];
    for (int s = 18; s >= 0; s -= 6) out += k[(v >> s) & 63];
  }
  if (i + 1 == in.size()) {
    uint32_t v = uint32_t(in[i]) << 16;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == in.size()) {
    uint32_t v = uint32_t(in[i]) << 16 | uint32_t(in[i + 1]) << 8;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += k[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

inline std::string data_uri(const std::vector<unsigned char>& b,
                            const std::string& mime = "application/octet-stream") {
  return "data:" + mime + ";base64," + base64(b);
}

// A fresh folder under the system temp dir, named after the running test.
inline std::filesystem::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path d =
      std::filesystem::temp_directory_path() /
      (std::string("lucent_gltf_") + info->test_suite_name() + "_" + info->name());
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline void write_file(const std::filesystem::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary);
  out << s;
}

inline void write_file(const std::filesystem::path& p, const std::vector<unsigned char>& b) {
  std::ofstream out(p, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

// A document whose one buffer is `bin`, embedded as a data: URI.
inline json with_buffer(json doc, const Bin& bin) {
  doc["buffers"] = json::array({{{"byteLength", bin.bytes.size()}, {"uri", data_uri(bin.bytes)}}});
  return doc;
}

inline json base_doc() {
  return {{"asset", {{"version", "2.0"}}}};
}

// Writes `doc` as name.gltf in a fresh temp folder and loads it.
inline std::string write_gltf(const json& doc, const std::string& name = "scene.gltf") {
  std::filesystem::path p = temp_dir() / name;
  write_file(p, doc.dump());
  return p.string();
}

// A GLB: header, JSON chunk (space padded), BIN chunk (zero padded).
inline std::vector<unsigned char> make_glb(const json& doc, const std::vector<unsigned char>& bin) {
  std::string js = doc.dump();
  while (js.size() % 4) js += ' ';
  std::vector<unsigned char> b = bin;
  while (b.size() % 4) b.push_back(0);
  std::vector<unsigned char> out;
  auto u32 = [&out](uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back((unsigned char)(v >> (8 * i)));
  };
  uint32_t total = 12 + 8 + uint32_t(js.size()) + (b.empty() ? 0 : 8 + uint32_t(b.size()));
  out.insert(out.end(), {'g', 'l', 'T', 'F'});
  u32(2);
  u32(total);
  u32(uint32_t(js.size()));
  u32(0x4E4F534A);  // JSON
  out.insert(out.end(), js.begin(), js.end());
  if (!b.empty()) {
    u32(uint32_t(b.size()));
    u32(0x004E4942);  // BIN
    out.insert(out.end(), b.begin(), b.end());
  }
  return out;
}

// One triangle mesh (positions only) in a document, nodes placing it.
inline json triangle_doc(Bin& bin) {
  std::vector<float> pos = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  size_t off = bin.add(pos);
  json doc = base_doc();
  doc["bufferViews"] = json::array({{{"buffer", 0}, {"byteOffset", off}, {"byteLength", 36}}});
  doc["accessors"] = json::array({{{"bufferView", 0},
                                   {"componentType", 5126},
                                   {"count", 3},
                                   {"type", "VEC3"},
                                   {"min", {0, 0, 0}},
                                   {"max", {1, 1, 0}}}});
  doc["meshes"] =
      json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}}})}}});
  doc["nodes"] = json::array({{{"mesh", 0}}});
  doc["scenes"] = json::array({{{"nodes", {0}}}});
  doc["scene"] = 0;
  return doc;
}

inline GltfOptions quiet_options(std::vector<std::string>* warnings) {
  GltfOptions o;
  o.warnings = warnings;
  return o;
}

}  // namespace lucent::gltf_test
