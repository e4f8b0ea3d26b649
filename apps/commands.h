// The subcommands of the `lucent` command line. Each takes the arguments after
// its name and returns the process exit code; each prints its own errors.
#pragma once

#include <string>
#include <vector>

namespace lucent::cli {

using Args = std::vector<std::string>;

int cmd_render(const Args& args);
int cmd_diff(const Args& args);
int cmd_bench(const Args& args);  // execs reference/bench/bench.py

// The whole command line: `lucent <command> ...` (argv as main gets it).
int run_cli(int argc, char** argv);

}  // namespace lucent::cli
