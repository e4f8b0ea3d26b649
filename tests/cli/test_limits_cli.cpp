// The promises of README "Limits and bad input", through the built `lucent`:
// the memory budget (--max-memory) stops an oversized scene with a message
// and lets it through with a bigger budget; each hard limit names itself and
// its value; NaN and infinity in SDL input are errors with file:line:column;
// a render interrupted by SIGINT or SIGTERM leaves the old image byte for byte
// and no temporary file; no output is written over any file the scene read.
// Skipped when the binary is not built.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/image/image_io.h"
#include "tests/image/image_test_util.h"
#include "tests/cli/cli_test_util.h"

namespace lucent {
namespace {

namespace fs = test::fs;
const std::string& kLucent = test::kLucentBinary;
using test::CliRun;
const char* kHeader =
    "#version 3.7;\n"
    "camera { location <0, 0, -5> look_at 0 }\n"
    "light_source { <5, 5, -5> rgb 1 }\n";

class LimitsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kLucent)) GTEST_SKIP() << kLucent << " is not built";
  }
  CliRun run(const std::string& args) const { return test::run_lucent(dir_, args); }
  void scene(const std::string& name, const std::string& body) const {
    test::write_bytes(dir_.file(name), kHeader + body);
  }
  // No ".NAME.tmp-*" file left in the folder.
  bool no_temporaries() const {
    for (const std::string& e : dir_.entries())
      if (e.find(".tmp-") != std::string::npos) return false;
    return true;
  }
  test::ScratchDir dir_{"limitscli"};
};

// A mesh2 of a w x w vertex grid: about 48 * w^2 bytes of scene data, plus
// the scene's copy and Embree's.
std::string grid_mesh(int w) {
  std::string s = "mesh2 {\n  vertex_vectors { " + std::to_string(w * w);
  for (int y = 0; y < w; ++y)
    for (int x = 0; x < w; ++x) s += ", <" + std::to_string(x) + "," + std::to_string(y) + ",0>";
  s += " }\n  face_indices { " + std::to_string(2 * (w - 1) * (w - 1));
  for (int y = 0; y + 1 < w; ++y)
    for (int x = 0; x + 1 < w; ++x) {
      int a = y * w + x;
      s += ", <" + std::to_string(a) + "," + std::to_string(a + 1) + "," + std::to_string(a + w) + ">";
      s += ", <" + std::to_string(a + 1) + "," + std::to_string(a + w + 1) + "," + std::to_string(a + w) + ">";
    }
  s += " }\n  pigment { rgb 1 } scale 0.01 translate <-1, -1, 0>\n}\n";
  return s;
}

TEST_F(LimitsCli, MemoryBudgetStopsABigSceneAndABiggerOneLetsItThrough) {
  scene("big.pov", grid_mesh(300));  // 90,000 vertices, 178,802 triangles
  CliRun small = run("render big.pov -o big.png --width 16 --height 12 --quiet --max-memory 2M");
  EXPECT_EQ(small.status, 1);
  EXPECT_NE(small.err.find("scene building needs about"), std::string::npos) << small.err;
  EXPECT_NE(small.err.find("more than the memory budget of 2.0 MiB (--max-memory)"), std::string::npos)
      << small.err;
  EXPECT_NE(small.err.find("big.pov:"), std::string::npos) << small.err;  // where
  EXPECT_FALSE(fs::exists(dir_.file("big.png")));
  CliRun big = run("render big.pov -o big.png --width 16 --height 12 --quiet --max-memory 1G "
                   "--stats-json s.json");
  ASSERT_EQ(big.status, 0) << big.err;
  EXPECT_TRUE(fs::exists(dir_.file("big.png")));
  std::string js = test::read_bytes(dir_.file("s.json"));
  EXPECT_NE(js.find("\"memory_budget\": 1073741824"), std::string::npos) << js;
}

