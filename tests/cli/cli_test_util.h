// What the tests that start the built `lucent` binary share: its path and one
// run in a scratch folder with stdout and stderr captured.
#pragma once

#include <string>

#include "tests/image/image_test_util.h"

namespace lucent::test {

inline const std::string kLucentBinary = LUCENT_BINARY_DIR "/bin/lucent";
// The same command line with the reference scenes built in (reference/).
inline const std::string kLucentRefBinary = LUCENT_BINARY_DIR "/bin/lucent-ref";

struct CliRun {
  int status;
  std::string out, err;
};

// Runs `lucent ARGS` (ARGS as a shell would split them) with `dir` as the
// current folder; stdout and stderr go to out.txt and err.txt there.
inline CliRun run_lucent(const ScratchDir& dir, const std::string& args,
                         const std::string& binary = kLucentBinary) {
  std::string cmd = "cd " + shell_quote(dir.path().string()) + " && " + shell_quote(binary) +
                    " " + args + " > out.txt 2> err.txt";
  int status = run_shell(cmd);
  return {status, read_bytes(dir.file("out.txt")), read_bytes(dir.file("err.txt"))};
}

}  // namespace lucent::test
