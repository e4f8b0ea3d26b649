// Auxiliary passes (AovBuffers, renderer.h): depth, normal and albedo of the
// first camera hit. AovAccumulator sums the path tracer's samples per pixel;
// whitted_aovs traces one first-hit ray through each pixel centre for the
// Whitted integrator (POV-Ray's one ray per pixel without anti-aliasing).
//
// Averages: normal and albedo are averaged over all of a pixel's samples,
// misses counting 0 (Cycles' passes do the same), so edges blend; depth is
// averaged over the samples that hit something (1e10 when none did), so an
// edge pixel gets a depth of a surface it shows rather than a mix with 0.
// Depth is measured along the camera's unit forward axis from its location.
#pragma once

#include <vector>

#include "core/render/camera.h"
#include "core/render/path_tracer.h"
#include "core/render/renderer.h"
#include "core/scene/scene.h"

namespace lucent {

// The value of the depth pass where nothing is hit.
inline constexpr float kAovNoDepth = 1e10f;

class AovAccumulator {
 public:
  // Does nothing (and costs nothing) when `out` is null or asks for no pass.
  AovAccumulator(AovBuffers* out, int width, int height);

  bool active() const { return active_; }
  // One sample of pixel (x, y); each pixel is added to by one thread at a time.
  void add(int x, int y, const FirstHit& first, const Camera& camera);
  // Writes the averages into the buffers asked for.
  void write() const;

 private:
  struct Sum {
    double depth = 0.0;
    double normal[3] = {0.0, 0.0, 0.0};
    double albedo[3] = {0.0, 0.0, 0.0};
    int samples = 0, hits = 0;
  };
  AovBuffers* out_;
  int width_, height_;
  bool active_;
  std::vector<Sum> sums_;
};

// The Whitted integrator's passes: the pixel-centre camera ray's first hit
// (shading normal before normal perturbation, facing the ray; albedo the
// pigment's colour, or a physically based material's base colour).
void whitted_aovs(const Scene& scene, const Camera& camera, int width, int height, int threads,
                  AovBuffers& out);

}  // namespace lucent
