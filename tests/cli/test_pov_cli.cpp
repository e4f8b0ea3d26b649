// `lucent render SCENE.pov`: a .pov scene renders, --declare and -L reach the
// parser, and a parse error prints a compiler-style diagnostic, exits 1 and
// writes no image.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

struct CliResult {
  int code;
  std::string err;
};

CliResult lucent(const fs::path& dir, const std::string& args) {
  fs::path err = dir / "stderr.txt";
  std::string cmd = "cd '" + dir.string() + "' && '" + std::string(LUCENT_BINARY_DIR) +
                    "/bin/lucent' " + args + " 2>'" + err.string() + "' >/dev/null";
  int status = std::system(cmd.c_str());
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WEXITSTATUS(status), ss.str()};
}

class PovCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lucent_pov_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "inc");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  fs::path dir_;
};

TEST_F(PovCli, RendersWithDeclaresAndIncludePaths) {
  write("inc/size.inc", "#declare R = 1;\n");
  write("scene.pov",
        "#include \"size.inc\"\n#ifndef (Colour) #error \"Colour not declared\" #end\n"
        "camera { location -5*z look_at 0 }\nlight_source { <1, 5, -5> rgb 1 }\n"
        "sphere { 0, R pigment { rgb Colour } }\n");
  CliResult r = lucent(dir_, "render scene.pov -o out.png --width 16 --height 12 --quiet --declare Colour=0.5 -L inc");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "out.png"));
  CliResult missing = lucent(dir_, "render scene.pov -o out2.png --width 16 --height 12 --quiet -L inc");
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("scene.pov:2:18: error: #error: Colour not declared"), std::string::npos)
      << missing.err;
  EXPECT_FALSE(fs::exists(dir_ / "out2.png"));
}

TEST_F(PovCli, ParseErrorPrintsTheLineAndACaret) {
  write("bad.pov", "sphere {\n  <0, 0, 0>, 1\n  pigment { rgb <1, 0, 0> }\n  wobble\n}\n");
  CliResult r = lucent(dir_, "render bad.pov -o out.png --quiet");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("bad.pov:4:3: error: unexpected 'wobble' in sphere\n  wobble\n  ^\n"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out.png"));
  CliResult usage = lucent(dir_, "render bad.pov -o out.png --declare =3");
  EXPECT_EQ(usage.code, 2);
}

}  // namespace
