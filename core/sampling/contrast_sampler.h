// Lucent's own adaptive antialiasing (AaSettings::Mode::Contrast, `--aa
// contrast`): one centre sample per pixel, then, for a pixel whose encoded
// colour differs from any of its eight neighbours' by more than the
// threshold, stratified jittered rounds of 2x2, 4x4, ... samples, stopping as
// soon as the estimated error of the pixel's mean (the samples' standard
// error, summed over the channels after POV-Ray's antialias gamma) is at most
// half the threshold, or after `depth - 1` rounds. The pixel is the mean of
// all its samples, the centre included.
//
// Against POV-Ray's method 1 (which compares a pixel with its left and upper
// neighbours only and then traces a full n x n grid at once), it finds edges
// in every direction, spends 4 samples, not 9 at +R3, on a pixel whose
// sub-pixel samples turn out flat, and up to 4 + 16 on a true edge. Whether that reaches POV-Ray's error with
// fewer rays is measured by `lucent bench` (its sweep has a contrast row).
// Deterministic: sample positions are a pure function of (seed, pixel,
// index), and each block traces its own one-pixel frame of centres, so the
// image does not depend on the block order or the thread count.
#pragma once

#include "core/sampling/pixel_sampler.h"

namespace lucent {

void render_contrast_block(const AaSettings& settings, const BlockRect& block,
                           const TraceSampleFn& trace, Film& film, SamplerCounts& counts);

}  // namespace lucent
