#pragma once
// From a data set to a trained ModuleBank and back to test predictions: the
// steps shared by `grasptune train`, `grasptune eval` and the experiments.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bank/bank_training.h"
#include "bank/module_bank.h"
#include "model/trained_model.h"  // BankClasses, BankViews
#include "dataset/dataset.h"
#include "experiments/augmented_frames.h"
#include "features/pca.h"
#include "experiments/metrics.h"
#include "experiments/split.h"

namespace grasptune {

struct BankSpec {
  std::vector<std::string> classes{"PG", "WH"};
  std::vector<double> views{0};  // azimuths of the modules, degrees
  double elevation = 0;
  // > 0: a module takes every frame within this many degrees of its azimuth
  // (a jittered data set); 0: the frames at exactly its azimuth.
  double view_band_deg = 0;
  SplitOptions split;
  uint64_t seed = 1;       // split, PCA and every training job derive from it
  int components = 0;      // D; 0: train.default_components (the preset's), at most the training images
  std::string features = "pca";  // a registered feature extractor (features/feature_extractor.h)
  BankTrainOptions train;  // its seed is replaced by `seed`
  bool IsValid(std::string* error) const;
  int Components() const { return components > 0 ? components : train.default_components; }
};

struct BuildSummary {
  int fe_images = 0;
  double fe_seconds = 0;
  BankTrainSummary train;
  double seconds = 0;
  std::string BriefReport() const;
};

// Splits the data set's actions (per class, by the seed), fits the PCA on the
// training frames of every module, trains one module per (class, view) on its
// own training frames with validation on its validation frames. The bank's
// info() records the spec, the split and the data set's generator options.
// Throws Error naming `source` when the data set lacks a class or a view.
ModuleBank BuildBank(const Dataset& data, const std::string& source, const BankSpec& spec,
                     BuildSummary* summary = nullptr, const std::function<void(long, long)>& progress = nullptr);

// The steps of BuildBank, for callers that train several banks (or other
// methods) on one split and one feature extractor.
struct PreparedFeatures {
  ActionSplit split;
  std::shared_ptr<const FeatureExtractor> extractor;
  // Fitted on the training frames when spec.train.normalization is enabled;
  // every frame went through it before the extractor.
  FrameNormalizer normalizer;
  bool augmented = false;  // spec.train.augmentation was enabled: training frames went through it first
  std::vector<ModuleData> modules;  // per (class, view) of the spec, classes outer
  std::vector<std::vector<size_t>> train_rows, validation_rows;  // data set rows of each module's frames
  int fe_images = 0;
  double fe_seconds = 0;
};
// Split, the image normalisation (when spec.train enables it) and the feature
// extractor (spec.features, PCA by default) fitted on the training images of
// every module, features of every module's training and validation frames.
// With `cache`, the augmented training and validation frames (and their
// measures) come from it, computed there where it lacks them: the same
// features, once per frame for every bank of a run.
PreparedFeatures PrepareFeatures(const Dataset& data, const std::string& source, const BankSpec& spec,
                                 AugmentedFrameCache* cache = nullptr);
// Trains the modules on `prepared` with spec.train (seed spec.seed); the bank
// gets its own copy of the feature extractor.
ModuleBank TrainBank(const Dataset& data, const std::string& source, const BankSpec& spec,
                     const PreparedFeatures& prepared, BuildSummary* summary = nullptr,
                     const std::function<void(long, long)>& progress = nullptr);

// The split stored in a bank built by BuildBank.
ActionSplit BankSplit(const ModuleBank& bank, const std::string& source);

struct Evaluation {
  std::vector<Prediction> predictions;  // one per test frame, in data set order
  std::vector<size_t> rows;             // data set row of each prediction
  std::vector<GroupMetrics> groups;     // per (class, view), E_SEL where the bank has that module
  ConfusionMatrix confusion;
  double seconds = 0;
};

// Estimates every test frame (by the bank's split) of `classes` seen from
// `views` and computes the paper's metrics. Throws Error naming `source` when
// no frame matches.
Evaluation EvaluateBank(const ModuleBank& bank, const Dataset& data, const std::string& source,
                        const std::vector<std::string>& classes, const std::vector<double>& views,
                        const EstimateOptions& options = {});

// Frames (data set rows) of class `cls` seen from (azimuth, elevation) whose
// action is in `actions` (sorted).
std::vector<size_t> SelectFrames(const Dataset& data, const std::string& cls, double azimuth, double elevation,
                                 const std::vector<int>& actions);
// The same within `band_deg` of `azimuth` (band 0: SelectFrames).
std::vector<size_t> SelectFramesNear(const Dataset& data, const std::string& cls, double azimuth, double band_deg,
                                     double elevation, const std::vector<int>& actions);
// Frames of class `cls` from any azimuth at `elevation` whose action is in `actions`.
std::vector<size_t> SelectFramesAnyView(const Dataset& data, const std::string& cls, double elevation,
                                        const std::vector<int>& actions);
// Copies the images of `rows` into one contiguous buffer.
std::vector<uint8_t> GatherImages(const Dataset& data, const std::vector<size_t>& rows);

}  // namespace grasptune
