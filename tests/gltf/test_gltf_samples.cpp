// The Khronos glTF sample models in ../shared/data/gltf (not in the repo):
// every variant (glTF, glTF-Binary, glTF-Embedded, glTF-Quantized) of every
// model loads, and builds into a Scene. Draco variants must give the clear
// "not supported" error. Skips visibly where the folder is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "core/base/error.h"
#include "core/materials/image_texture.h"
#include "core/scene/scene.h"
#include "importers/gltf/gltf_importer.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;

const fs::path kSamples = fs::path(LUCENT_SOURCE_DIR) / ".." / "shared" / "data" / "gltf";

std::vector<fs::path> sample_files() {
  std::vector<fs::path> out;
  for (const auto& model : fs::directory_iterator(kSamples)) {
    if (!model.is_directory()) continue;
    for (const auto& variant : fs::directory_iterator(model.path())) {
      if (!variant.is_directory()) continue;
      for (const auto& f : fs::directory_iterator(variant.path()))
        if (is_gltf_path(f.path().string())) out.push_back(f.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(GltfSamples, EveryModelLoadsAndBuilds) {
  if (!fs::is_directory(kSamples))
    GTEST_SKIP() << "no sample models at " << kSamples.string() << " (they live outside the repo)";
  std::vector<fs::path> files = sample_files();
  ASSERT_FALSE(files.empty());
  int loaded = 0, built = 0;
  for (const fs::path& f : files) {
    std::string name = fs::relative(f, kSamples).string();
    bool draco = name.find("glTF-Draco") != std::string::npos;
    std::vector<std::string> warnings;
    GltfOptions o;
    o.warnings = &warnings;
    SceneDesc desc;
    try {
      desc = load_gltf_scene(f.string(), o);
    } catch (const Error& e) {
      if (draco) {
        EXPECT_NE(std::string(e.what()).find("KHR_draco_mesh_compression"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("not supported"), std::string::npos) << e.what();
        std::printf("  %-60s draco: %s\n", name.c_str(), e.what());
      } else {
        ADD_FAILURE() << name << " does not load: " << e.what();
      }
      continue;
    }
    EXPECT_FALSE(draco) << name << " loaded although it is Draco-compressed";
    ++loaded;
    EXPECT_FALSE(desc.objects.empty()) << name;
    size_t tris = 0;
    for (const MeshDesc& m : desc.meshes) tris += m.indices.size() / 3;
    std::string build = "built";
    try {
      std::unique_ptr<Scene> scene = Scene::build(desc);
      ++built;
    } catch (const std::exception& e) {
      build = std::string("Scene::build failed: ") + e.what();
    }
    std::printf(
        "  %-60s loads: %zu meshes, %zu objects, %zu triangles, %zu materials, %zu images, "
        "%zu lights, %zu warnings; %s\n",
        name.c_str(), desc.meshes.size(), desc.objects.size(), tris, desc.materials.size(),
        desc.images.size(), desc.physical_lights.size(), warnings.size(), build.c_str());
    for (const std::string& w : warnings) std::printf("      %s\n", w.c_str());
    EXPECT_EQ(build, "built") << name;
  }
  std::printf("%d of %zu files load, %d build into a Scene\n", loaded, files.size(), built);
}

// Spot checks of what the sample models contain.
TEST(GltfSamples, KnownContents) {
  if (!fs::is_directory(kSamples))
    GTEST_SKIP() << "no sample models at " << kSamples.string() << " (they live outside the repo)";
  std::vector<std::string> w;
  GltfOptions o;
  o.warnings = &w;
  auto path = [](const char* p) { return (kSamples / p).string(); };
  if (fs::exists(path("MultipleScenes/glTF/MultipleScenes.gltf"))) {
    GltfOptions o0 = o;
    o0.scene = 0;
    SceneDesc a = load_gltf_scene(path("MultipleScenes/glTF/MultipleScenes.gltf"), o0);
    GltfOptions o1 = o;
    o1.scene = 1;
    SceneDesc b = load_gltf_scene(path("MultipleScenes/glTF/MultipleScenes.gltf"), o1);
    ASSERT_EQ(a.meshes.size(), 1u);  // scene 0 places mesh 0, scene 1 mesh 1
    ASSERT_EQ(b.meshes.size(), 1u);
    EXPECT_EQ(a.meshes[0].positions.size(), 3u);  // a triangle
    EXPECT_EQ(b.meshes[0].positions.size(), 4u);  // a square
  }
  if (fs::exists(path("SimpleSparseAccessor/glTF/SimpleSparseAccessor.gltf"))) {
    SceneDesc s = load_gltf_scene(path("SimpleSparseAccessor/glTF/SimpleSparseAccessor.gltf"), o);
    ASSERT_EQ(s.meshes.size(), 1u);
    // The sparse values lift three vertices; the accessor's max (after
    // substitution) has y = 4.
    double max_y = 0.0;
    for (const Vec3& p : s.meshes[0].positions) max_y = std::max(max_y, p.y);
    EXPECT_NEAR(max_y, 4.0, 1e-6);
  }
  if (fs::exists(path("LightsPunctualLamp/glTF/LightsPunctualLamp.gltf"))) {
    SceneDesc s = load_gltf_scene(path("LightsPunctualLamp/glTF/LightsPunctualLamp.gltf"), o);
    EXPECT_FALSE(s.physical_lights.empty());
    EXPECT_TRUE(s.environment.empty());
  }
  if (fs::exists(path("Cameras/glTF/Cameras.gltf"))) {
    GltfOptions o1 = o;
    o1.camera = 1;
    EXPECT_EQ(load_gltf_scene(path("Cameras/glTF/Cameras.gltf"), o1).camera.kind,
              CameraDesc::Kind::Orthographic);
  }
  // TextureTransformTest's rotation quad: the arrow's tip (the dark texel
  // furthest down-right in Arrow.png) must show next to the "Correct"
  // marker, not the "Error" one (rotation applied the other way).
  if (fs::exists(path("TextureTransformTest/glTF/TextureTransformTest.gltf"))) {
    SceneDesc s = load_gltf_scene(path("TextureTransformTest/glTF/TextureTransformTest.gltf"), o);
    auto object = [&s](const std::string& name) -> const ObjectDesc& {
      for (const ObjectDesc& ob : s.objects)
        if (ob.name == name) return ob;
      throw Error("no object " + name);
    };
    const ObjectDesc& quad = object("Rotation");
    const MeshDesc& mesh = s.meshes.at(size_t(std::get<MeshRefDesc>(quad.shape).mesh));
    const PbrMaterialDesc& m = *s.materials.at(size_t(mesh.triangle_materials.at(0))).pbr;
    ASSERT_NE(m.base_color_tex.rotation, 0.0);
    const ImageDesc& img = s.images.at(size_t(m.base_color_tex.image));
    int tx = 0, ty = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x)
        if (img.pixels[(size_t(y) * size_t(img.width) + size_t(x)) * size_t(img.channels)] < 0.2f &&
            x + y > tx + ty) {
          tx = x;
          ty = y;
        }
    Vec2 tip((tx + 0.5) / img.width, (ty + 0.5) / img.height);
    // The surface uv whose transformed uv is the tip (rotation only): solve
    // on the quad's corners, whose uvs map bilinearly to positions.
    auto to_texture = [&m](const Vec2& uv) {
      return ImageTexture::transform_uv(m.base_color_tex, uv);
    };
    Vec2 a = to_texture(Vec2(0, 0)), du = to_texture(Vec2(1, 0)) - a,
         dv = to_texture(Vec2(0, 1)) - a;
    Vec2 r = tip - a;
    double det = du.x * dv.y - du.y * dv.x;
    Vec2 st((r.x * dv.y - r.y * dv.x) / det, (du.x * r.y - du.y * r.x) / det);
    // The quad's uv (0, 0) is its corner at (-0.5, 0.5), v runs down.
    Vec3 world = quad.transform.point(Vec3(st.x - 0.5, 0.5 - st.y, 0.0));
    double d_ok = glm::length(world - object("Rotation - Correct").transform.point(Vec3(0.0)));
    double d_bad = glm::length(world - object("Rotation - Error").transform.point(Vec3(0.0)));
    EXPECT_LT(d_ok, 0.2) << "tip shown at " << world.x << ", " << world.y;
    EXPECT_GT(d_bad, 0.4);
  }
}

}  // namespace
}  // namespace lucent
