// Lucent's fixed hard limits, one named constant each; every error that
// enforces one names the constant and its value. The limits that scenes may
// change are options (PovOptions::max_include_depth, ...; --max-memory) and
// the README's "Limits and bad input" table lists them all.
#pragma once

#include <cstdint>

namespace lucent {

// Rendered image: at most this many pixels per side (--width, --height, +W, +H,
// the C ABI's render settings) ...
inline constexpr int kMaxImageSide = 65536;
// ... and this many pixels in all (the framebuffer: 16 bytes a pixel, 16 GiB
// at this limit; it is also charged to the memory budget).
inline constexpr uint64_t kMaxImagePixels = uint64_t(1) << 30;

// One mesh: at most this many vertices and this many triangles (32-bit
// indices, Embree's primitive ids).
inline constexpr uint64_t kMaxMeshElements = (uint64_t(1) << 31) - 1;

// A decoded texture or environment image: at most this many pixels per side.
inline constexpr int kMaxTextureSide = 65536;

}  // namespace lucent
