// The hostile-input corpus through the C ABI, as the Blender addon loads a
// scene: every input of tests/hostile/MANIFEST.json (those not marked
// "capi": false) goes to lucent_scene_load_file in this one process, which
// must fail (at the load, or at a one-sample 16x12 render of what loaded) with
// a non-empty lucent_last_error() naming the file (or succeed, for the few
// marked "expect": "render"), within a bound on the thread's CPU time, and the
// process must survive the whole category. Inputs marked "known" (they need
// the scene-memory budget and take GiBs first) are left to run_cli.py. One
// test per format folder, so ctest can run them side by side.
#include <gtest/gtest.h>

#include <time.h>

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
  double cpu_limit = 10.0;
};

// The inputs of one format folder; `known` counts those left to run_cli.py.
std::vector<Input> inputs_with_prefix(const std::string& prefix, size_t& known) {
  std::ifstream f(kCorpus + "MANIFEST.json");
  nlohmann::json doc = nlohmann::json::parse(f);
  std::vector<Input> out;
  known = 0;
  for (const auto& e : doc.at("files")) {
    if (e.value("support", false) || !e.value("capi", true)) continue;
    Input in;
    in.path = e.at("path").get<std::string>();
    in.category = e.at("category").get<std::string>();
    if (in.category.rfind(prefix, 0) != 0) continue;
    if (e.contains("known")) {  // needs the memory budget and takes GiBs first
      ++known;
      continue;
    }
    in.names = e.value("names", std::string());
    in.expect_render = e.value("expect", std::string("error")) == "render";
    in.cpu_limit = e.value("cpu_limit", 10.0);
    out.push_back(in);
  }
  return out;
}

// LUCENT_HOSTILE_CPU_SCALE multiplies the CPU bounds (for sanitizer builds).
double cpu_scale() {
  const char* s = std::getenv("LUCENT_HOSTILE_CPU_SCALE");
  return s && std::atof(s) > 0 ? std::atof(s) : 1.0;
}

// CPU seconds of the calling thread (the load runs on it): a loaded machine
// does not make an input fail the bound.
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Loads `full`; when the load succeeds, renders it at 16x12 with one sample
// (some errors, such as a bad radius, are found when the scene is built).
// Returns the first failing status and fills `err`.
LucentStatus load_and_render(LucentDevice* dev, const std::string& full, std::string& err) {
  LucentScene* scene = nullptr;
  LucentStatus st = lucent_scene_load_file(dev, full.c_str(), 16, 12, &scene);
  err = lucent_last_error();
  if (st != LUCENT_OK) {
    EXPECT_EQ(scene, nullptr);
    return st;
  }
  LucentRenderSettings rs;
  lucent_render_settings_init(&rs);
  rs.width = 16;
  rs.height = 12;
  rs.samples = 1;
  rs.threads = 1;
  LucentRender* r = nullptr;
  st = lucent_render_create(scene, &rs, &r);
  if (st == LUCENT_OK) st = lucent_render_run(r, nullptr, nullptr);
  err = st == LUCENT_OK ? "" : lucent_last_error();
  lucent_render_release(r);
  lucent_scene_release(scene);
  return st;
}

class HostileCapi : public testing::TestWithParam<std::string> {};

TEST_P(HostileCapi, EveryInputFailsCleanly) {
  size_t known = 0;
  std::vector<Input> inputs = inputs_with_prefix(GetParam(), known);
  ASSERT_GE(inputs.size(), 10u) << "too few inputs under " << GetParam();
  LucentDevice* dev = nullptr;
  ASSERT_EQ(lucent_device_create(1, &dev), LUCENT_OK) << lucent_last_error();
  double slowest = 0;
  std::string slowest_path;
  for (const Input& in : inputs) {
    SCOPED_TRACE(in.path);
    std::string err;
    double t0 = thread_cpu_s();
    LucentStatus st = load_and_render(dev, kCorpus + in.path, err);
    double s = thread_cpu_s() - t0;
    if (s > slowest) slowest = s, slowest_path = in.path;
    EXPECT_LT(s, in.cpu_limit * cpu_scale()) << in.path << " took " << s << " s of CPU";
    if (in.expect_render) {
      EXPECT_EQ(st, LUCENT_OK) << in.path << ": " << err;
      continue;
    }
    EXPECT_NE(st, LUCENT_OK) << in.path << " loaded and rendered";
    EXPECT_FALSE(err.empty()) << in.path << ": no lucent_last_error()";
    std::string name = in.path.substr(in.path.rfind('/') + 1);
    bool named = err.find(name) != std::string::npos ||
                 (!in.names.empty() && err.find(in.names) != std::string::npos);
    EXPECT_TRUE(named) << in.path << ": the error does not name the file: " << err;
    for (const char* word :
         {"bad_alloc", "basic_string", "vector::", "what()", "unknown exception"})
      EXPECT_EQ(err.find(word), std::string::npos) << in.path << ": unclear error: " << err;
  }
  lucent_device_release(dev);
  std::printf(
      "%zu inputs under %s (%zu known memory hogs left to run_cli.py); slowest %.2f s CPU (%s)\n",
      inputs.size(), GetParam().c_str(), known, slowest, slowest_path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Corpus, HostileCapi, testing::Values("sdl/", "gltf/", "glb/", "textures/"),
                         [](const testing::TestParamInfo<std::string>& i) {
                           return i.param.substr(0, i.param.size() - 1);
                         });

}  // namespace
