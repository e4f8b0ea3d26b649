// The command line's entry (commands.h run_cli): dispatches to the
// subcommands in apps/cmd_*.cpp and turns any escaped error into a one-line
// message and a non-zero exit. main.cpp (`lucent`) and reference's
// lucent_ref_main.cpp (`lucent-ref`) call it.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "apps/commands.h"
#include "core/base/input_files.h"
#include "apps/option_parser.h"
#include "apps/pov_switches.h"

namespace {

void print_usage() {
  std::fputs(
      "usage: lucent <command> [options]\n"
      "  render SCENE -o OUT.png [options]   render a scene (SCENE may be --demo or --builtin NAME)\n"
      "  SCENE.pov|FILE.ini[SECTION] [+W.. +H.. +A[t] -J Key=Value …]\n"
      "                                      render as povray would: its switches (+I +O +W +H +A\n"
      "                                      +AM +R +J +L +WT +FN[16] +FE +K +KI +KF +KFI +KFF +SF\n"
      "                                      +Q), INI files and INI options (Width=, Declare=, ...);\n"
      "                                      later ones win\n"
      "  diff A B [--json] [--heatmap OUT.png] [--fail-psnr DB] [--fail-fraction F --fail-threshold T]\n"
      "                                      compare two images\n"
      "  bench [--suite pov|corpus|gltf|mesh|all] [--scenes A B ...] [--repeats N] [--out DIR]\n"
      "                                      error against time, Lucent vs POV-Ray (needs povray),\n"
      "                                      POV-Ray's sample scenes, the path tracer's spp, mesh\n"
      "                                      rays vs bare Embree ('lucent bench --help': all options)\n"
      "Run 'lucent <command> --help' for a command's options.\n",
      stdout);
}

}  // namespace

namespace lucent::cli {

int run_cli(int argc, char** argv) {
  InputFileLog inputs;  // INI files and everything a scene reads: never overwritten
  if (argc < 2) {
    // No command: render the demo scene, and say so, into a file name that is
    // not taken yet (never over a file the user already has).
    std::string out = "demo.png";
    for (int i = 1; std::filesystem::exists(out) && i < 1000; ++i) out = "demo-" + std::to_string(i) + ".png";
    std::fprintf(stderr, "lucent: no scene given; rendering the built-in demo scene to %s\n", out.c_str());
    return cmd_render({"--demo", "-o", out});
  }
  std::string command = argv[1];
  Args args(argv + 2, argv + argc);
  try {
    if (command == "render") return cmd_render(args);
    Args all(argv + 1, argv + argc);
    if (looks_like_pov_invocation(all)) return cmd_render(translate_pov_switches(all));
    if (command == "diff") return cmd_diff(args);
    if (command == "bench") return cmd_bench(args);
    if (command == "--help" || command == "-h" || command == "help") {
      print_usage();
      return 0;
    }
    std::fprintf(stderr, "lucent: unknown command '%s'\n", command.c_str());
    print_usage();
    return 2;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lucent: %s\n", e.what());
    return 1;
  }
}

}  // namespace lucent::cli
