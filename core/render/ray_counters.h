// Per-thread ray statistics, summed into RenderStats at the end of a render.
#pragma once

#include <cstdint>

namespace lucent {

struct RayCounters {
  uint64_t camera = 0;
  uint64_t reflected = 0;
  uint64_t refracted = 0;
  uint64_t shadow = 0;
  uint64_t radiosity = 0;  // radiosity gather rays
  uint64_t adc_saved = 0;
  uint64_t depth_limited = 0;

  RayCounters& operator+=(const RayCounters& o) {
    camera += o.camera;
    reflected += o.reflected;
    refracted += o.refracted;
    shadow += o.shadow;
    radiosity += o.radiosity;
    adc_saved += o.adc_saved;
    depth_limited += o.depth_limited;
    return *this;
  }
};

}  // namespace lucent
