// glTF mesh import: component types, normalized integers, byteStride,
// sparse accessors, KHR_mesh_quantization, strips and fans, non-indexed
// primitives, skipped points, missing normals and generated tangents.
#include "tests/gltf/gltf_test_util.h"

namespace lucent::gltf_test {
namespace {

SceneDesc load(const json& doc, std::vector<std::string>* warnings = nullptr) {
  std::vector<std::string> local;
  return load_gltf_scene(write_gltf(doc), quiet_options(warnings ? warnings : &local));
}

TEST(GltfMesh, TriangleFloatPositions) {
  Bin bin;
  SceneDesc s = load(with_buffer(triangle_doc(bin), bin));
  ASSERT_EQ(s.meshes.size(), 1u);
  ASSERT_EQ(s.meshes[0].positions.size(), 3u);
  EXPECT_EQ(s.meshes[0].positions[1], Vec3(1, 0, 0));
  EXPECT_EQ(s.meshes[0].indices, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_TRUE(s.meshes[0].normals.empty());  // no NORMAL: the Scene shades flat
  ASSERT_EQ(s.meshes[0].triangle_materials.size(), 1u);
  EXPECT_TRUE(s.materials[size_t(s.meshes[0].triangle_materials[0])].pbr);  // glTF default material
}

// Interleaved POSITION + NORMAL with byteStride 24, indices as unsigned
// bytes, shorts and ints.
TEST(GltfMesh, InterleavedStrideAndIndexTypes) {
  for (int itype : {5121, 5123, 5125}) {
    Bin bin;
    std::vector<float> inter = {0, 0, 0, 0, 0, 1, 2, 0, 0, 0, 0, 1, 0, 3, 0, 0, 0, 1};
    size_t voff = bin.add(inter);
    size_t ioff;
    if (itype == 5121)
      ioff = bin.add(std::vector<uint8_t>{2, 1, 0});
    else if (itype == 5123)
      ioff = bin.add(std::vector<uint16_t>{2, 1, 0});
    else
      ioff = bin.add(std::vector<uint32_t>{2, 1, 0});
    size_t isize = itype == 5121 ? 1 : itype == 5123 ? 2 : 4;
    json doc = base_doc();
    doc["bufferViews"] =
        json::array({{{"buffer", 0}, {"byteOffset", voff}, {"byteLength", 72}, {"byteStride", 24}},
                     {{"buffer", 0}, {"byteOffset", ioff}, {"byteLength", 3 * isize}}});
    doc["accessors"] = json::array(
        {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
         {{"bufferView", 0},
          {"byteOffset", 12},
          {"componentType", 5126},
          {"count", 3},
          {"type", "VEC3"}},
         {{"bufferView", 1}, {"componentType", itype}, {"count", 3}, {"type", "SCALAR"}}});
    doc["meshes"] = json::array(
        {{{"primitives",
           json::array({{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}}})}}});
    doc["nodes"] = json::array({{{"mesh", 0}}});
    doc["scenes"] = json::array({{{"nodes", {0}}}});
    SceneDesc s = load(with_buffer(doc, bin));
    const MeshDesc& m = s.meshes.at(0);
    EXPECT_EQ(m.positions[1], Vec3(2, 0, 0)) << itype;
    EXPECT_EQ(m.positions[2], Vec3(0, 3, 0)) << itype;
    ASSERT_EQ(m.normals.size(), 3u);
    EXPECT_EQ(m.normals[2], Vec3(0, 0, 1));
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{2, 1, 0})) << itype;
  }
}

