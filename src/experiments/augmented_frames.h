#pragma once
// The augmented training and validation frames of one run, shared between
// the banks that see them. A frame's photometric augmentation depends only
// on (seed, data set row), and what the normalisation measures in it only on
// the frame and the normalisation options; the experiments of one data set
// and repeat (DA-TEST, DV-TEST-1 and DV-TEST-2 share most of their frames,
// the jittered two likewise) therefore augment and measure each frame once
// here instead of once per experiment. What a bank then fits on them (the
// canonical framing, the PCA) is still its own. The same bytes as computing
// each frame afresh.
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include "dataset/dataset.h"
#include "features/frame_normalization.h"
#include "features/photometric_augmentation.h"

namespace grasptune {

class AugmentedFrameCache {
 public:
  struct Frame {
    std::vector<uint8_t> pixels;  // the augmented frame
    FrameMeasure measure;         // MeasureFrame of it, where measured
  };
  // The frames of `rows` (sorted, distinct) of `data` augmented with (options,
  // seed), each measured with `normalization` when it is enabled, computed
  // where this cache lacks them (on `threads`). The pointers stay valid as
  // long as the cache. Throws Error as MeasureFrame does for a frame with no
  // hand; then nothing of that call is kept.
  std::vector<const Frame*> Get(const Dataset& data, const PhotometricAugmentation& options, uint64_t seed,
                                const FrameNormalizationOptions& normalization, const std::vector<size_t>& rows,
                                int threads);
  size_t size() const;  // frames held
  // Forgets the frames of `data` (every seed): for a caller done with it.
  void Release(const Dataset& data);

 private:
  // (data set, seed, the augmentation's and the normalisation's options as text).
  using Key = std::tuple<const Dataset*, uint64_t, std::string>;
  mutable std::mutex mu_;
  std::map<Key, std::map<size_t, std::unique_ptr<Frame>>> frames_;
};

}  // namespace grasptune
