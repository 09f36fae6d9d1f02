#pragma once
// The paper's system: a feature extractor (FE), a bank of modules CHC_ij (one
// per grasp class and viewpoint), and the selection HCS: every module proposes
// a pose and the one whose forward model best re-predicts the observed
// features wins. The winner's class and view are the system's recognition.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bank/compiled_module.h"
#include "bank/image_projector.h"
#include "bank/module.h"
#include "bank/module_group.h"
#include "features/feature_extractor.h"
#include "features/frame_normalization.h"

namespace grasptune {

struct EstimateOptions {
  // The paper's future work: weight every module's candidate by
  // softmax(-err / temperature) instead of keeping only the best one.
  bool soft_combination = false;
  double temperature = 1.0;  // in squared feature units
  int threads = 0;           // 0: OpenMP's default
  // The images have already been through the bank's normalisation (e.g. a
  // larger frame cropped and normalised by NormalizeFrame): not applied again.
  bool frames_normalized = false;
  // Which kernel gives each module's candidate. kHighestPeak (Bishop's eq.
  // 48) evaluates the modules' double-precision networks, slower than the
  // default's float path.
  MdnReadout readout = MdnReadout::kLargestPrior;
  bool IsValid(std::string* error) const;
};

struct Estimates {
  RowMatrixF angles;      // N x 16, degrees
  std::vector<int> selected;  // N, index of the module with the smallest error
  RowMatrixF errors;      // N x M, err_ij = ||x - x_ij||^2 per module
  RowMatrixF features;    // N x D
  int size() const { return int(selected.size()); }
};

class ModuleBank {
 public:
  ModuleBank() = default;
  ModuleBank(std::unique_ptr<FeatureExtractor> extractor, std::vector<Module> modules, nlohmann::json info = {},
             FrameNormalizer normalizer = {});
  ModuleBank(ModuleBank&&) noexcept;
  ModuleBank& operator=(ModuleBank&&) noexcept;
  ~ModuleBank();

  const FeatureExtractor& extractor() const { return *extractor_; }
  const std::vector<Module>& modules() const { return modules_; }
  int num_modules() const { return int(modules_.size()); }
  int FindModule(const ModuleKey& key) const;  // -1 when absent
  int pixels() const { return projector_.pixels(); }
  // The image normalisation applied to every frame before features (disabled
  // in models trained without it and in files older than format 4).
  const FrameNormalizer& normalizer() const { return normalizer_; }
  // Any gray frame (any size) -> the normalised frame of the bank's size in
  // `out` (pixels() bytes); what was measured. Throws Error naming `name`
  // when the frame has no hand region or the bank has no normalisation.
  Framing NormalizeFrame(const uint8_t* image, int width, int height, uint8_t* out, const std::string& name) const;
  // What the bank was trained from and how (data set options, split, grid,
  // summaries): free-form JSON saved with the model.
  const nlohmann::json& info() const { return info_; }
  nlohmann::json& info() { return info_; }

  // images: n * pixels() bytes (8-bit gray, row-major, the training size),
  // normalised first when the bank has a normalisation (errors name the image
  // by its index in the batch).
  Estimates Estimate(const uint8_t* images, size_t n, const EstimateOptions& options = {}) const;
  // Same, reusing `out`'s buffers (no allocation once warm, for one image at a time).
  void EstimateInto(const uint8_t* images, size_t n, const EstimateOptions& options, Estimates* out) const;
  // Features only (the FE stage), n x D.
  RowMatrixF Features(const uint8_t* images, size_t n, int threads = 0) const;

  // One file, util/archive kind "system": version, info JSON, extractor,
  // modules with their selection results and training summaries.
  void Save(const std::filesystem::path& path) const;
  std::string SaveToBytes() const;
  static ModuleBank Load(const std::filesystem::path& path);
  static ModuleBank LoadFromBytes(const std::string& bytes, const std::string& source);

 private:
  void Compile();
  void EstimateBlock(const uint8_t* images, int n, const EstimateOptions& options, Estimates* out,
                     size_t row0) const;
  std::unique_ptr<FeatureExtractor> extractor_;
  std::vector<Module> modules_;
  nlohmann::json info_;
  FrameNormalizer normalizer_;
  ImageProjector projector_;
  ModuleGroups groups_;  // the modules compiled for estimation
};

}  // namespace grasptune