// KHR_mesh_quantization: positions as (non-normalized) shorts, normals as
// normalized bytes, uvs as normalized unsigned shorts, colours as unorm bytes.
TEST(GltfMesh, QuantizedAndNormalizedAttributes) {
  Bin bin;
  size_t p = bin.add(
      std::vector<int16_t>{0, 0, 0, 0, 0, 100, 0, 0, -50, 200, 0, 0});  // VEC3 padded to 8 bytes
  size_t n = bin.add(std::vector<int8_t>{0, 127, 0, 0, 0, -127, 0, 0, 0, 0, -128, 0});
  size_t t = bin.add(std::vector<uint16_t>{0, 65535, 32768, 0, 65535, 65535});
  size_t c = bin.add(std::vector<uint8_t>{255, 0, 51, 255, 0, 255, 0, 255, 0, 0, 255, 128});
  json doc = base_doc();
  doc["extensionsUsed"] = {"KHR_mesh_quantization"};
  doc["extensionsRequired"] = {"KHR_mesh_quantization"};
  doc["bufferViews"] =
      json::array({{{"buffer", 0}, {"byteOffset", p}, {"byteLength", 24}, {"byteStride", 8}},
                   {{"buffer", 0}, {"byteOffset", n}, {"byteLength", 12}, {"byteStride", 4}},
                   {{"buffer", 0}, {"byteOffset", t}, {"byteLength", 12}},
                   {{"buffer", 0}, {"byteOffset", c}, {"byteLength", 12}}});
  doc["accessors"] =
      json::array({{{"bufferView", 0}, {"componentType", 5122}, {"count", 3}, {"type", "VEC3"}},
                   {{"bufferView", 1},
                    {"componentType", 5120},
                    {"normalized", true},
                    {"count", 3},
                    {"type", "VEC3"}},
                   {{"bufferView", 2},
                    {"componentType", 5123},
                    {"normalized", true},
                    {"count", 3},
                    {"type", "VEC2"}},
                   {{"bufferView", 3},
                    {"componentType", 5121},
                    {"normalized", true},
                    {"count", 3},
                    {"type", "VEC4"}}});
  doc["meshes"] = json::array(
      {{{"primitives",
         json::array({{{"attributes",
                        {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}, {"COLOR_0", 3}}}}})}}});
  doc["nodes"] = json::array({{{"mesh", 0}}});
  SceneDesc s = load(with_buffer(doc, bin));
  const MeshDesc& m = s.meshes.at(0);
  EXPECT_EQ(m.positions[1], Vec3(0, 100, 0));
  EXPECT_EQ(m.positions[2], Vec3(-50, 200, 0));
  EXPECT_EQ(m.normals[0], Vec3(0, 1, 0));
  EXPECT_EQ(m.normals[1], Vec3(0, -1, 0));
  EXPECT_EQ(m.normals[2], Vec3(0, 0, -1));  // -128 clamps to -1
  EXPECT_NEAR(m.uvs[0].y, 1.0, 1e-12);
  EXPECT_NEAR(m.uvs[1].x, 32768.0 / 65535.0, 1e-12);
  ASSERT_EQ(m.colors.size(), 3u);
  EXPECT_NEAR(m.colors[0].z, 0.2, 1e-12);
  EXPECT_NEAR(m.colors[2].w, 128.0 / 255.0, 1e-12);
}

// A sparse accessor on top of a bufferView, and one without a bufferView
// (zeros with substitutions).
TEST(GltfMesh, SparseAccessors) {
  for (bool with_view : {true, false}) {
    Bin bin;
    size_t base = bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
    size_t si = bin.add(std::vector<uint16_t>{1, 3});
    size_t sv = bin.add(std::vector<float>{5, 0, 0, 7, 7, 0});
    json doc = base_doc();
    doc["bufferViews"] = json::array({{{"buffer", 0}, {"byteOffset", base}, {"byteLength", 48}},
                                      {{"buffer", 0}, {"byteOffset", si}, {"byteLength", 4}},
                                      {{"buffer", 0}, {"byteOffset", sv}, {"byteLength", 24}}});
    json acc = {{"componentType", 5126},
                {"count", 4},
                {"type", "VEC3"},
                {"sparse",
                 {{"count", 2},
                  {"indices", {{"bufferView", 1}, {"componentType", 5123}}},
                  {"values", {{"bufferView", 2}}}}}};
    if (with_view) acc["bufferView"] = 0;
    doc["accessors"] = json::array({acc});
    doc["meshes"] = json::array(
        {{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}, {"mode", 5}}})}}});
    doc["nodes"] = json::array({{{"mesh", 0}}});
    SceneDesc s = load(with_buffer(doc, bin));
    const MeshDesc& m = s.meshes.at(0);
    EXPECT_EQ(m.positions[0], Vec3(0, 0, 0)) << with_view;
    EXPECT_EQ(m.positions[1], Vec3(5, 0, 0)) << with_view;
    EXPECT_EQ(m.positions[2], with_view ? Vec3(0, 1, 0) : Vec3(0, 0, 0));
    EXPECT_EQ(m.positions[3], Vec3(7, 7, 0)) << with_view;
  }
}

json sequence_doc(Bin& bin, int mode, int count) {
  std::vector<float> pos;
  for (int i = 0; i < count; ++i) pos.insert(pos.end(), {float(i), float(i % 2), 0.0f});
  size_t off = bin.add(pos);
  json doc = base_doc();
  doc["bufferViews"] =
      json::array({{{"buffer", 0}, {"byteOffset", off}, {"byteLength", pos.size() * 4}}});
  doc["accessors"] = json::array(
      {{{"bufferView", 0}, {"componentType", 5126}, {"count", count}, {"type", "VEC3"}}});
  doc["meshes"] = json::array(
      {{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}, {"mode", mode}}})}}});
  doc["nodes"] = json::array({{{"mesh", 0}}});
  return with_buffer(doc, bin);
}

