// What the tests that start the built `lucent` binary share: its path and one
// run in a scratch folder with stdout and stderr captured.
#pragma once

#include <string>

#include "tests/image/image_test_util.h"

namespace lucent::test {

inline const std::string kLucentBinary = LUCENT_BINARY_DIR "/bin/lucent";

struct CliRun {
  int status;
  std::string out, err;
};

// Runs `lucent ARGS` (ARGS as a shell would split them) with `dir` as the
// current folder; stdout and stderr go to out.txt and err.txt there.
inline CliRun run_lucent(const ScratchDir& dir, const std::string& args) {
  std::string cmd = "cd " + shell_quote(dir.path().string()) + " && " + shell_quote(kLucentBinary) +
                    " " + args + " > out.txt 2> err.txt";
  int status = run_shell(cmd);
  return {status, read_bytes(dir.file("out.txt")), read_bytes(dir.file("err.txt"))};
}

}  // namespace lucent::test
