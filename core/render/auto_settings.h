// `--auto`: model no more than the scene needs. Given a scene and the
// settings the user chose, fills in every quality setting the user left open
// (integrator, antialiasing, recursion and bounce limits, path-tracer samples)
// with the cheapest choice that gives the scene's image, and says why. The
// decisions it cannot change (acceleration-structure build quality, analytic
// shapes, passes, shading terms) are reported too, so `--explain` lists the
// whole method. The bench (reference/bench) measures where `--auto` lands
// against the Pareto front of the swept settings.
#pragma once

#include <string>
#include <vector>

#include "core/render/renderer.h"
#include "core/desc/scene_desc.h"

namespace lucent {

class Scene;

// One decision: what was decided, the choice, and the reason (one line each).
struct AutoDecision {
  std::string topic;   // "integrator", "antialiasing", ...
  std::string choice;  // "whitted", "adaptive, method 2, threshold 0.1, depth 3", ...
  std::string reason;
};

// Which settings the user gave explicitly; those are kept as given.
struct AutoGiven {
  bool integrator = false;
  bool aa = false;           // --aa or POV-Ray's +A / -A
  bool max_depth = false;    // --max-depth
  bool spp = false;          // --spp
  bool path_depths = false;  // any of --max-bounces ... --max-transparent
};

// What `--auto` chose for the path tracer's samples: the pilot's figures.
struct AutoTuning {
  // Antialiasing used when the scene needs supersampling. Chosen from the
  // bench (`lucent bench`, 5 SDL scenes, 320x240): method 1 at threshold 0.1,
  // depth 3 reached the lowest error of the depth-3 settings and sat on or near
  // the front of every scene, while method 2 at 0.1 took about twice as long
  // for a higher error on most of them.
  int aa_method = 1;
  double aa_threshold = 0.1;
  int aa_depth = 3;
  // Path tracer: the relative MSE the sample count aims at, and its bounds.
  double path_target_rel_mse = 1e-3;
  int path_min_spp = 16, path_max_spp = 4096;
};

// Fills the open settings of `settings` for `desc` (already built as
// `scene`; the pilot renders reuse it). Returns the decisions in order.
std::vector<AutoDecision> choose_auto_settings(const SceneDesc& desc, const Scene& scene,
                                               RenderSettings& settings, const AutoGiven& given,
                                               const AutoTuning& tuning = {});

// The same decisions described without changing anything: what a render
// with `settings` as given will do (for --explain without --auto).
std::vector<AutoDecision> describe_settings(const SceneDesc& desc, const RenderSettings& settings);

}  // namespace lucent
