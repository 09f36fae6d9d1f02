#pragma once
// The ROBUST experiment's perturbations: what separates a camera frame from a
// render (issue 28's table), applied to test frames only, so that trained
// models are reused and nothing is retrained per perturbation.
#include <cstdint>
#include <string>
#include <vector>

namespace grasptune {

struct Perturbation {
  enum class Kind { kShiftX, kShiftY, kScale, kGain, kGamma, kBackground, kNoise, kBlur };
  std::string name;  // "shift-x-3", "gamma-1.5", ...
  Kind kind = Kind::kShiftX;
  double amount = 0;  // pixels, factor, exponent, gray level or SD, by kind
};

// shift 3 and 6 px in x and in y, scale 0.9 / 0.95 / 1.1 about the centre,
// gain 0.8 / 1.2, gamma 0.7 / 1.5, background 30, Gaussian noise SD 8, a 3x3
// box blur.
const std::vector<Perturbation>& RobustPerturbations();

// Perturbs n frames of width x height in place. Shifts and scales resample
// (bilinear, about the frame's centre) and fill what comes in with black,
// the renderer's background; gain and gamma act on gray levels v / 255;
// `background` lifts the pixels at the background level 0 to `amount`;
// noise draws from a generator seeded by (seed, perturbation, frame index),
// so the bytes do not depend on the thread count. Every result is rounded
// and clamped to 0..255.
void ApplyPerturbation(const Perturbation& p, uint8_t* images, size_t n, int width, int height, uint64_t seed,
                       int threads = 0);

}  // namespace grasptune
