#pragma once
// Photometric augmentation of training frames: each training and validation
// frame of a bank is, before the frame normalisation, blurred, given sensor
// noise or brightened (with clipping), each with its own probability and
// amount drawn from (seed, frame row), so that the modules and the PCA meet
// the losses a camera makes that no normalisation can take out (detail lost
// to defocus, noise, saturated highlights). Test frames are never augmented.
// The same seed gives the same frames whatever the thread count.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace grasptune {

struct PhotometricAugmentation {
  bool enabled = false;            // false: frames as rendered (the paper)
  double blur_fraction = 0.5;      // frames blurred, Gaussian sigma drawn in [blur_sigma_min, blur_sigma_max] px
  double blur_sigma_min = 0.3, blur_sigma_max = 1.0;
  double noise_fraction = 0.5;     // frames given Gaussian noise, sd drawn in [0, noise_sd_max] gray levels
  double noise_sd_max = 8;
  double gain_fraction = 1.0 / 3;  // frames brightened by a gain drawn in [1, gain_max], clipped at 255
  double gain_max = 1.25;
  bool IsValid(std::string* error) const;
  nlohmann::json ToJson() const;
};

// Writes the augmented copy of one width x height frame (row `row` of its
// data set) to `out` (may equal `in`). With options.enabled false, a copy.
void AugmentFrame(const PhotometricAugmentation& options, uint64_t seed, uint64_t row, const uint8_t* in,
                  uint8_t* out, int width, int height);

}  // namespace grasptune