TEST_F(LimitsCli, EmbreeAllocationsAreChargedToTheBudget) {
  // This scene charges about 29 MiB parsing, 51 MiB once the builder has
  // copied the mesh for Embree, and about 77 MiB at its peak with Embree's BVH:
  // with 60 MiB, Embree's own allocation is refused by the memory monitor and
  // the build fails with the budget's message.
  scene("big.pov", grid_mesh(300));
  CliRun r = run("render big.pov -o big.png --width 16 --height 12 --quiet --max-memory 60M");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("(Embree's BVH), more than the memory budget of 60.0 MiB (--max-memory)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_.file("big.png")));
  r = run("render big.pov -o big.png --width 16 --height 12 --quiet --max-memory 100M --stats-json s.json");
  EXPECT_EQ(r.status, 0) << r.err;
  nlohmann::json js = nlohmann::json::parse(test::read_bytes(dir_.file("s.json")));
  EXPECT_GT(js["memory_charged_peak"].get<uint64_t>(), uint64_t(60) << 20);
  EXPECT_LE(js["memory_charged_peak"].get<uint64_t>(), uint64_t(100) << 20);
}

TEST_F(LimitsCli, DeclaredCountsAreCheckedBeforeAllocating) {
  scene("huge.pov", "mesh2 { vertex_vectors { 1000000000, <0,0,0> } }\n");
  CliRun r = run("render huge.pov -o h.png --quiet --max-memory 4G");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("huge.pov:4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("vertex_vectors of 1000000000 entries"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("more than the memory budget of 4.0 GiB"), std::string::npos) << r.err;
  scene("over.pov", "mesh2 { vertex_vectors { 3000000000, <0,0,0> } }\n");
  r = run("render over.pov -o h.png --quiet");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("kMaxMeshElements"), std::string::npos) << r.err;
}

TEST_F(LimitsCli, DefaultBudgetFollowsTheSmallestLimit) {
  // Under `ulimit -v` (smaller than this machine's memory) the default budget
  // is 3/4 of it.
  std::string cmd = "cd " + test::shell_quote(dir_.path().string()) + " && ulimit -v 4000000 && " +
                    test::shell_quote(kLucent) +
                    " render --demo -o d.png --width 16 --height 12 --quiet --stats-json s.json 2> err.txt";
  ASSERT_EQ(test::run_shell(cmd), 0) << test::read_bytes(dir_.file("err.txt"));
  nlohmann::json js = nlohmann::json::parse(test::read_bytes(dir_.file("s.json")));
  EXPECT_EQ(js["memory_budget"].get<uint64_t>(), uint64_t(4000000) * 1024 / 4 * 3);
}

TEST_F(LimitsCli, AFailedAllocationIsAClearError) {
  // A budget larger than the address space allowed: the film's allocation
  // fails (std::bad_alloc), and lucent says so instead of crashing.
  std::string cmd = "cd " + test::shell_quote(dir_.path().string()) + " && ulimit -v 1500000 && " +
                    test::shell_quote(kLucent) +
                    " render --demo -o big.png --width 16000 --height 16000 --quiet --max-memory 100G"
                    " 2> err.txt";
  EXPECT_EQ(test::run_shell(cmd), 1);
  std::string err = test::read_bytes(dir_.file("err.txt"));
  EXPECT_NE(err.find("out of memory: an allocation failed"), std::string::npos) << err;
  EXPECT_NE(err.find("memory budget of 100.0 GiB"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_.file("big.png")));
}

TEST_F(LimitsCli, BadMemorySizesAreUsageErrors) {
  for (const char* bad : {"lots", "0", "-1G", "4Q", "1e99"}) {
    CliRun r = run(std::string("render --demo -o d.png --max-memory ") + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("--max-memory"), std::string::npos) << r.err;
  }
}

TEST_F(LimitsCli, ImageSizeLimitsNameThemselves) {
  CliRun r = run("render --demo -o d.png --width 65537 --height 10");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("65536"), std::string::npos) << r.err;
  r = run("render --demo -o d.png --width 65536 --height 65536 --quiet");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("kMaxImagePixels"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_.file("d.png")));
  // Within the pixel limit but over a small budget: the framebuffer is checked too.
  r = run("render --demo -o d.png --width 20000 --height 20000 --quiet --max-memory 1G");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("the 20000x20000 image"), std::string::npos) << r.err;
}

