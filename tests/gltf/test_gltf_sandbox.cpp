// Which files a glTF may make the importer read: external buffers and images
// must be regular files (a "/dev/zero" or FIFO URI would never end or block),
// and with GltfOptions::sandbox_dir (the fuzzer's confinement) they must lie
// inside that folder; "../" and absolute URIs are refused there.
#include "tests/gltf/gltf_test_util.h"

namespace lucent::gltf_test {
namespace {

namespace fs = std::filesystem;

// The triangle document with its buffer in an external file named by `uri`.
json external_buffer_doc(const std::string& uri, Bin& bin) {
  json doc = triangle_doc(bin);
  doc["buffers"] = json::array({{{"byteLength", bin.bytes.size()}, {"uri", uri}}});
  return doc;
}

std::string error_of(const std::string& path, const GltfOptions& o) {
  try {
    load_gltf_scene(path, o);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(GltfSandbox, ExternalBufferBesideTheFileLoads) {
  Bin bin;
  json doc = external_buffer_doc("tri.bin", bin);
  std::string path = write_gltf(doc);
  write_file(fs::path(path).parent_path() / "tri.bin", bin.bytes);
  std::vector<std::string> w;
  GltfOptions o = quiet_options(&w);
  o.sandbox_dir = fs::path(path).parent_path().string();
  EXPECT_EQ(error_of(path, o), "");
}

TEST(GltfSandbox, BufferOutsideTheSandboxIsRefused) {
  Bin bin;
  json doc = external_buffer_doc("../tri.bin", bin);
  fs::path dir = temp_dir();
  fs::create_directories(dir / "inner");
  write_file(dir / "tri.bin", bin.bytes);
  fs::path path = dir / "inner" / "scene.gltf";
  write_file(path, doc.dump());
  std::vector<std::string> w;
  GltfOptions o = quiet_options(&w);
  EXPECT_EQ(error_of(path.string(), o), "");  // without a sandbox "../" is allowed
  o.sandbox_dir = (dir / "inner").string();
  std::string err = error_of(path.string(), o);
  EXPECT_NE(err.find("scene.gltf: cannot load glTF"), std::string::npos) << err;
  EXPECT_NE(err.find("tri.bin"), std::string::npos) << err;
}

TEST(GltfSandbox, DeviceUriIsRefused) {
  Bin bin;
  json doc = external_buffer_doc("../../../../../../../../dev/zero", bin);
  std::vector<std::string> w;
  std::string err = error_of(write_gltf(doc), quiet_options(&w));
  EXPECT_NE(err.find("cannot load glTF"), std::string::npos) << err;
}

TEST(GltfSandbox, TheGltfItselfMustBeARegularFile) {
  std::vector<std::string> w;
  std::string err = error_of("/dev/null", quiet_options(&w));
  EXPECT_NE(err.find("not a regular file"), std::string::npos) << err;
}

}  // namespace
}  // namespace lucent::gltf_test
