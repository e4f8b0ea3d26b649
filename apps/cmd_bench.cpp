// `lucent bench`: speed against accuracy against POV-Ray. The work is done by
// the Python driver reference/bench/bench.py; this subcommand finds it (the
// LUCENT_BENCH_PY environment variable, the source tree recorded at build time,
// or ../../reference/bench next to the executable), and replaces itself with
// `python3 bench.py --lucent <this executable> ARGS...`.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "apps/commands.h"

namespace lucent::cli {

namespace fs = std::filesystem;

namespace {

fs::path self_executable() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path("lucent") : p;
}

std::vector<fs::path> driver_candidates(const fs::path& self) {
  std::vector<fs::path> out;
  if (const char* env = std::getenv("LUCENT_BENCH_PY"); env && *env) out.emplace_back(env);
#ifdef LUCENT_SOURCE_DIR
  out.push_back(fs::path(LUCENT_SOURCE_DIR) / "reference" / "bench" / "bench.py");
#endif
  out.push_back(self.parent_path() / ".." / ".." / "reference" / "bench" / "bench.py");
  return out;
}

}  // namespace

int cmd_bench(const Args& args) {
  fs::path self = self_executable();
  std::vector<fs::path> candidates = driver_candidates(self);
  fs::path driver;
  for (const fs::path& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) {
      driver = c;
      break;
    }
  }
  if (driver.empty()) {
    std::fprintf(stderr, "lucent bench: cannot find the driver reference/bench/bench.py; looked at:\n");
    for (const fs::path& c : candidates) std::fprintf(stderr, "  %s\n", c.string().c_str());
    std::fprintf(stderr, "set LUCENT_BENCH_PY to its path\n");
    return 2;
  }
  std::vector<std::string> words = {"python3", driver.string(), "--lucent", self.string()};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  execvp("python3", argv.data());
  std::fprintf(stderr, "lucent bench: cannot run python3: %s\n", std::strerror(errno));
  return 2;
}

}  // namespace lucent::cli
