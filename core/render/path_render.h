// The path tracer's film loop: passes over the image in parallel tiles,
// each pixel adding samples [done, done + n) of its own sequence, so a
// progressive render (passes of 1, 1, 2, 4, ... samples) gives the same
// image as one pass of the same total, on any number of threads.
#pragma once

#include "core/render/renderer.h"
#include "core/scene/scene.h"

namespace lucent {

// Renders `scene` with the path tracer; fills the path part of `stats`.
// `camera` (null: the scene's) replaces the scene's camera.
Film render_path(const Scene& scene, const RenderSettings& settings, int threads, RenderStats& stats,
                 const CameraDesc* camera = nullptr);

}  // namespace lucent
