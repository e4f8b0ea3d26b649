// glTF materials and images: factors, texture slots with samplers and
// KHR_texture_transform, the material extensions, and images from an
// external file, a data: URI and a GLB bufferView, decoded by OpenImageIO.
#include <cstdio>

#include "core/image/image_io.h"
#include "tests/gltf/gltf_test_util.h"

namespace lucent::gltf_test {
namespace {

// A 2x1 PNG: red then blue (stored values 1 and 0 exactly).
std::vector<unsigned char> png_bytes(const std::filesystem::path& dir) {
  Image img(2, 1, 4, 1.0f);
  float px[8] = {1, 0, 0, 1, 0, 0, 1, 1};
  std::copy(px, px + 8, img.pixels.begin());
  std::filesystem::path p = dir / "made.png";
  write_image(p.string(), img);
  std::ifstream in(p, std::ios::binary);
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), {});
}

json textured_doc(Bin& bin, const json& image) {
  json doc = triangle_doc(bin);
  doc["images"] = json::array({image});
  doc["samplers"] =
      json::array({{{"magFilter", 9728}, {"minFilter", 9986}, {"wrapS", 33071}, {"wrapT", 33648}}});
  doc["textures"] = json::array({{{"source", 0}, {"sampler", 0}}, {{"source", 0}}});
  doc["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_transmission",
                           "KHR_materials_ior", "KHR_materials_volume",
                           "KHR_materials_emissive_strength"};
  doc["materials"] =
      json::array({{{"name", "full"},
                    {"pbrMetallicRoughness",
                     {{"baseColorFactor", {0.5, 0.25, 1, 0.75}},
                      {"metallicFactor", 0.3},
                      {"roughnessFactor", 0.6},
                      {"baseColorTexture",
                       {{"index", 0},
                        {"extensions",
                         {{"KHR_texture_transform",
                           {{"offset", {0.5, 0.25}},
                            {"rotation", 0.3},
                            {"scale", {2, 3}},
                            {"texCoord", 1}}}}}}},
                      {"metallicRoughnessTexture", {{"index", 1}, {"texCoord", 1}}}}},
                    {"normalTexture", {{"index", 1}, {"scale", 0.5}}},
                    {"occlusionTexture", {{"index", 1}, {"strength", 0.25}}},
                    {"emissiveTexture", {{"index", 1}}},
                    {"emissiveFactor", {1, 0.5, 0}},
                    {"alphaMode", "MASK"},
                    {"alphaCutoff", 0.3},
                    {"doubleSided", true},
                    {"extensions",
                     {{"KHR_materials_transmission",
                       {{"transmissionFactor", 0.9}, {"transmissionTexture", {{"index", 1}}}}},
                      {"KHR_materials_ior", {{"ior", 1.33}}},
                      {"KHR_materials_volume",
                       {{"thicknessFactor", 0.1},
                        {"attenuationDistance", 2.0},
                        {"attenuationColor", {0.9, 0.8, 0.7}}}},
                      {"KHR_materials_emissive_strength", {{"emissiveStrength", 5.0}}}}}}});
  doc["meshes"][0]["primitives"][0]["material"] = 0;
  return doc;
}

void check_image(const SceneDesc& s) {
  ASSERT_EQ(s.images.size(), 1u);  // one image, shared by both textures
  const ImageDesc& im = s.images[0];
  EXPECT_EQ(im.width, 2);
  EXPECT_EQ(im.height, 1);
  ASSERT_GE(im.channels, 3);
  int c = im.channels;
  EXPECT_FLOAT_EQ(im.pixels[0], 1.0f);
  EXPECT_FLOAT_EQ(im.pixels[2], 0.0f);
  EXPECT_FLOAT_EQ(im.pixels[size_t(c) + 0], 0.0f);
  EXPECT_FLOAT_EQ(im.pixels[size_t(c) + 2], 1.0f);
}

