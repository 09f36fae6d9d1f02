#pragma once
// Repeated splits and every method on them: for one experiment and one data
// set, repeat r (0-based) draws its own action split and training seeds from
// RepeatSeed(seed, r); within a repeat every method sees the same split, the
// same PCA features and the same test frames.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dataset/dataset.h"
#include "experiments/bank_builder.h"
#include "experiments/experiment.h"
#include "experiments/metrics.h"
#include "experiments/split.h"

namespace grasptune {

struct MethodSpec {
  std::string method;  // "action-tuned" or a BaselineNames() entry
  std::string preset = "best";  // bank preset ("best", "paper")
  std::string Label() const;    // "action-tuned", "action-tuned (paper)"
  std::string Slug() const;     // "action-tuned-best": folder names
  bool operator==(const MethodSpec& o) const { return method == o.method && preset == o.preset; }
};

// All seven methods with preset `best`, and action-tuned also with `paper`.
std::vector<MethodSpec> DefaultMethods();
// "action-tuned", "soft", ...: every method name known.
std::vector<std::string> MethodNames();

struct ProtocolOptions {
  int repeats = 5;
  uint64_t seed = 1;
  SplitOptions split;
  int components = 0;  // features D of every method; 0: each preset's (best 50, paper 30; the baselines best's)
  std::string features = "pca";  // registered feature extractor of every method
  // One grid point per network and short training, for both presets (smoke
  // tests, not the paper).
  bool quick = false;
  int threads = 0;
  // ROBUST: every method also estimates the test frames under each of
  // RobustPerturbations() (experiments/perturbation.h), reusing what it fitted.
  bool robust = false;
  std::vector<MethodSpec> methods = DefaultMethods();
  bool IsValid(std::string* error) const;
  BankTrainOptions TrainOptions(const std::string& preset) const;  // preset + quick + threads
};

// Seed of repeat r: the split, the PCA and every training job derive from it.
uint64_t RepeatSeed(uint64_t seed, int repeat);

// One perturbation's metrics of a run (ROBUST).
struct PerturbedRun {
  std::string perturbation;           // Perturbation::name
  std::vector<GroupMetrics> groups;   // as MethodRun::groups, on the perturbed test frames
};

struct MethodRun {
  MethodSpec method;
  int repeat = 0;
  uint64_t seed = 0;
  ActionSplit split;
  std::vector<Prediction> predictions;  // one per test frame, data set order
  std::vector<size_t> rows;             // data set row of each prediction
  std::vector<GroupMetrics> groups;     // E_SEL only where the method selects and the own module exists
  bool selects = false;                 // the method picks a module per frame
  ConfusionMatrix confusion;            // where it selects
  std::vector<std::string> notes;       // what was chosen (module reports, lambda, k, ...)
  std::vector<PerturbedRun> perturbed;  // with ProtocolOptions::robust, in RobustPerturbations() order
  double seconds = 0;                   // fitting and predicting this method
};

// The frames an experiment draws on: the data set, and the companions of the
// same actions seen from other views (GenerateOptions::ViewPlan) that
// ExperimentSpec::jittered_training and any_view need.
struct ExperimentFrames {
  const Dataset* grid = nullptr;
  const Dataset* jittered = nullptr;
  const Dataset* any_view = nullptr;
  // Where set, the augmented training frames are shared through it with the
  // other experiments and repeats of the same data sets (the same results).
  AugmentedFrameCache* augmented = nullptr;
};

// One repeat of one experiment: every method of options.methods. `status`
// (may be null) receives a line per finished step.
std::vector<MethodRun> RunRepeat(const ExperimentFrames& frames, const std::string& source,
                                 const ExperimentSpec& spec, const ProtocolOptions& options, int repeat,
                                 const std::function<void(const std::string&)>& status = nullptr);
// The same on the data set alone (experiments that need no companion).
std::vector<MethodRun> RunRepeat(const Dataset& data, const std::string& source, const ExperimentSpec& spec,
                                 const ProtocolOptions& options, int repeat,
                                 const std::function<void(const std::string&)>& status = nullptr);

// Mean and sample standard deviation over repeats of one (class, view) row.
struct SummaryRow {
  std::string grasp_class;
  double view = 0;
  bool all_views = false;  // as GroupMetrics::all_views
  int repeats = 0;
  double rms_mean = 0, rms_sd = 0;
  double enorm_mean = 0, enorm_sd = 0;  // of the per-repeat mean E_NORM
  double enorm_std_mean = 0;            // mean over repeats of the per-frame std
  double mae_mean = 0, mae_sd = 0;      // of the per-repeat mean absolute angle error, degrees
  std::optional<double> esel_mean, esel_sd;
  std::optional<double> action_class_mean, action_class_sd;
};
// `runs` are the repeats of one method; rows match by (class, view). Throws
// Error when the repeats do not have the same rows.
std::vector<SummaryRow> Summarize(const std::vector<const MethodRun*>& runs);

}  // namespace grasptune
