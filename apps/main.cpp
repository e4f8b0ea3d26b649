// `lucent`: the shipped command line (commands.h). Its only built-in scene is
// the demo; the reference scenes are in `lucent-ref` (reference/).
#include "apps/commands.h"

int main(int argc, char** argv) {
  return lucent::cli::run_cli(argc, argv);
}
