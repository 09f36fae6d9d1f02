#pragma once
// Image normalisation before features: brings a gray frame of any size to the
// canonical framing and intensity that the model was fitted on, measured from
// the frame itself, so that where the camera put the hand, how large, and the
// gain, gamma and background level of the image do not move the features.
//
// Measure (MeasureFraming): the background level b is the median of the
// frame's border pixels; a pixel is foreground when brighter than
// T = b + max(min_contrast, noise_factor * 1.4826 * MAD of the border);
// the hand is the largest 8-connected foreground region (ties: the first in
// raster order). Its centroid and radius of gyration (the RMS distance of its
// pixels from the centroid) give the centre and scale; its bounding box is
// reported. No region of at least min_area pixels, or a second region at
// least ambiguity_ratio times as large as the largest, is an error naming the
// frame: never a guess.
//
// Normalise (FrameNormalizer::Normalize): every source pixel goes through a
// monotone lookup table that maps the background level to 0 and the hand's
// own gray levels, by their rank among the hand region's pixels, onto the
// canonical quantiles (histogram matching: any gain, gamma or offset of the
// hand is taken out); levels between b and T ramp linearly from 0. Then the
// frame is resampled with bilinear interpolation (k x k samples averaged per
// output pixel, k = ceil(zoom out), when it shrinks by more than 1.25x) so that the hand's centre and
// scale land on the canonical ones; outside the source is background (0).
// The canonical centre, scale and quantiles are the means over the training
// frames (Fit), saved with the model. Doubles in a fixed order, one frame at
// a time: the same bytes whatever the thread count.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "util/archive.h"

namespace grasptune {

struct FrameNormalizationOptions {
  bool enabled = false;          // false: frames as they are (the paper)
  int min_contrast = 16;         // foreground: at least this many gray levels above the background
  double noise_factor = 4;       // ... and this many robust SDs (1.4826 MAD) of the border
  int min_area = 30;             // pixels of the hand region, at least
  double ambiguity_ratio = 0.5;  // a second region this large (relative to the largest) is an error
  bool IsValid(std::string* error) const;
  nlohmann::json ToJson() const;
};

// What MeasureFraming finds in one frame (pixel coordinates of that frame,
// pixel centres at +0.5).
struct Framing {
  int background = 0, threshold = 0;
  int area = 0;                          // pixels of the hand region
  int box_x = 0, box_y = 0, box_w = 0, box_h = 0;  // its bounding box
  double centre_x = 0, centre_y = 0;     // its centroid
  double scale = 0;                      // its radius of gyration
  int regions = 0;                       // foreground regions of at least min_area pixels
  nlohmann::json ToJson() const;
};

// Throws Error naming `name` when the frame has no hand region or several
// (see the top of this file).
Framing MeasureFraming(const uint8_t* image, int width, int height, const FrameNormalizationOptions& options,
                       const std::string& name);

// What normalisation measures in a source frame: its framing and the gray-
// level histogram of the hand region's pixels. It depends on the frame and
// the options only, not on what a normaliser was fitted on.
struct FrameMeasure {
  Framing framing;
  std::array<int, 256> hist{};
};
// Throws Error naming `name` as MeasureFraming does.
FrameMeasure MeasureFrame(const uint8_t* image, int width, int height, const FrameNormalizationOptions& options,
                          const std::string& name);

class FrameNormalizer {
 public:
  static constexpr int kQuantiles = 64;
  FrameNormalizer() = default;  // disabled: Normalize is not to be called
  // Fits the canonical framing and quantiles on n training frames of
  // width x height (the model's frame). Throws Error when a frame cannot be
  // measured or options are invalid.
  static FrameNormalizer Fit(const FrameNormalizationOptions& options, const uint8_t* images, size_t n, int width,
                             int height, int threads = 0);
  bool enabled() const { return options_.enabled; }
  const FrameNormalizationOptions& options() const { return options_; }
  int width() const { return width_; }
  int height() const { return height_; }

  // One frame of any size -> the canonical width() x height() frame in `out`.
  // Returns what was measured in the source frame.
  Framing Normalize(const uint8_t* image, int width, int height, uint8_t* out, const std::string& name) const;
  // The same with the frame's measure (MeasureFrame with options()) already
  // taken, for callers that normalise one frame for several normalisers.
  Framing Normalize(const uint8_t* image, int width, int height, const FrameMeasure& measure, uint8_t* out) const;
  // n frames of width() x height(), one after another, into out (n frames);
  // errors name "image <first_index + i>".
  void NormalizeBatch(const uint8_t* images, size_t n, uint8_t* out, size_t first_index = 0, int threads = 1) const;

  // The canonical framing and quantiles (what `info --json` shows).
  nlohmann::json ToJson() const;
  // A child archive "normalization"; Load of a disabled one is disabled.
  void Save(ArchiveWriter& out) const;
  static FrameNormalizer Load(ArchiveReader& in);

 private:
  FrameNormalizationOptions options_;
  int width_ = 0, height_ = 0;
  double centre_x_ = 0, centre_y_ = 0, scale_ = 0;
  std::array<double, kQuantiles> quantiles_{};  // canonical gray level at rank (k + 0.5) / kQuantiles
};

}  // namespace grasptune
