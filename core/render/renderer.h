// The renderer's entry point: build a Scene from a SceneDesc, render it in
// tiles on all threads, and return the linear float film with statistics.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/render/path_tracer.h"

#include "core/sampling/film.h"
#include "core/sampling/pixel_sampler.h"
#include "core/desc/scene_desc.h"

namespace lucent {

// Which integrator renders: Whitted (POV-Ray's semantics), the path tracer,
// or the cheapest that gives the scene's image (integrator_choice.h).
enum class IntegratorKind { Auto, Whitted, Path };

// Auxiliary passes of the first camera hit, averaged over a pixel's samples;
// the renderer fills the vectors it was asked for (width * height values, or
// 3 per pixel for normal and albedo, row 0 the top row, like the Film).
// Depth: distance along the camera's forward axis (1e10 where nothing is
// hit); normal: world-space shading normal (0 where nothing is hit); albedo:
// the hit's base colour, Cycles' denoising albedo (0 where nothing is hit).
struct AovBuffers {
  bool want_depth = false, want_normal = false, want_albedo = false;
  std::vector<float> depth, normal, albedo;
};

struct RenderSettings {
  IntegratorKind integrator = IntegratorKind::Auto;
  int spp = 64;  // path tracer: samples per pixel
  PathSettings path;
  // Path tracer: render in passes of 1, 1, 2, 4, ... samples per pixel up to
  // `spp`, calling on_pass with the film so far after each one.
  bool progressive = false;
  std::function<void(const Film& film, int samples_done)> on_pass;
  // Set (from any thread) to stop: the render returns soon with what it has.
  const std::atomic<bool>* cancel = nullptr;
  int width = 320;
  int height = 240;
  AaSettings aa;
  int max_depth = -1;  // -1: the scene's max_trace_level
  int threads = 0;     // 0: all cores
  // The camera to render through instead of the scene's own (a host's view).
  std::optional<CameraDesc> camera;
  uint64_t seed = 0;
  // POV-Ray radiosity: POV-Ray's irradiance cache (pretrace passes, then the
  // final render reusing the cached samples), or, with radiosity_reference,
  // rays gathered afresh at every point: radiosity_samples at the first level
  // and radiosity_deeper_samples below it (0: WhittedIntegrator's defaults;
  // either one given also selects the reference gather).
  bool radiosity_reference = false;
  int radiosity_samples = 0;
  int radiosity_deeper_samples = 0;
  // Called now and then, from one worker at a time, with the fraction done (0..1).
  std::function<void(double)> progress;
  // Where to write auxiliary passes (null: none).
  AovBuffers* aovs = nullptr;
};

struct RenderStats {
  double seconds = 0.0;         // wall time of the render (not the build)
  double build_seconds = 0.0;   // scene build (acceleration structure)
  uint64_t camera_rays = 0;
  uint64_t reflected_rays = 0;
  uint64_t refracted_rays = 0;
  uint64_t shadow_rays = 0;
  uint64_t radiosity_rays = 0;  // radiosity gather rays
  // The irradiance cache: samples gathered and queries answered by reuse
  // (pretrace and final render together), the pretrace's passes, camera
  // rays and wall time (part of `seconds`).
  uint64_t radiosity_gathered = 0;
  uint64_t radiosity_reused = 0;
  int radiosity_passes = 0;
  uint64_t radiosity_pretrace_rays = 0;
  double radiosity_pretrace_seconds = 0.0;
  uint64_t adc_saved = 0;       // rays not traced because their weight fell below adc_bailout
  uint64_t depth_limited = 0;   // rays not traced because max_trace_level was reached
  uint64_t supersampled_pixels = 0;
  // Adaptive AA only: POV-Ray's "Samples" (grid samples). POV-Ray's "Pixels"
  // is camera_rays - aa_samples and its "Smpls/Pxl" their ratio.
  uint64_t aa_samples = 0;
  int width = 0, height = 0, threads = 0;
  std::string integrator;               // "whitted" or "path"
  std::vector<std::string> explanation;  // why it was chosen (integrator_choice.h)
  int path_spp = 0;                      // path tracer: samples per pixel done
  bool cancelled = false;
  // NaN or infinite values that reached the image: path samples dropped (they
  // add nothing to their pixel) and pixels made black. Both 0 in a sound render.
  uint64_t bad_samples = 0;
  uint64_t bad_pixels = 0;

  uint64_t total_rays() const { return camera_rays + reflected_rays + refracted_rays + shadow_rays + radiosity_rays; }
  double samples_per_pixel() const { return width && height ? double(camera_rays) / (double(width) * height) : 0.0; }
  double pov_samples_per_pixel() const {
    uint64_t pixels = camera_rays - aa_samples;
    return pixels ? double(aa_samples) / double(pixels) : 0.0;
  }
  double mrays_per_second() const { return seconds > 0 ? total_rays() / seconds * 1e-6 : 0.0; }
};

// Renders `desc` (throws lucent::Error on a bad scene or settings).
Film render_scene(const SceneDesc& desc, const RenderSettings& settings, RenderStats* stats = nullptr);

class Scene;
// Renders a built scene (Scene::build), through settings.camera when set
// instead of the scene's own: a host that only moved the camera keeps the
// acceleration structure (the C ABI's viewport path). `scene` may be shared
// by several renders at once. Whitted's interiors at the eye are those of
// the camera the scene was built with. The integrator choice reads the
// built scene. Runs in a task_arena of settings.threads; the process's TBB
// limits (global_control) are the program's to set, never the library's.
Film render_built(const Scene& scene, const RenderSettings& settings, RenderStats* stats = nullptr);

}  // namespace lucent
