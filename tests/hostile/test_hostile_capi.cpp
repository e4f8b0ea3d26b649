// The hostile-input corpus through the C ABI, as the Blender addon loads a
// scene: every input of tests/hostile/MANIFEST.json (those not marked
// "capi": false) goes to lucent_scene_load_file in this one process, which
// must fail (at the load, or at a one-sample 16x12 render of what loaded) with
// a non-empty lucent_last_error() naming the file (or succeed, for the few
// marked "expect": "render"), within a bound on the thread's CPU time, and the
// process must survive the whole category. The device's memory budget is
// kMemoryBudget (768 MiB), as run_cli.py gives the command line: the inputs
// that would take GiBs (10^6 spheres, a union doubled 41 times) must be
// stopped by it with a clear error. One test per format folder, so ctest can
// run them side by side. Under AddressSanitizer the inputs marked "slow" (they
// run to a limit for seconds: 30-90 s each under ASan) are left out, as
// run_cli.py leaves them out; the release build runs every one.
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
const uint64_t kMemoryBudget = uint64_t(768) << 20;  // run_cli.py's --max-memory

struct Input {
  std::string path, category, names;
  bool expect_render = false;
  double cpu_limit = 10.0;
};

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

// The inputs of one format folder; `left_out` counts the slow ones a
// sanitizer build skips.
std::vector<Input> inputs_with_prefix(const std::string& prefix, size_t& left_out) {
  std::ifstream f(kCorpus + "MANIFEST.json");
  nlohmann::json doc = nlohmann::json::parse(f);
  std::vector<Input> out;
  for (const auto& e : doc.at("files")) {
    if (e.value("support", false) || !e.value("capi", true)) continue;
    Input in;
    in.path = e.at("path").get<std::string>();
    in.category = e.at("category").get<std::string>();
    if (in.category.rfind(prefix, 0) != 0) continue;
    if (kSanitized && e.contains("slow")) {
      ++left_out;
      continue;
    }
    in.names = e.value("names", std::string());
    in.expect_render = e.value("expect", std::string("error")) == "render";
    in.cpu_limit = e.value("cpu_limit", 10.0);
    out.push_back(in);
  }
  return out;
}

// LUCENT_HOSTILE_CPU_SCALE multiplies the CPU bounds; by default 3 under
// AddressSanitizer (2-3x slower), as run_cli.py does, else 1.
double cpu_scale() {
  const char* s = std::getenv("LUCENT_HOSTILE_CPU_SCALE");
  return s && std::atof(s) > 0 ? std::atof(s) : kSanitized ? 3.0 : 1.0;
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
  size_t left_out = 0;
  std::vector<Input> inputs = inputs_with_prefix(GetParam(), left_out);
  ASSERT_GE(inputs.size(), 10u) << "too few inputs under " << GetParam();
  LucentDevice* dev = nullptr;
  ASSERT_EQ(lucent_device_create(1, &dev), LUCENT_OK) << lucent_last_error();
  ASSERT_EQ(lucent_device_set_memory_limit(dev, kMemoryBudget), LUCENT_OK) << lucent_last_error();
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
      "%zu inputs under %s (%zu slow ones left out under the sanitizer); slowest %.2f s CPU (%s)\n",
      inputs.size(), GetParam().c_str(), left_out, slowest, slowest_path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Corpus, HostileCapi, testing::Values("sdl/", "gltf/", "glb/", "textures/"),
                         [](const testing::TestParamInfo<std::string>& i) {
                           return i.param.substr(0, i.param.size() - 1);
                         });

}  // namespace
