// Bad glTF input gives an Error with the JSON path, never an out-of-bounds
// read: every accessor, bufferView, buffer, index, sparse and reference
// range, plus unsupported required extensions (Draco) and malformed files.
#include "tests/gltf/gltf_test_util.h"

namespace lucent::gltf_test {
namespace {

// Loads `doc` and returns the error text ("" when it loaded).
std::string error_of(const json& doc, GltfOptions o = {}) {
  std::vector<std::string> w;
  o.warnings = &w;
  try {
    load_gltf_scene(write_gltf(doc), o);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

json doc_with(const std::function<void(json&)>& edit) {
  Bin bin;
  json doc = with_buffer(triangle_doc(bin), bin);
  edit(doc);
  return doc;
}

void expect_error(const json& doc, const std::string& part) {
  std::string e = error_of(doc);
  EXPECT_NE(e.find(part), std::string::npos) << "error was: '" << e << "'";
}

TEST(GltfErrors, TheValidDocumentLoads) {
  EXPECT_EQ(error_of(doc_with([](json&) {})), "");
}

TEST(GltfErrors, AccessorPastItsBufferView) {
  expect_error(doc_with([](json& d) { d["accessors"][0]["count"] = 80; }),
               "meshes[0].primitives[0].attributes.POSITION: accessor 0 reads bytes 0..960 of "
               "bufferView 0 (size 36)");
  expect_error(doc_with([](json& d) { d["accessors"][0]["byteOffset"] = 4; }),
               "accessor 0 reads bytes 4..40 of bufferView 0 (size 36)");
  expect_error(doc_with([](json& d) { d["bufferViews"][0]["byteStride"] = 16; }),
               "accessor 0 reads bytes 0..44 of bufferView 0 (size 36)");
  expect_error(doc_with([](json& d) { d["accessors"][0]["count"] = 4611686018427387904ull; }),
               "accessor 0 reads bytes 0..");
}

TEST(GltfErrors, BufferViewPastItsBuffer) {
  std::string e = error_of(doc_with([](json& d) { d["bufferViews"][0]["byteOffset"] = 8; }));
  // tinygltf or the importer may catch it; either way it names the view.
  EXPECT_NE(e.find("bufferView"), std::string::npos) << e;
}

TEST(GltfErrors, MissingReferences) {
  expect_error(
      doc_with([](json& d) { d["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 5; }),
      "attributes.POSITION: accessor 5 does not exist");
  expect_error(doc_with([](json& d) { d["accessors"][0]["bufferView"] = 3; }),
               "bufferView 3 does not exist");
  expect_error(doc_with([](json& d) { d["nodes"][0]["mesh"] = 2; }),
               "nodes[0].mesh: mesh 2 does not exist");
  expect_error(doc_with([](json& d) { d["scenes"][0]["nodes"] = {4}; }), "node 4 does not exist");
  expect_error(doc_with([](json& d) { d["meshes"][0]["primitives"][0]["material"] = 1; }),
               "primitives[0].material: material 1 does not exist");
  expect_error(
      doc_with([](json& d) {
        d["materials"] =
            json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 3}}}}}}});
        d["meshes"][0]["primitives"][0]["material"] = 0;
      }),
      "materials[0].pbrMetallicRoughness.baseColorTexture.index: texture 3 does not exist");
  expect_error(doc_with([](json& d) {
                 d["textures"] = json::array({{{"source", 2}}});
                 d["materials"] = json::array({{{"emissiveTexture", {{"index", 0}}}}});
                 d["meshes"][0]["primitives"][0]["material"] = 0;
               }),
               "textures[0].source: image 2 does not exist");
  expect_error(
      doc_with([](json& d) { d["meshes"][0]["primitives"][0]["attributes"].erase("POSITION"); }),
      "no POSITION");
}

TEST(GltfErrors, IndicesOutOfRange) {
  Bin bin;
  json doc = triangle_doc(bin);
  size_t off = bin.add(std::vector<uint16_t>{0, 1, 3});
  doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", off}, {"byteLength", 6}});
  doc["accessors"].push_back(
      {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}});
  doc["meshes"][0]["primitives"][0]["indices"] = 1;
  expect_error(with_buffer(doc, bin),
               "meshes[0].primitives[0].indices: index 3 (element 2) >= the vertex count 3");
  doc["accessors"][1]["componentType"] = 5122;  // signed short
  expect_error(with_buffer(doc, bin), "indices must be unsigned");
}

TEST(GltfErrors, AttributeCountsMustMatch) {
  Bin bin;
  json doc = triangle_doc(bin);
  doc["accessors"].push_back(
      {{"bufferView", 0}, {"componentType", 5126}, {"count", 2}, {"type", "VEC3"}});
  doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 1;
  expect_error(with_buffer(doc, bin), "attributes.NORMAL: has 2 elements but POSITION has 3");
}

TEST(GltfErrors, SparseOutOfRange) {
  Bin bin;
  json doc = triangle_doc(bin);
  size_t si = bin.add(std::vector<uint16_t>{1, 9});
  size_t sv = bin.add(std::vector<float>{5, 0, 0, 7, 7, 0});
  doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", si}, {"byteLength", 4}});
  doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", sv}, {"byteLength", 24}});
  doc["accessors"][0]["sparse"] = {{"count", 2},
                                   {"indices", {{"bufferView", 1}, {"componentType", 5123}}},
                                   {"values", {{"bufferView", 2}}}};
  expect_error(with_buffer(doc, bin), "sparse index 9 (entry 1) >= the accessor's count 3");
  doc["accessors"][0]["sparse"]["count"] = 3;
  expect_error(with_buffer(doc, bin), "sparse indices reads bytes 0..6 of bufferView 1 (size 4)");
  doc["accessors"][0]["sparse"]["count"] = 4;
  expect_error(with_buffer(doc, bin), "sparse count 4 exceeds the accessor's count 3");
  doc["accessors"][0]["sparse"]["count"] = 2;
  doc["accessors"][0]["sparse"]["values"]["byteOffset"] = 4;
  expect_error(with_buffer(doc, bin), "sparse values reads bytes 4..28 of bufferView 2 (size 24)");
}

