// `lucent render`: parse the options, load or build the scene, render it,
// write the image atomically, and print the statistics (also as JSON).
#include <signal.h>
#include <unistd.h>

#include <tbb/global_control.h>

#include <atomic>
#include <optional>
#include <cctype>
#include <csignal>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "apps/commands.h"
#include "apps/option_parser.h"
#include "core/base/error.h"
#include "core/base/input_files.h"
#include "core/base/limits.h"
#include "core/base/memory_budget.h"
#include "core/image/image_io.h"
#include "core/image/temp_file.h"
#include "core/render/renderer.h"
#include "core/render/auto_settings.h"
#include "core/render/integrator_choice.h"
#include "core/scene/scene.h"
#include "apps/scene_catalog.h"
#include "importers/pov/pov_diagnostics.h"
#include "importers/scene_loader.h"

namespace lucent::cli {

namespace {

const char* kRenderUsage =
    "usage: lucent render SCENE -o OUT.png [options]\n"
    "  SCENE                 a scene file, --demo (the built-in default scene),\n"
    "                        or --builtin NAME (see --list-builtins)\n"
    "  -o, --output FILE     output image: .png (8/16-bit sRGB, as POV-Ray), .exr (linear)\n"
    "  --width W --height H  image size (default 320x240)\n"
    "  --aa none|adaptive|stratified|contrast   antialiasing (default none: one sample per\n"
    "                        pixel centre; contrast: Lucent's own adaptive sampler, centres then\n"
    "                        stratified rounds where neighbours differ by --aa-threshold, up to\n"
    "                        --aa-depth - 1 rounds of 2x2, 4x4, ...)\n"
    "  --aa-threshold T      adaptive threshold, as POV-Ray +A<T> (default 0.3)\n"
    "  --aa-depth D          adaptive depth, as POV-Ray +R<D> (default 3)\n"
    "  --aa-method 1|2       adaptive method, as POV-Ray +AM<n> (default 1)\n"
    "  --jitter              jitter adaptive samples (POV-Ray +J)\n"
    "  --jitter-amount A     jitter amount, as POV-Ray +J<A> (default 1)\n"
    "  --aa-gamma G          gamma of the adaptive colour test, as POV-Ray +AG<G> (default 2.5)\n"
    "  --integrator whitted|path|auto   how to render (default auto: Whitted when the scene\n"
    "                        needs only what Whitted gives, the path tracer otherwise)\n"
    "  --auto                let Lucent choose every quality setting not given: integrator,\n"
    "                        antialiasing (a small pilot render decides), recursion depth,\n"
    "                        path-tracer samples (a pilot measures the noise); see --explain\n"
    "  --explain             print each decision (integrator, antialiasing, depth, samples,\n"
    "                        acceleration, shapes, passes) and its reason\n"
    "  --spp N               samples per pixel: the path tracer's (default 64); for Whitted,\n"
    "                        N stratified samples (implies --aa stratified)\n"
    "  --progressive         path tracer: passes of 1, 1, 2, 4, ... samples, the output file\n"
    "                        rewritten after each pass\n"
    "  --max-bounces N --max-diffuse N --max-glossy N --max-transmission N --max-transparent N\n"
    "                        path depth limits (defaults as Cycles: 12, 4, 4, 12, 8)\n"
    "  --clamp-indirect X    path tracer: clamp indirect samples to luminance X (default off)\n"
    "  --max-depth N         override the scene's max_trace_level\n"
    "  --radiosity-reference POV-Ray radiosity without its irradiance cache: rays gathered\n"
    "                        afresh at every point (slow; the cache's reference)\n"
    "  --radiosity-samples N the reference gather's rays per point (default 256; implies\n"
    "                        --radiosity-reference)\n"
    "  --radiosity-deeper-samples M   ... per point below the first level (default 1)\n"
    "  --threads N           worker threads (default: all cores)\n"
    "  --max-memory SIZE     memory budget for building the scene (meshes, textures, BVH):\n"
    "                        bytes or 512M, 4G, ...; default 3/4 of the physical memory or\n"
    "                        of the cgroup limit, whichever is smaller\n"
    "  --seed S              sampling seed (stratified jitter)\n"
    "  --bits 8|16           PNG bit depth (default 8)\n"
    "  --stats-json FILE     write the statistics as JSON\n"
    "  --quiet               no progress and no statistics on stdout\n"
    "  --declare NAME=VALUE  declare NAME before a .pov scene is read (POV-Ray Declare=)\n"
    "  --clock T             the scene's clock value for a still image (POV-Ray +K<T>)\n"
    "  --frame N --frames I:F --clock-range A:B\n"
    "                        frame N of an animation of frames I..F with clock A..B: sets\n"
    "                        clock, clock_delta, clock_on, frame_number, ... as POV-Ray does\n"
    "  -L PATH               also search PATH for #include files\n"
    "  --strict              unsupported POV-Ray features are errors, not warnings\n"
    "  --pov-compat          POV-Ray 3.7's semantics and defaults (always on for .pov\n"
    "                        scenes: Lucent's own options change an image only when given)\n"
    "  --list-builtins       list the built-in scenes\n"
    "  glTF scenes (.gltf, .glb):\n"
    "  --gltf-scene N        render scene N of the file (default: its `scene`, else 0)\n"
    "  --camera N            use camera N (default: the first the scene places, else one\n"
    "                        framing the scene, looking down -Z)\n"
    "  --env FILE            equirectangular environment image (.hdr, .exr; linear)\n"
    "  --env-color R,G,B     constant environment colour (default 1,1,1 when there are\n"
    "                        no lights and no --env)\n"
    "  --env-strength S      scales the environment (default 1)\n";

// SIGINT and SIGTERM during a render: the handler only raises this flag (an
// atomic store is async-signal-safe); the render stops at its next block or
// pass, nothing is written (a write under way finishes first, so no temporary
// file is left behind) and lucent exits with 128 + the signal.
std::atomic<bool> g_cancel{false};
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int sig) {
  g_signal = sig;
  g_cancel.store(true);
}

// Installs on_stop_signal for SIGINT and SIGTERM while alive.
class StopSignals {
 public:
  StopSignals() {
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

struct RenderOptions {
  std::string scene;    // file path
  std::string builtin;  // or a built-in scene
  std::string output;
  std::string stats_json;
  RenderSettings settings;
  PovOptions pov;
  GltfOptions gltf;
  int bits = 8;
  uint64_t max_memory = 0;  // 0: default_memory_limit()
  bool quiet = false;
  bool explain = false;
  bool auto_settings = false;
  AutoGiven given;  // what --auto must leave as it is
  std::vector<AutoDecision> decisions;
};

// Progress on a terminal: a bar redrawn in place; otherwise a line every few seconds.
class ProgressReporter {
 public:
  explicit ProgressReporter(bool enabled) : enabled_(enabled), tty_(isatty(STDERR_FILENO)) {}
  void operator()(double fraction) {
    if (!enabled_) return;
    auto now = std::chrono::steady_clock::now();
    if (tty_) {
      int filled = int(fraction * 40.0 + 0.5);
      std::fprintf(stderr, "\r[%s%s] %5.1f%%", std::string(size_t(filled), '#').c_str(),
                   std::string(size_t(40 - filled), ' ').c_str(), fraction * 100.0);
      if (fraction >= 1.0) std::fputc('\n', stderr);
    } else if (fraction >= 1.0 || now - last_ > std::chrono::seconds(5)) {
      std::fprintf(stderr, "lucent: %.0f%% rendered\n", fraction * 100.0);
      last_ = now;
    }
    std::fflush(stderr);
  }

 private:
  bool enabled_, tty_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

void print_stats(const RenderStats& s, const std::string& output) {
  std::printf("wrote %s\n", output.c_str());
  std::printf("  image        %dx%d, %d threads\n", s.width, s.height, s.threads);
  if (!s.explanation.empty()) std::printf("  integrator   %s\n", s.explanation.front().c_str());
  if (s.path_spp) std::printf("  path         %d samples per pixel\n", s.path_spp);
  std::printf("  time         %.3f s render, %.3f s scene build\n", s.seconds, s.build_seconds);
  std::printf("  rays         %llu total: %llu camera, %llu reflected, %llu refracted, %llu shadow\n",
              (unsigned long long)s.total_rays(), (unsigned long long)s.camera_rays,
              (unsigned long long)s.reflected_rays, (unsigned long long)s.refracted_rays,
              (unsigned long long)s.shadow_rays);
  if (s.radiosity_rays)
    std::printf("  radiosity    %llu gather rays\n", (unsigned long long)s.radiosity_rays);
  if (s.radiosity_gathered || s.radiosity_passes)
    std::printf("  rad. cache   %llu samples gathered, %llu reused; pretrace %d passes, %llu rays, "
                "%.3f s\n",
                (unsigned long long)s.radiosity_gathered, (unsigned long long)s.radiosity_reused,
                s.radiosity_passes, (unsigned long long)s.radiosity_pretrace_rays,
                s.radiosity_pretrace_seconds);
  std::printf("  saved        %llu by adc_bailout, %llu at max_trace_level\n",
              (unsigned long long)s.adc_saved, (unsigned long long)s.depth_limited);
  std::printf("  samples      %.3f camera rays per pixel, %llu pixels supersampled\n",
              s.samples_per_pixel(), (unsigned long long)s.supersampled_pixels);
  if (s.aa_samples)
    std::printf("  as POV-Ray   Pixels %llu, Samples %llu, Smpls/Pxl %.2f\n",
                (unsigned long long)(s.camera_rays - s.aa_samples), (unsigned long long)s.aa_samples,
                s.pov_samples_per_pixel());
  std::printf("  speed        %.2f Mrays/s\n", s.mrays_per_second());
}

nlohmann::json decisions_json(const std::vector<AutoDecision>& decisions) {
  nlohmann::json out = nlohmann::json::array();
  for (const AutoDecision& d : decisions)
    out.push_back({{"topic", d.topic}, {"choice", d.choice}, {"reason", d.reason}});
  return out;
}

nlohmann::json stats_json(const RenderStats& s, const RenderOptions& o, uint64_t memory_budget,
                          uint64_t memory_peak) {
  return {{"scene", o.builtin.empty() ? o.scene : o.builtin},
          {"output", o.output},
          {"width", s.width},
          {"height", s.height},
          {"threads", s.threads},
          {"seconds", s.seconds},
          {"build_seconds", s.build_seconds},
          {"rays", {{"total", s.total_rays()},
                    {"camera", s.camera_rays},
                    {"reflected", s.reflected_rays},
                    {"refracted", s.refracted_rays},
                    {"shadow", s.shadow_rays},
                    {"radiosity", s.radiosity_rays}}},
          {"radiosity_cache", {{"gathered", s.radiosity_gathered},
                               {"reused", s.radiosity_reused},
                               {"pretrace_passes", s.radiosity_passes},
                               {"pretrace_rays", s.radiosity_pretrace_rays},
                               {"pretrace_seconds", s.radiosity_pretrace_seconds}}},
          {"adc_saved", s.adc_saved},
          {"depth_limited", s.depth_limited},
          {"samples_per_pixel", s.samples_per_pixel()},
          {"supersampled_pixels", s.supersampled_pixels},
          {"pov_pixels", s.camera_rays - s.aa_samples},
          {"pov_samples", s.aa_samples},
          {"mrays_per_second", s.mrays_per_second()},
          {"integrator", s.integrator},
          {"explanation", s.explanation},
          {"path_spp", s.path_spp},
          {"bad_samples", s.bad_samples},
          {"bad_pixels", s.bad_pixels},
          {"memory_budget", memory_budget},
          {"memory_charged_peak", memory_peak},
          {"auto", o.auto_settings},
          {"decisions", decisions_json(o.decisions)}};
}

// "A:B" for --frames (integers) and --clock-range.
std::pair<double, double> range(OptionParser& p, bool integers) {
  std::string option = p.arg();
  std::string text = p.value();
  size_t colon = text.find(':');
  char* end1 = nullptr;
  char* end2 = nullptr;
  // Both numbers are read in place: A must end exactly at the colon, B at the end.
  double a = colon == std::string::npos ? 0.0 : std::strtod(text.c_str(), &end1);
  double b = colon == std::string::npos ? 0.0 : std::strtod(text.c_str() + colon + 1, &end2);
  bool ok = colon != std::string::npos && colon > 0 && end1 == text.c_str() + colon && end2 &&
            *end2 == '\0' && std::isfinite(a) && std::isfinite(b);
  if (ok && integers) ok = a == std::floor(a) && b == std::floor(b);
  if (!ok) p.fail(option + " takes " + (integers ? "FIRST:LAST frames" : "START:END") + ", not '" + text + "'");
  return {a, b};
}

// POV-Ray's frame arithmetic (source/frontend/animationprocessing.cpp): the
// clock of frame N and the values declared for the scene.
void set_animation(PovOptions& pov, int frame, std::pair<double, double> frames,
                   std::pair<double, double> clocks) {
  pov.clock_on = true;
  pov.initial_frame = frames.first;
  pov.final_frame = frames.second;
  pov.initial_clock = clocks.first;
  pov.final_clock = clocks.second;
  pov.frame_number = frame;
  double span = frames.second - frames.first;
  pov.clock_delta = span != 0.0 ? (clocks.second - clocks.first) / span : 0.0;
  pov.clock = clocks.first + pov.clock_delta * (frame - frames.first);
}

RenderOptions parse(const Args& args, bool& list_only, bool& help) {
  RenderOptions o;
  AaSettings& aa = o.settings.aa;
  OptionParser p("lucent render", args);
  std::optional<int> frame;
  std::optional<std::pair<double, double>> frames, clocks;
  while (p.next()) {
    const std::string& a = p.arg();
    if (a == "--help" || a == "-h") help = true;
    else if (a == "--list-builtins") list_only = true;
    else if (a == "--demo") o.builtin = "demo";
    else if (a == "--builtin") o.builtin = p.value();
    else if (a == "-o" || a == "--output") o.output = p.value();
    else if (a == "--width") o.settings.width = p.int_value(1, kMaxImageSide);
    else if (a == "--height") o.settings.height = p.int_value(1, kMaxImageSide);
    else if (a == "--max-memory") {
      std::string v = p.value();
      try {
        o.max_memory = parse_memory_size(v);
      } catch (const Error& e) {
        p.fail(std::string("--max-memory: ") + e.what());
      }
    }
    else if (a == "--aa") {
      std::string m = p.value();
      if (m == "none") aa.mode = AaSettings::Mode::None;
      else if (m == "adaptive") aa.mode = AaSettings::Mode::Adaptive;
      else if (m == "stratified") aa.mode = AaSettings::Mode::Stratified;
      else if (m == "contrast") aa.mode = AaSettings::Mode::Contrast;
      else p.fail("--aa takes none, adaptive, stratified or contrast, not '" + m + "'");
      o.given.aa = true;
    } else if (a == "--aa-threshold") aa.threshold = p.double_value(0.0, 3.0);
    else if (a == "--aa-depth") aa.depth = p.int_value(1, 9);
    else if (a == "--jitter") aa.jitter = true;
    else if (a == "--aa-method") aa.method = p.int_value(1, 2);
    else if (a == "--jitter-amount") aa.jitter_amount = p.double_value(0.0, 1.0);
    else if (a == "--aa-gamma") aa.gamma = p.double_value(0.0, 100.0);
    else if (a == "--clock") o.pov.clock = p.double_value(-1e300, 1e300);
    else if (a == "--frame") frame = p.int_value(-1000000000, 1000000000);
    else if (a == "--frames") frames = range(p, true);
    else if (a == "--clock-range") clocks = range(p, false);
    else if (a == "--spp") {
      o.settings.spp = aa.spp = p.int_value(1, 65536);
      aa.mode = AaSettings::Mode::Stratified;
      o.given.spp = o.given.aa = true;
    } else if (a == "--integrator") {
      std::string m = p.value();
      if (m == "whitted") o.settings.integrator = IntegratorKind::Whitted;
      else if (m == "path") o.settings.integrator = IntegratorKind::Path;
      else if (m == "auto") o.settings.integrator = IntegratorKind::Auto;
      else p.fail("--integrator takes whitted, path or auto, not '" + m + "'");
      o.given.integrator = m != "auto";
    } else if (a == "--explain") o.explain = true;
    else if (a == "--auto") o.auto_settings = true;
    else if (a == "--progressive") o.settings.progressive = true;
    else if (a == "--max-bounces") o.settings.path.max_bounces = p.int_value(0, 1024), o.given.path_depths = true;
    else if (a == "--max-diffuse") o.settings.path.max_diffuse = p.int_value(0, 1024), o.given.path_depths = true;
    else if (a == "--max-glossy") o.settings.path.max_glossy = p.int_value(0, 1024), o.given.path_depths = true;
    else if (a == "--max-transmission") o.settings.path.max_transmission = p.int_value(0, 1024), o.given.path_depths = true;
    else if (a == "--max-transparent") o.settings.path.max_transparent = p.int_value(0, 1024), o.given.path_depths = true;
    else if (a == "--clamp-indirect") o.settings.path.clamp_indirect = p.double_value(0.0, 1e30);
    else if (a == "--max-depth") o.settings.max_depth = p.int_value(1, 256), o.given.max_depth = true;
    else if (a == "--threads") o.settings.threads = p.int_value(0, 1024);
    else if (a == "--radiosity-reference") o.settings.radiosity_reference = true;
    else if (a == "--radiosity-samples") o.settings.radiosity_samples = p.int_value(1, 65536);
    else if (a == "--radiosity-deeper-samples")
      o.settings.radiosity_deeper_samples = p.int_value(1, 65536);
    else if (a == "--seed") o.settings.seed = aa.seed = uint64_t(p.int_value(0, 2147483647));
    else if (a == "--bits") {
      o.bits = p.int_value(8, 16);
      if (o.bits != 8 && o.bits != 16) p.fail("--bits takes 8 or 16");
    } else if (a == "--stats-json") o.stats_json = p.value();
    else if (a == "--quiet" || a == "-q") o.quiet = true;
    else if (a == "--declare") {
      std::string d = p.value();
      size_t eq = d.find('=');
      if (eq == std::string::npos || eq == 0) p.fail("--declare takes NAME=VALUE, not '" + d + "'");
      o.pov.declares.emplace_back(d.substr(0, eq), d.substr(eq + 1));
    } else if (a == "-L" || a == "--include-path") o.pov.include_paths.push_back(p.value());
    else if (a == "--strict") o.pov.strict = true;
    else if (a == "--pov-compat") {  // the default; accepted so scripts can say so
    } else if (a == "--gltf-scene") o.gltf.scene = p.int_value(0, 1 << 30);
    else if (a == "--camera") o.gltf.camera = p.int_value(0, 1 << 30);
    else if (a == "--env") o.gltf.env_file = p.value();
    else if (a == "--env-strength") o.gltf.env_strength = p.double_value(0.0, 1e30);
    else if (a == "--env-color") {
      std::string v = p.value();
      Color c;
      if (std::sscanf(v.c_str(), "%lf,%lf,%lf", &c.x, &c.y, &c.z) != 3 || min_component(c) < 0.0)
        p.fail("--env-color takes R,G,B (three numbers >= 0), not '" + v + "'");
      o.gltf.env_color = c;
    }
    else if (!a.empty() && a[0] == '-') p.fail("unknown option '" + a + "'");
    else if (o.scene.empty()) o.scene = a;
    else p.fail("more than one scene given ('" + o.scene + "' and '" + a + "')");
  }
  if (frame || frames || clocks) {
    if (!frame || !frames) p.fail("--frame and --frames go together (and optionally --clock-range)");
    set_animation(o.pov, *frame, *frames, clocks.value_or(std::pair<double, double>(0.0, 1.0)));
  }
  o.pov.image_width = o.settings.width;
  o.pov.image_height = o.settings.height;
  o.gltf.image_width = o.settings.width;
  o.gltf.image_height = o.settings.height;
  return o;
}

}  // namespace

int cmd_render(const Args& args) {
  bool list_only = false, help = false;
  RenderOptions o;
  try {
    o = parse(args, list_only, help);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  if (help) {
    std::fputs(kRenderUsage, stdout);
    return 0;
  }
  if (list_only) {
    for (const CatalogScene& s : catalog_scenes()) std::printf("%-24s %s\n", s.name.c_str(), s.description.c_str());
    return 0;
  }
  if (o.output.empty()) {
    std::fprintf(stderr, "lucent render: no output file given (-o OUT.png)\n");
    return 2;
  }
  if (!o.scene.empty() && !o.builtin.empty()) {
    std::fprintf(stderr, "lucent render: give a scene file or --demo/--builtin, not both\n");
    return 2;
  }
  if (o.scene.empty() && o.builtin.empty()) {
    std::fprintf(stderr, "lucent render: no scene given; rendering the built-in demo scene\n");
    o.builtin = "demo";
  }
  std::string memory_why;
  uint64_t memory_limit = o.max_memory ? o.max_memory : default_memory_limit(&memory_why);
  auto budget = std::make_shared<MemoryBudget>(
      memory_limit, o.max_memory ? std::string("--max-memory")
                                 : "the default, " + memory_why + "; change it with --max-memory");
  MemoryBudgetScope budget_scope(budget);
  InputFileLog inputs;
  StopSignals stop_signals;
  // The program sets the process's TBB worker limit (the library never does):
  // --threads N may ask for more workers than cores.
  std::optional<tbb::global_control> allow_threads;
  if (o.settings.threads > 0)
    allow_threads.emplace(tbb::global_control::max_allowed_parallelism, size_t(o.settings.threads));
  try {
    check_image_writable(o.output);  // before the render, not after it
    SceneDesc desc;
    if (!o.builtin.empty()) {
      const CatalogScene* s = find_catalog_scene(o.builtin);
      if (!s) throw Error("unknown built-in scene '" + o.builtin + "' (see --list-builtins)");
      desc = s->build();
    } else {
      std::ifstream in(o.scene);
      if (!in) throw Error("cannot open scene '" + o.scene + "'");
      if (same_file(o.scene, o.output)) throw Error("refusing to write the output over the scene file");
      const SceneFormat format = scene_format(o.scene);
      if (format == SceneFormat::Unknown)
        throw Error("cannot load '" + o.scene + "': no importer for this file type (" + loadable_formats() +
                    "); use --demo or --builtin NAME");
      try {
        desc = load_scene(o.scene, {o.pov, o.gltf});
      } catch (const Error& e) {
        if (format != SceneFormat::PovRay) throw;
        std::fputs(format_pov_diagnostic(e).c_str(), stderr);  // with the offending line and a caret
        return 1;
      }
    }
    // Never write over the input: the scene, nor any file it read (includes,
    // image maps, glTF buffers and images, INI files).
    for (const std::string& in : recorded_input_files())
      for (const std::string* out : {&o.output, &o.stats_json})
        if (!out->empty() && same_file(*out, in))
          throw Error("refusing to write '" + *out + "': the scene read it ('" + in +
                      "'), and an input is never overwritten");
    ProgressReporter progress(!o.quiet);
    o.settings.progress = [&progress](double f) { progress(f); };
    auto t_build = std::chrono::steady_clock::now();
    std::unique_ptr<Scene> built = Scene::build(desc);
    double build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_build).count();
    if (o.auto_settings) o.decisions = choose_auto_settings(desc, *built, o.settings, o.given);
    else if (o.explain) o.decisions = describe_settings(desc, o.settings);
    if (o.explain) {
      IntegratorChoice choice = choose_integrator(*built, o.settings.integrator);
      if (o.auto_settings) std::printf("auto: Lucent chose the settings not given, as follows\n");
      std::printf("integrator: %s\n", choice.summary.c_str());
      for (const std::string& f : choice.features) std::printf("  - %s\n", f.c_str());
      for (const AutoDecision& d : o.decisions)
        if (d.topic != "integrator")
          std::printf("%s: %s\n  because %s\n", d.topic.c_str(), d.choice.c_str(), d.reason.c_str());
      std::fflush(stdout);
    }
    ImageWriteOptions wo;
    wo.bits = o.bits;
    auto write_film = [&](const Film& film) {
      Image image = Image::from_interleaved(film.width(), film.height(), 4,
                                            reinterpret_cast<const float*>(film.pixels().data()));
      write_image(o.output, image, wo);
    };
    if (o.settings.progressive)
      o.settings.on_pass = [&](const Film& f, int) {
        if (!g_cancel.load()) write_film(f);
      };
    o.settings.cancel = &g_cancel;
    RenderStats stats;
    Film film = render_built(*built, o.settings, &stats);
    stats.build_seconds = build_seconds;
    if (g_cancel.load()) {
      std::fprintf(stderr, "lucent render: interrupted (%s): %s\n",
                   g_signal == SIGINT ? "SIGINT" : "SIGTERM",
                   o.settings.progressive ? "the output holds the last finished pass, if any"
                                          : "nothing written; the output file is as it was");
      return 128 + int(g_signal);
    }
    write_film(film);
    if (stats.bad_samples || stats.bad_pixels)
      std::fprintf(stderr,
                   "lucent render: warning: %llu NaN or infinite samples dropped and %llu such "
                   "pixels made black (a numerical failure; please report the scene)\n",
                   (unsigned long long)stats.bad_samples, (unsigned long long)stats.bad_pixels);
    if (!o.quiet) print_stats(stats, o.output);
    if (!o.stats_json.empty()) {
      // Atomically, as the image: a temporary file beside it, then a rename.
      std::string text = stats_json(stats, o, budget->limit(), budget->peak()).dump(2) + "\n";
      TempFile tmp(o.stats_json);
      tmp.write_all(reinterpret_cast<const unsigned char*>(text.data()), text.size());
      tmp.commit();
    }
    return 0;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "lucent render: out of memory: an allocation failed (%s charged to the memory "
                 "budget of %s: the machine has less free memory than the budget assumes; lower "
                 "--max-memory or free memory)\n",
                 format_bytes(budget->used()).c_str(), format_bytes(budget->limit()).c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lucent render: %s\n", e.what());
    return 1;
  }
}

}  // namespace lucent::cli
