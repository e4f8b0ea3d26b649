// `lucent` reading POV-Ray INI files the way `povray file.ini` does: options,
// switches inside the file, comments, [sections] chosen as file.ini[name],
// several INI files and switches where the later wins, the clock values an
// animation gives a frame, unknown keys (one warning each) and bad values
// (file:line and the offending text). Drives the built binary; skipped when it
// is not built.
#include <gtest/gtest.h>

#include <fstream>

#include "core/image/image_io.h"
#include "tests/image/image_test_util.h"

namespace lucent {
namespace {

namespace fs = test::fs;
const std::string kLucent = LUCENT_BINARY_DIR "/bin/lucent";

// A scene that shows the values it was given in its #debug output and in
// its image (the sphere's red is the clock).
const char* kScene =
    "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
    "#ifndef (Foo) #declare Foo = 0; #end\n"
    "#debug concat(\"clock=\", str(clock,0,3), \" on=\", str(clock_on,0,0), \" frame=\", str(frame_number,0,0),"
    " \" delta=\", str(clock_delta,0,3), \" w=\", str(image_width,0,0), \" foo=\", str(Foo,0,1), \"\\n\")\n"
    "camera { location <0,0,-3> look_at 0 }\n"
    "background { rgb <clock, 0, 0> }\n";

class PovIni : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kLucent)) GTEST_SKIP() << kLucent << " is not built";
    write("s.pov", kScene);
  }
  void write(const std::string& name, const std::string& text) const { std::ofstream(dir_.file(name)) << text; }
  int run(const std::string& args) {
    int rc = test::run_shell("cd " + test::shell_quote(dir_.path().string()) + " && " + test::shell_quote(kLucent) +
                             " " + args + " --quiet > out.txt 2> err.txt");
    err_ = test::read_bytes(dir_.file("err.txt"));
    return rc;
  }
  bool said(const std::string& s) const { return err_.find(s) != std::string::npos; }
  test::ScratchDir dir_{"povini"};
  std::string err_;
};

TEST_F(PovIni, OptionsSwitchesCommentsAndSections) {
  write("a.ini",
        "; a comment\n"
        "// another comment\n"
        "# and another\n"
        "Input_File_Name=s.pov\n"
        "Width=64   ; trailing comment\n"
        "height = 48\n"
        "Declare=Foo=2.5\n"
        "Clock=0.25\n"
        "Output_File_Type=N\n"
        "Bits_Per_Color=16\n"
        "+A0.2 -J\n"
        "[Big]\n"
        "Width=100\n"
        "Output_File_Name=big_out\n"
        "[Other]\n"
        "Width=7\n");
  ASSERT_EQ(run("a.ini"), 0) << err_;
  EXPECT_TRUE(said("clock=0.250 on=0 frame=0 delta=0.000 w=64 foo=2.5")) << err_;
  Image img = read_image(dir_.file("s.png"));  // POV-Ray's default name: the scene's
  EXPECT_EQ(img.width, 64);
  EXPECT_EQ(img.height, 48);
  // A section (matched without regard to case) adds to the lines before the
  // first section; the other sections are skipped; +K after it wins.
  ASSERT_EQ(run("'a.ini[big]' +K0.75"), 0) << err_;
  EXPECT_TRUE(said("clock=0.750 on=0 frame=0 delta=0.000 w=100")) << err_;
  EXPECT_EQ(read_image(dir_.file("big_out.png")).width, 100);
  EXPECT_EQ(read_image(dir_.file("big_out.png")).height, 48);
}

TEST_F(PovIni, LaterSettingsWin) {
  write("one.ini", "Input_File_Name=s.pov\nWidth=20\nHeight=10\nOutput_File_Name=one.png\n");
  write("two.ini", "Width=30\n");
  ASSERT_EQ(run("one.ini two.ini +H12"), 0) << err_;
  Image img = read_image(dir_.file("one.png"));
  EXPECT_EQ(img.width, 30);
  EXPECT_EQ(img.height, 12);
  ASSERT_EQ(run("+W40 one.ini"), 0) << err_;  // the INI file comes later here
  EXPECT_EQ(read_image(dir_.file("one.png")).width, 20);
  ASSERT_EQ(run("one.ini Width=50 Declare=Foo=1"), 0) << err_;  // INI options on the command line
  EXPECT_EQ(read_image(dir_.file("one.png")).width, 50);
  EXPECT_TRUE(said("foo=1.0")) << err_;
  // An INI file may name another INI file and the scene as plain lines.
  write("outer.ini", "two.ini\ns.pov\nOutput_File_Name=outer.png\nHeight=9\n");
  ASSERT_EQ(run("outer.ini"), 0) << err_;
  EXPECT_EQ(read_image(dir_.file("outer.png")).width, 30);
}

