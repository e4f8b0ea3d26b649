// `lucent` as a stand-in for `povray` on the command line: the same switches
// on the same scene give the same image as the real POV-Ray (skipped when
// povray or the lucent binary is missing), and bad switches are refused.
#include <gtest/gtest.h>

#include "core/image/image_io.h"
#include "core/image/image_metrics.h"
#include "tests/image/image_test_util.h"

namespace lucent {
namespace {

namespace fs = test::fs;
const std::string kLucent = LUCENT_BINARY_DIR "/bin/lucent";
const std::string kScenes = LUCENT_SOURCE_DIR "/reference/scenes";

class PovSwitches : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kLucent)) GTEST_SKIP() << kLucent << " is not built";
  }
  int run(const std::string& program, const std::string& args) const {
    return test::run_shell("cd " + test::shell_quote(dir_.path().string()) + " && " + program + " " +
                           args + " > out.txt 2> err.txt");
  }
  test::ScratchDir dir_{"povswitches"};
};

TEST_F(PovSwitches, SameSwitchesSameImageAsPovRay) {
  if (!test::have_program("povray")) GTEST_SKIP() << "povray is not installed";
  const std::string scene = test::shell_quote(kScenes + "/object_flags.pov");
  for (const std::string sw : {"-A", "+A0.3 -J +R3", "+A0.2 +J +R2", "+A0.3 +AM2 -J +R3", "+A0.1 +AM2 +J +R2",
                               "+A0.05 +AM2 -J +R4", "+A0.3 +AM2 +J0.5 +R1"}) {
    ASSERT_EQ(run(test::shell_quote(kLucent), scene + " +W160 +H120 " + sw + " +Olucent.png"), 0)
        << sw << ": " << test::read_bytes(dir_.file("err.txt"));
    ASSERT_EQ(run("povray", "+I" + scene + " +W160 +H120 " + sw + " -D -V +FN8 +Opov.png"), 0) << sw;
    ImageDiff d = compare_images(read_image(dir_.file("pov.png")), read_image(dir_.file("lucent.png")));
    EXPECT_TRUE(!d.psnr || *d.psnr >= 60.0) << sw << ": PSNR " << *d.psnr;
  }
}

TEST_F(PovSwitches, DefaultOutputIsTheScenesNameAndDeclaresWork) {
  ASSERT_EQ(run(test::shell_quote(kLucent),
                test::shell_quote(kScenes + "/checker_mirror.pov") + " +W32 +H24 Declare=Depth=2"),
            0)
      << test::read_bytes(dir_.file("err.txt"));
  EXPECT_EQ(read_image(dir_.file("checker_mirror.png")).width, 32);
}

TEST_F(PovSwitches, UnknownSwitchesAreRefused) {
  EXPECT_EQ(run(test::shell_quote(kLucent), test::shell_quote(kScenes + "/object_flags.pov") + " +AM3"), 2);
  EXPECT_EQ(run(test::shell_quote(kLucent), test::shell_quote(kScenes + "/object_flags.pov") + " +Zfoo"), 2);
  EXPECT_EQ(run(test::shell_quote(kLucent), "+W10 +H10"), 2);  // no scene
  EXPECT_TRUE(dir_.entries() == (std::vector<std::string>{"err.txt", "out.txt"}));
}

}  // namespace
}  // namespace lucent
