// libFuzzer target: the POV-Ray SDL lexer and parser (lucent::load_pov_scene).
// The input is written to a per-process temporary folder as scene.pov and
// parsed with every file access confined to that folder (no include paths,
// no system include folder, PovOptions::sandbox_dir), so #include, #fopen,
// #read, #write and height_field can neither read nor write outside it.
// Nothing is rendered.
#include <cstddef>
#include <cstdint>

#include "core/base/error.h"
#include "importers/pov/pov_importer.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lucent::fuzz::clear_sandbox();
  std::string path = lucent::fuzz::write_input("scene.pov", data, size);
  lucent::PovOptions opts;
  opts.include_paths.clear();
  opts.system_include_path.clear();
  opts.sandbox_dir = lucent::fuzz::sandbox();
  // Smaller limits than the defaults (1,000,000 loop iterations, 10,000,000
  // array elements, 50,000,000 tokens, 4 GiB), so that a loop or a big array
  // ends in milliseconds with the limit's error and the fuzzer keeps
  // exploring instead of reporting a timeout or running out of memory. The
  // limits themselves are what is tested here: each must stop the parser.
  opts.max_loop_iterations = 10000;
  opts.max_array_elements = 100000;
  opts.max_tokens = 2000000;
  opts.max_scene_bytes = uint64_t(256) << 20;
  opts.warning_sink = [](const lucent::PovWarning&) {};
  try {
    lucent::SceneDesc scene = lucent::load_pov_scene(path, opts);
    (void)scene;
  } catch (const lucent::Error&) {
    // A clear error is the expected outcome for most inputs. Any other
    // exception escapes and is a finding.
  }
  return 0;
}