TEST_F(LimitsCli, TextureLimitsNameThemselves) {
  write_image(dir_.file("wide.png"), Image(70000, 1, 1, 0.5f));
  scene("wide.pov", "height_field { png \"wide.png\" }\n");
  CliRun r = run("render wide.pov -o w.png --quiet");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("70000x1, more than the limit of 65536 pixels per side (kMaxTextureSide)"),
            std::string::npos)
      << r.err;
  // A texture within the side limit but over the budget: refused before decoding.
  write_image(dir_.file("big.png"), Image(2000, 2000, 3, 0.5f));
  scene("big.pov", "height_field { png \"big.png\" }\n");
  r = run("render big.pov -o b.png --quiet --max-memory 32M");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("(a 2000x2000 image), more than the memory budget of 32.0 MiB"), std::string::npos)
      << r.err;
  r = run("render big.pov -o b.png --quiet --width 8 --height 6 --max-memory 512M");
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST_F(LimitsCli, IncludeAndLoopLimitsNameThemselves) {
  test::write_bytes(dir_.file("self.inc"), "#include \"self.inc\"\n");
  scene("inc.pov", "#include \"self.inc\"\n");
  CliRun r = run("render inc.pov -o i.png --quiet");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("PovOptions::max_include_depth"), std::string::npos) << r.err;
  scene("loop.pov", "#while (1) #end\n");
  r = run("render loop.pov -o l.png --quiet");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("loop ran more than 1000000 times (PovOptions::max_loop_iterations)"),
            std::string::npos)
      << r.err;
}

TEST_F(LimitsCli, RecursiveMacrosStopAtTheMacroDepth) {
  scene("rec.pov", "#macro R(N) R(N + 1) #end\nR(0)\n");
  CliRun r = run("render rec.pov -o r.png --quiet");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("max_macro_depth"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rec.pov:4:"), std::string::npos) << r.err;
}

TEST_F(LimitsCli, NanAndInfinityInSdlAreErrorsWithTheirPlace) {
  struct Case {
    const char* body;
    const char* expect;
  };
  // sqrt(-1) and ln(0) are POV-Ray's own parse errors; the others are where
  // POV-Ray goes on with a poisoned value and Lucent stops.
  for (Case c : {Case{"sphere { 0, sqrt(-1) }\n", "sqrt"}, Case{"sphere { 0, ln(0) }\n", "ln"},
                 Case{"sphere { 0, 1e400 }\n", "finite"}, Case{"sphere { 0, pow(10, 400) }\n", "finite"},
                 Case{"sphere { 0, 1/0 }\n", "zero"},
                 Case{"sphere { <0, 1/0, 0>, 1 }\n", "zero"},
                 Case{"sphere { 0, 1 pigment { rgb <1e400, 0, 0> } }\n", "finite"}}) {
    scene("nan.pov", c.body);
    CliRun r = run("render nan.pov -o n.png --quiet");
    EXPECT_EQ(r.status, 1) << c.body;
    EXPECT_NE(r.err.find("nan.pov:4:"), std::string::npos) << c.body << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.body << r.err;
    EXPECT_FALSE(fs::exists(dir_.file("n.png"))) << c.body;
  }
}

TEST_F(LimitsCli, OutputIsNeverAFileTheSceneRead) {
  test::write_bytes(dir_.file("inc.inc"), "#declare R = 1;\n");
  scene("s.pov", "#include \"inc.inc\"\nheight_field { png \"hf.png\" pigment { rgb R } translate -0.5 }\n");
  write_image(dir_.file("hf.png"), test::random_8bit_image(4, 4, 1));
  const std::string inc = test::read_bytes(dir_.file("inc.inc"));
  const std::string hf = test::read_bytes(dir_.file("hf.png"));
  for (const std::string& target : {std::string("hf.png"), std::string("./hf.png"), dir_.file("hf.png")}) {
    CliRun r = run("render s.pov --quiet --width 8 --height 6 -o " + test::shell_quote(target));
    EXPECT_EQ(r.status, 1) << target;
    EXPECT_NE(r.err.find("refusing to write"), std::string::npos) << target << r.err;
  }
  // The statistics file takes any name: the include is protected there too.
  CliRun r = run("render s.pov --quiet --width 8 --height 6 -o ok.png --stats-json inc.inc");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("refusing to write 'inc.inc'"), std::string::npos) << r.err;
  EXPECT_EQ(test::read_bytes(dir_.file("inc.inc")), inc);
  EXPECT_EQ(test::read_bytes(dir_.file("hf.png")), hf);
  EXPECT_FALSE(fs::exists(dir_.file("ok.png")));  // refused before rendering
  EXPECT_TRUE(no_temporaries());
  r = run("render s.pov --quiet --width 8 --height 6 -o ok.png");
  EXPECT_EQ(r.status, 0) << r.err;
  // A scene's own #fopen ... write may not overwrite what it read either.
  scene("w.pov", "#fopen F \"inc.inc\" read #fclose F\n#fopen G \"inc.inc\" write\n");
  r = run("render w.pov -o w.png --quiet");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("the scene has read it"), std::string::npos) << r.err;
  EXPECT_EQ(test::read_bytes(dir_.file("inc.inc")), inc);
}

