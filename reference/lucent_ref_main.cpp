// `lucent-ref`: the command line with the reference scenes built in, for the
// tests and the report tool (reference/make_report.py renders each C++ twin
// with `lucent-ref render --builtin NAME`). The shipped `lucent` leaves them
// out; everything else is the same code (apps/, lucent_cli).
#include "apps/commands.h"
#include "apps/scene_catalog.h"
#include "reference/builtin_scenes.h"

int main(int argc, char** argv) {
  std::vector<lucent::cli::CatalogScene> scenes;
  for (const lucent::BuiltinScene& s : lucent::builtin_scenes())
    scenes.push_back({s.name, s.description, s.build});
  lucent::cli::add_catalog_scenes(scenes);
  return lucent::cli::run_cli(argc, argv);
}
