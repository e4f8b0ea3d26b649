// The hostile-input corpus through the C ABI, as the Blender addon loads a
// scene: every input of tests/hostile/MANIFEST.json (those not marked
// "capi": false) goes to lucent_scene_load_file in this one process, which
// must return an error status with a non-empty lucent_last_error() naming the
// file (or a success for the few marked "expect": "render"), within a time
// bound, and survive the whole category. One test per format folder, so ctest
// can run them side by side.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "capi/include/lucent.h"

namespace {

const std::string kCorpus = std::string(LUCENT_SOURCE_DIR) + "/tests/hostile/";

struct Input {
  std::string path, category, names;
  bool expect_render = false;
};

std::vector<Input> inputs_with_prefix(const std::string& prefix) {
  std::ifstream f(kCorpus + "MANIFEST.json");
  nlohmann::json doc = nlohmann::json::parse(f);
  std::vector<Input> out;
  for (const auto& e : doc.at("files")) {
    if (e.value("support", false) || !e.value("capi", true)) continue;
    Input in;
    in.path = e.at("path").get<std::string>();
    in.category = e.at("category").get<std::string>();
    if (in.category.rfind(prefix, 0) != 0) continue;
    in.names = e.value("names", std::string());
    in.expect_render = e.value("expect", std::string("error")) == "render";
    out.push_back(in);
  }
  return out;
}

double time_bound_s() {
  const char* s = std::getenv("LUCENT_HOSTILE_TIMEOUT");
  return s ? std::atof(s) : 10.0;
}

class HostileCapi : public testing::TestWithParam<std::string> {};

TEST_P(HostileCapi, EveryInputFailsCleanly) {
  std::vector<Input> inputs = inputs_with_prefix(GetParam());
  ASSERT_GE(inputs.size(), 10u) << "too few inputs under " << GetParam();
  LucentDevice* dev = nullptr;
  ASSERT_EQ(lucent_device_create(1, &dev), LUCENT_OK) << lucent_last_error();
  double slowest = 0;
  std::string slowest_path;
  for (const Input& in : inputs) {
    SCOPED_TRACE(in.path);
    std::string full = kCorpus + in.path;
    LucentScene* scene = nullptr;
    auto t0 = std::chrono::steady_clock::now();
    LucentStatus st = lucent_scene_load_file(dev, full.c_str(), 16, 12, &scene);
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s > slowest) slowest = s, slowest_path = in.path;
    EXPECT_LT(s, time_bound_s()) << in.path << " took " << s << " s";
    std::string err = lucent_last_error();
    if (in.expect_render) {
      EXPECT_EQ(st, LUCENT_OK) << in.path << ": " << err;
      EXPECT_NE(scene, nullptr);
    } else {
      EXPECT_NE(st, LUCENT_OK) << in.path << " loaded";
      EXPECT_EQ(scene, nullptr) << in.path;
      EXPECT_FALSE(err.empty()) << in.path << ": no lucent_last_error()";
      std::string name = in.path.substr(in.path.rfind('/') + 1);
      bool named = err.find(name) != std::string::npos ||
                   (!in.names.empty() && err.find(in.names) != std::string::npos);
      EXPECT_TRUE(named) << in.path << ": the error does not name the file: " << err;
      for (const char* word : {"bad_alloc", "basic_string", "vector::", "what()", "unknown exception"})
        EXPECT_EQ(err.find(word), std::string::npos) << in.path << ": unclear error: " << err;
    }
    lucent_scene_release(scene);
  }
  lucent_device_release(dev);
  std::printf("%zu inputs under %s; slowest %.2f s (%s)\n", inputs.size(), GetParam().c_str(),
              slowest, slowest_path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Corpus, HostileCapi,
                         testing::Values("sdl/", "gltf/", "glb/", "textures/"),
                         [](const testing::TestParamInfo<std::string>& i) {
                           return i.param.substr(0, i.param.size() - 1);
                         });

}  // namespace