TEST_F(PovIni, AnimationFrameClock) {
  write("anim.ini", "Input_File_Name=s.pov\nWidth=16\nHeight=12\nInitial_Frame=1\nFinal_Frame=10\n"
                    "Initial_Clock=0\nFinal_Clock=1\n");
  ASSERT_EQ(run("anim.ini +SF4"), 0) << err_;
  // POV-Ray's arithmetic: clock_delta = 1/9, frame 4 at clock 3/9; the file
  // gets the frame number, padded to the digits of the last frame.
  EXPECT_TRUE(said("clock=0.333 on=1 frame=4 delta=0.111 w=16")) << err_;
  EXPECT_TRUE(said("Lucent renders one frame, frame 4")) << err_;
  EXPECT_EQ(read_image(dir_.file("s04.png")).width, 16);
  ASSERT_EQ(run("s.pov +W8 +H8 +KFI0 +KFF4 +KI1 +KF3"), 0) << err_;
  EXPECT_TRUE(said("clock=1.000 on=1 frame=0 delta=0.500")) << err_;
  EXPECT_TRUE(fs::exists(dir_.file("s0.png")));
}

TEST_F(PovIni, WarningsForUnknownKeysAndUnsupportedSettings) {
  write("w.ini", "Input_File_Name=s.pov\nWidth=8\nHeight=8\nBogus_Key=1\nBogus_Key=2\nDisplay=off\n"
                 "Verbose=on\nQuality=4\nAntialias=on\nSampling_Method=2\n");
  ASSERT_EQ(run("w.ini"), 0) << err_;
  EXPECT_TRUE(said("w.ini:4: unknown option 'Bogus_Key'; ignored")) << err_;
  EXPECT_EQ(err_.find("Bogus_Key", err_.find("Bogus_Key") + 1), std::string::npos) << "warned twice: " << err_;
  EXPECT_FALSE(said("Display")) << err_;  // no effect on the image: accepted quietly
  EXPECT_TRUE(said("quality 4 (+Q)")) << err_;
  EXPECT_FALSE(said("method 2")) << err_;  // method 2 is implemented
}

TEST_F(PovIni, BadInputNamesFileLineAndText) {
  write("bad.ini", "Input_File_Name=s.pov\n\nWidth=abc\n");
  EXPECT_EQ(run("bad.ini"), 2);
  EXPECT_TRUE(said("bad.ini:3: error: expected a number for Width, found 'abc'")) << err_;
  write("bad2.ini", "Input_File_Name=s.pov\n+Wxyz\n");
  EXPECT_EQ(run("bad2.ini"), 2);
  EXPECT_TRUE(said("bad2.ini:2: error: bad number in '+Wxyz'")) << err_;
  write("bad3.ini", "[unclosed\n");
  EXPECT_EQ(run("bad3.ini"), 2);
  EXPECT_TRUE(said("bad3.ini:1: error: section name has no closing ']': '[unclosed'")) << err_;
  write("good.ini", "Width=8\n[Yes]\nHeight=8\n");
  EXPECT_EQ(run("s.pov 'good.ini[Nope]'"), 2);
  EXPECT_TRUE(said("has no section [Nope]")) << err_;
  EXPECT_EQ(run("missing.ini"), 2);
  EXPECT_TRUE(said("cannot open INI file 'missing.ini'")) << err_;
  write("loop.ini", "loop.ini\n");
  EXPECT_EQ(run("loop.ini"), 2);
  EXPECT_TRUE(said("INI files nested too deep")) << err_;
}

}  // namespace
}  // namespace lucent