TEST_F(LimitsCli, GltfBuffersAreInputsToo) {
  // A one-triangle glTF with an external buffer.
  std::string bin(36 + 6, '\0');
  float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  uint16_t idx[3] = {0, 1, 2};
  std::memcpy(bin.data(), pos, 36);
  std::memcpy(bin.data() + 36, idx, 6);
  test::write_bytes(dir_.file("tri.bin"), bin);
  test::write_bytes(dir_.file("tri.gltf"), R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
    "nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
    "buffers":[{"uri":"tri.bin","byteLength":42}],
    "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
                 {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})");
  CliRun r = run("render tri.gltf --quiet --width 8 --height 6 -o tri.png --stats-json tri.bin");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("refusing to write 'tri.bin'"), std::string::npos) << r.err;
  EXPECT_EQ(test::read_bytes(dir_.file("tri.bin")), bin);
  r = run("render tri.gltf --quiet --width 8 --height 6 -o tri.png");
  EXPECT_EQ(r.status, 0) << r.err;
  // glTF accessors are charged to the budget before they are read.
  r = run("render tri.gltf --quiet --width 8 --height 6 -o tri2.png --max-memory 64");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("tri.gltf: meshes[0].primitives[0].attributes.POSITION: scene building needs "
                       "about 72 bytes (accessor 0, 3 elements), more than the memory budget of 64 bytes"),
            std::string::npos)
      << r.err;
}

// Starts `lucent` in the scratch folder, waits `delay`, sends `sig`, and
// returns its exit status.
int run_and_signal(const std::string& dir, const std::vector<std::string>& args, int sig,
                   std::chrono::milliseconds delay) {
  pid_t pid = fork();
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(120);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(kLucent.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(kLucent.c_str(), argv.data());
    _exit(121);
  }
  std::this_thread::sleep_for(delay);
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

TEST_F(LimitsCli, SignalsDuringARenderLeaveTheOldImageIntact) {
  CliRun first = run("render --demo -o keep.png --width 32 --height 24 --quiet");
  ASSERT_EQ(first.status, 0) << first.err;
  const std::string before = test::read_bytes(dir_.file("keep.png"));
  ASSERT_FALSE(before.empty());
  for (int sig : {SIGINT, SIGTERM}) {
    // A render of several seconds (4096x3072 with 16 samples a pixel), stopped after 1.5 s.
    int status = run_and_signal(dir_.path().string(),
                                {"render", "--demo", "-o", "keep.png", "--width", "4096", "--height",
                                 "3072", "--spp", "16", "--quiet"},
                                sig, std::chrono::milliseconds(1500));
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
    EXPECT_EQ(test::read_bytes(dir_.file("keep.png")), before) << "signal " << sig;
    EXPECT_TRUE(no_temporaries()) << "signal " << sig;
  }
}

}  // namespace
}  // namespace lucent