TEST(GltfMaterials, FactorsTexturesAndExtensions) {
  std::filesystem::path dir = temp_dir();
  Bin bin;
  json doc = with_buffer(textured_doc(bin, {{"uri", data_uri(png_bytes(dir), "image/png")}}), bin);
  write_file(dir / "m.gltf", doc.dump());
  std::vector<std::string> w;
  SceneDesc s = load_gltf_scene((dir / "m.gltf").string(), quiet_options(&w));
  check_image(s);
  ASSERT_EQ(s.materials.size(), 1u);
  const PbrMaterialDesc& m = *s.materials[0].pbr;
  EXPECT_EQ(m.base_color, Vec4(0.5, 0.25, 1, 0.75));
  EXPECT_EQ(m.metallic, 0.3);
  EXPECT_EQ(m.roughness, 0.6);
  const TextureRef& b = m.base_color_tex;
  EXPECT_EQ(b.image, 0);
  EXPECT_EQ(b.texcoord, 1);  // KHR_texture_transform's texCoord override
  EXPECT_EQ(b.offset, Vec2(0.5, 0.25));
  EXPECT_EQ(b.scale, Vec2(2, 3));
  EXPECT_EQ(b.rotation, 0.3);
  EXPECT_EQ(b.wrap_s, TextureWrap::ClampToEdge);
  EXPECT_EQ(b.wrap_t, TextureWrap::MirroredRepeat);
  EXPECT_EQ(b.mag_filter, TextureFilter::Nearest);
  EXPECT_EQ(b.min_filter, TextureFilter::Nearest);
  const TextureRef& mr = m.metallic_roughness_tex;
  EXPECT_EQ(mr.image, 0);
  EXPECT_EQ(mr.texcoord, 1);
  EXPECT_EQ(mr.wrap_s, TextureWrap::Repeat);  // no sampler: repeat, linear
  EXPECT_EQ(mr.mag_filter, TextureFilter::Linear);
  EXPECT_EQ(m.normal_tex.strength, 0.5);
  EXPECT_EQ(m.occlusion_tex.strength, 0.25);
  EXPECT_TRUE(m.emissive_tex.present());
  EXPECT_EQ(m.emissive, Color(1, 0.5, 0));
  EXPECT_EQ(m.emissive_strength, 5.0);
  EXPECT_EQ(m.emission(), Color(5, 2.5, 0));
  EXPECT_EQ(m.alpha_mode, PbrMaterialDesc::AlphaMode::Mask);
  EXPECT_EQ(m.alpha_cutoff, 0.3);
  EXPECT_TRUE(m.double_sided);
  EXPECT_EQ(m.transmission, 0.9);
  EXPECT_TRUE(m.transmission_tex.present());
  EXPECT_EQ(m.ior, 1.33);
  EXPECT_EQ(m.thickness, 0.1);
  EXPECT_EQ(m.attenuation_distance, 2.0);
  EXPECT_EQ(m.attenuation_color, Color(0.9, 0.8, 0.7));
  // The generated tangents for the normal texture (uv set 0, absent: any
  // perpendicular frame).
  EXPECT_EQ(s.meshes[0].tangents.size(), 3u);
}

TEST(GltfMaterials, ImageFromExternalFile) {
  std::filesystem::path dir = temp_dir();
  write_file(dir / "tex.png", png_bytes(dir));
  Bin bin;
  json doc = textured_doc(bin, {{"uri", "tex.png"}});
  write_file(dir / "scene.bin", bin.bytes);
  doc["buffers"] = json::array({{{"byteLength", bin.bytes.size()}, {"uri", "scene.bin"}}});
  write_file(dir / "m.gltf", doc.dump());
  std::vector<std::string> w;
  SceneDesc s = load_gltf_scene((dir / "m.gltf").string(), quiet_options(&w));
  check_image(s);
  EXPECT_EQ(s.images[0].name, "tex.png");
}

TEST(GltfMaterials, ImageFromGlbBufferView) {
  std::filesystem::path dir = temp_dir();
  Bin bin;
  json doc = triangle_doc(bin);
  std::vector<unsigned char> png = png_bytes(dir);
  size_t off = bin.add(png);
  doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", off}, {"byteLength", png.size()}});
  doc["buffers"] = json::array({{{"byteLength", bin.bytes.size()}}});
  doc["images"] = json::array({{{"bufferView", 1}, {"mimeType", "image/png"}}});
  doc["textures"] = json::array({{{"source", 0}}});
  doc["materials"] =
      json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
  doc["meshes"][0]["primitives"][0]["material"] = 0;
  write_file(dir / "m.glb", make_glb(doc, bin.bytes));
  std::vector<std::string> w;
  SceneDesc s = load_gltf_scene((dir / "m.glb").string(), quiet_options(&w));
  check_image(s);
  EXPECT_EQ(s.images[0].name, "bufferView 1");
  EXPECT_EQ(s.materials[0].pbr->base_color_tex.image, 0);
  ASSERT_EQ(s.meshes.size(), 1u);  // the geometry came from the GLB's BIN chunk too
  EXPECT_EQ(s.meshes[0].positions[1], Vec3(1, 0, 0));
}

TEST(GltfMaterials, UndecodableImageIsAnErrorNamingIt) {
  Bin bin;
  std::vector<unsigned char> junk = {1, 2, 3, 4, 5, 6, 7, 8};
  json doc = with_buffer(textured_doc(bin, {{"uri", data_uri(junk, "image/png")}}), bin);
  std::vector<std::string> w;
  try {
    load_gltf_scene(write_gltf(doc), quiet_options(&w));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("images[0]: cannot decode image"), std::string::npos)
        << e.what();
  }
}

TEST(GltfMaterials, DefaultMaterial) {
  Bin bin;
  std::vector<std::string> w;
  SceneDesc s = load_gltf_scene(write_gltf(with_buffer(triangle_doc(bin), bin)), quiet_options(&w));
  ASSERT_EQ(s.materials.size(), 1u);
  const PbrMaterialDesc& m = *s.materials[0].pbr;
  EXPECT_EQ(m.base_color, Vec4(1.0));
  EXPECT_EQ(m.metallic, 1.0);
  EXPECT_EQ(m.roughness, 1.0);
  EXPECT_FALSE(m.double_sided);
  EXPECT_EQ(m.alpha_mode, PbrMaterialDesc::AlphaMode::Opaque);
}

}  // namespace
}  // namespace lucent::gltf_test