TEST(GltfMesh, StripsAndFansBecomeTriangles) {
  Bin b1, b2, b3;
  SceneDesc strip = load(sequence_doc(b1, 5, 5));
  EXPECT_EQ(strip.meshes.at(0).indices, (std::vector<uint32_t>{0, 1, 2, 2, 1, 3, 2, 3, 4}));
  SceneDesc fan = load(sequence_doc(b2, 6, 5));
  EXPECT_EQ(fan.meshes.at(0).indices, (std::vector<uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
  SceneDesc list = load(sequence_doc(b3, 4, 6));  // non-indexed triangle list
  EXPECT_EQ(list.meshes.at(0).indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
}

TEST(GltfMesh, PointsAndLinesAreSkippedWithAWarning) {
  Bin bin;
  std::vector<std::string> warnings;
  SceneDesc s = load(sequence_doc(bin, 1, 4), &warnings);
  EXPECT_TRUE(s.meshes.empty());
  EXPECT_TRUE(s.objects.empty());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("meshes[0].primitives[0]: points and lines"), std::string::npos);
}

// Two primitives: one with normals, one without (un-indexed, flat face
// normals); the second has material 0, the first glTF's default.
TEST(GltfMesh, PrimitivesConcatenateWithPerTriangleMaterials) {
  Bin bin;
  size_t p = bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
  size_t n = bin.add(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1});
  size_t q = bin.add(std::vector<float>{0, 0, 0, 0, 0, 1, 0, 1, 0});  // in the x = 0 plane
  json doc = base_doc();
  doc["bufferViews"] = json::array({{{"buffer", 0}, {"byteOffset", p}, {"byteLength", 36}},
                                    {{"buffer", 0}, {"byteOffset", n}, {"byteLength", 36}},
                                    {{"buffer", 0}, {"byteOffset", q}, {"byteLength", 36}}});
  doc["accessors"] =
      json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                   {{"bufferView", 1}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                   {{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}}});
  doc["materials"] = json::array(
      {{{"name", "red"}, {"pbrMetallicRoughness", {{"baseColorFactor", {1, 0, 0, 1}}}}}});
  doc["meshes"] = json::array(
      {{{"primitives", json::array({{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}},
                                    {{"attributes", {{"POSITION", 2}}}, {"material", 0}}})}}});
  doc["nodes"] = json::array({{{"mesh", 0}}});
  SceneDesc s = load(with_buffer(doc, bin));
  const MeshDesc& m = s.meshes.at(0);
  ASSERT_EQ(m.positions.size(), 6u);
  ASSERT_EQ(m.normals.size(), 6u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_NEAR(std::abs(m.normals[4].x), 1.0, 1e-12);  // the flat face normal of the x = 0 triangle
  ASSERT_EQ(m.triangle_materials.size(), 2u);
  const MaterialDesc& red = s.materials.at(size_t(m.triangle_materials[1]));
  EXPECT_EQ(red.name, "red");
  EXPECT_EQ(red.pbr->base_color, Vec4(1, 0, 0, 1));
  EXPECT_NE(m.triangle_materials[0], m.triangle_materials[1]);
}

// A normal texture without TANGENT: tangents are generated along +u, with
// the bitangent sign following the image's up direction (-v).
TEST(GltfMesh, TangentsGeneratedForNormalTextures) {
  Bin bin;
  size_t p = bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
  size_t n = bin.add(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1});
  size_t t = bin.add(std::vector<float>{0, 1, 1, 1, 0, 0});  // v grows downwards: y up is -v
  std::vector<unsigned char> png = {0x89, 'P', 'N', 'G'};    // never decoded unless referenced
  json doc = base_doc();
  doc["bufferViews"] = json::array({{{"buffer", 0}, {"byteOffset", p}, {"byteLength", 36}},
                                    {{"buffer", 0}, {"byteOffset", n}, {"byteLength", 36}},
                                    {{"buffer", 0}, {"byteOffset", t}, {"byteLength", 24}}});
  doc["accessors"] =
      json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                   {{"bufferView", 1}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                   {{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC2"}}});
  // A 1x1 PNG made by the test through the image writer would need more
  // code; a texture whose source is absent is ignored with a warning but
  // still counts as a normal texture for tangent generation.
  doc["textures"] = json::array({json::object()});
  doc["materials"] = json::array({{{"normalTexture", {{"index", 0}}}}});
  doc["meshes"] = json::array(
      {{{"primitives",
         json::array({{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}},
                       {"material", 0}}})}}});
  doc["nodes"] = json::array({{{"mesh", 0}}});
  SceneDesc s = load(with_buffer(doc, bin));
  const MeshDesc& m = s.meshes.at(0);
  ASSERT_EQ(m.tangents.size(), 3u);
  for (const Vec4& tg : m.tangents) {
    EXPECT_NEAR(tg.x, 1.0, 1e-12);
    EXPECT_NEAR(tg.y, 0.0, 1e-12);
    EXPECT_EQ(tg.w, 1.0);  // cross(n, t) = +y = up the image
  }
  // Mirrored in v: the sign flips.
  std::vector<float> flipped = {0, 0, 1, 0, 0, 1};
  std::memcpy(bin.bytes.data() + t, flipped.data(), 24);
  SceneDesc s2 = load(with_buffer(doc, bin));
  for (const Vec4& tg : s2.meshes.at(0).tangents) EXPECT_EQ(tg.w, -1.0);
}

}  // namespace
}  // namespace lucent::gltf_test