TEST(GltfErrors, SparseOnlyAccessorCountIsCapped) {
  Bin bin;
  json doc = triangle_doc(bin);
  size_t si = bin.add(std::vector<uint16_t>{1, 2});
  size_t sv = bin.add(std::vector<float>{5, 0, 0, 7, 7, 0});
  doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", si}, {"byteLength", 4}});
  doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", sv}, {"byteLength", 24}});
  doc["accessors"][0].erase("bufferView");
  doc["accessors"][0]["count"] = 1ull << 40;
  doc["accessors"][0]["sparse"] = {{"count", 2},
                                   {"indices", {{"bufferView", 1}, {"componentType", 5123}}},
                                   {"values", {{"bufferView", 2}}}};
  expect_error(with_buffer(doc, bin), "too large for an accessor without a bufferView");
}

TEST(GltfErrors, GlbViewPastTheBinChunk) {
  Bin bin;
  json doc = triangle_doc(bin);
  doc["buffers"] = json::array({{{"byteLength", bin.bytes.size()}}});
  doc["bufferViews"][0]["byteLength"] = 400;
  doc["accessors"][0]["count"] = 30;
  std::filesystem::path dir = temp_dir();
  write_file(dir / "m.glb", make_glb(doc, bin.bytes));
  std::vector<std::string> w;
  try {
    load_gltf_scene((dir / "m.glb").string(), quiet_options(&w));
    FAIL() << "loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bufferView"), std::string::npos) << e.what();
  }
}

TEST(GltfErrors, NodeCycle) {
  expect_error(doc_with([](json& d) {
                 d["nodes"] = json::array({{{"children", {1}}}, {{"children", {0}}}});
               }),
               "cycle");
}

TEST(GltfErrors, NodeWithTwoParents) {
  // A node listed as the child of two nodes (or twice) could multiply the
  // scene: 60 nodes each listing the next twice would place 2^60 copies.
  expect_error(
      doc_with([](json& d) {
        d["nodes"] = json::array({{{"children", {2}}}, {{"children", {2}}}, {{"mesh", 0}}});
        d["scenes"][0]["nodes"] = {0, 1};
      }),
      "nodes[1].children[0]: node 2 is already a child of nodes[0]");
  expect_error(doc_with([](json& d) {
                 d["nodes"] = json::array({{{"children", {1}}}, {{"mesh", 0}}});
                 d["scenes"][0]["nodes"] = {0, 1};
               }),
               "scenes[0].nodes[1]: node 1 is a child of nodes[0], not a root");
}

TEST(GltfErrors, NodeHierarchyTooDeep) {
  expect_error(doc_with([](json& d) {
                 json nodes = json::array();
                 for (int i = 0; i < 1500; ++i)
                   nodes.push_back({{"children", json::array({i + 1})}});
                 nodes.push_back({{"mesh", 0}});
                 d["nodes"] = nodes;
               }),
               "nodes[256]: the node hierarchy is more than 256 levels deep");
}

TEST(GltfErrors, DracoIsNotSupported) {
  std::string e = error_of(doc_with([](json& d) {
    d["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    d["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  }));
  EXPECT_NE(e.find("extensionsRequired[0]: extension 'KHR_draco_mesh_compression'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("not supported"), std::string::npos) << e;
  std::string e2 =
      error_of(doc_with([](json& d) { d["extensionsRequired"] = {"EXT_unknown_thing"}; }));
  EXPECT_NE(e2.find("'EXT_unknown_thing' is required by the file but not supported"),
            std::string::npos)
      << e2;
}

TEST(GltfErrors, MalformedFiles) {
  std::filesystem::path dir = temp_dir();
  write_file(dir / "bad.gltf", std::string("{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [ {"));
  std::vector<std::string> w;
  try {
    load_gltf_scene((dir / "bad.gltf").string(), quiet_options(&w));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.gltf: cannot load glTF:"), std::string::npos)
        << e.what();
  }
  write_file(dir / "short.glb", std::string("glTF\x02\0\0\0", 8));
  EXPECT_THROW(load_gltf_scene((dir / "short.glb").string(), quiet_options(&w)), Error);
  EXPECT_THROW(load_gltf_scene((dir / "missing.gltf").string(), quiet_options(&w)), Error);
  Bin bin;
  json doc = triangle_doc(bin);
  doc["buffers"] = json::array({{{"byteLength", 36}, {"uri", "nowhere.bin"}}});
  write_file(dir / "nobin.gltf", doc.dump());
  EXPECT_THROW(load_gltf_scene((dir / "nobin.gltf").string(), quiet_options(&w)), Error);
}

TEST(GltfErrors, BadCameraOption) {
  GltfOptions o;
  o.camera = 0;
  EXPECT_NE(error_of(doc_with([](json&) {}), o).find("--camera 0: the file has 0 cameras"),
            std::string::npos);
}

}  // namespace
}  // namespace lucent::gltf_test
