#pragma once
// Methods compared with the action-tuned bank on the same splits, features
// and test frames. Each is one small class: Fit on the pooled training and
// validation frames of an experiment's modules (features x, N x D; joint
// angles t, N x 16), then Predict the test frames. Hyperparameters (lambda,
// k, grid point, temperature) are chosen on the validation frames only.
//
//   mean-pose   the mean training pose, whatever the input
//   ridge       one linear map (with intercept) on the pooled training frames;
//               lambda from a grid, lowest validation error
//   knn         mean pose of the k nearest training frames (Euclidean, feature
//               space); k from a grid, lowest validation error
//   global-mdn  one MDN on the pooled training frames, the bank's MDN grid and
//               training options: the architecture without action tuning
//   oracle      the candidate of the true (class, view) module: the bound of
//               selection (needs the trained bank; E_SEL 0 by construction);
//               on a view without a module (DV-TEST-2) the module of the same
//               class at the nearest view
//   sequence    the modules decoded over each whole test action (bank/
//               sequence_decoding.h: one class per action, a view that moves
//               at most to a neighbouring module's per frame), each frame's
//               candidate from its decoded module; the error scale is the
//               median smallest validation error, the view step cost from a
//               grid, lowest validation error over the validation actions
//   fallback    the action-tuned selection, but where every module's error
//               exceeds the largest on its own validation frames (a frame no
//               module recognises: an unseen view), the pooled ridge estimate
//   blend       the action-tuned selection, the selected module's candidate
//               blended with its better-reconstructing neighbour in view (same
//               class), weights inverse to the reconstruction errors
//   peak        the action-tuned bank with Bishop's eq. 48 read-out: each
//               module's candidate is the kernel of largest prior / sigma^16
//   soft        every module's candidate weighted by softmax(-err / T), err
//               the forward model's reconstruction error; T = c * (median
//               smallest validation error), c from a grid, lowest validation
//               error (needs the trained bank)
//
// A new method is one file (a class implementing Baseline and a factory) plus
// one line in the table of baseline.cpp.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bank/bank_training.h"
#include "bank/module_bank.h"

namespace grasptune {

class CandidateMemo;

struct BaselineFitData {
  Eigen::MatrixXd x_train, t_train, x_val, t_val;  // pooled over the experiment's modules
  // Module index (in `bank`) of each validation frame's own module.
  std::vector<int> val_module;
  // Sequence id of each validation frame: the frames of one action seen from
  // one view share it and lie in frame order (sequence).
  std::vector<int> val_sequence;
  const ModuleBank* bank = nullptr;      // the trained action-tuned bank (oracle, soft)
  const BankTrainOptions* train = nullptr;  // grid and training options (global-mdn)
  uint64_t seed = 1;
  int threads = 0;
  // Where set, the methods on the bank share their candidates through it.
  std::shared_ptr<CandidateMemo> candidates;
};

struct BaselineTestData {
  Eigen::MatrixXd x;            // N x D features
  std::vector<int> own_module;  // N, index in the bank of the frame's own module, -1 where none
  // N, the own module where it exists, else the module of the same class at
  // the nearest view (the first such module on a tie): what oracle uses on
  // views without a module (DV-TEST-2).
  std::vector<int> nearest_module;
  // N, the test action (seen from one view) each frame belongs to; its frames
  // lie in frame order (sequence: which frames form a whole action).
  std::vector<int> sequence;
  // Where set, the methods on the bank share their candidates through it.
  std::shared_ptr<CandidateMemo> candidates;
};

struct BaselineOutput {
  Eigen::MatrixXd angles;     // N x 16, degrees
  std::vector<int> selected;  // N module indices, or empty where the method selects nothing
};

class Baseline {
 public:
  virtual ~Baseline() = default;
  virtual std::string name() const = 0;
  virtual void Fit(const BaselineFitData& data) = 0;
  virtual BaselineOutput Predict(const BaselineTestData& test) const = 0;
  // What Fit chose, one line ("lambda 0.01 (of 12 values)").
  virtual std::string Describe() const = 0;
};

// The registered methods besides the bank itself, in table order.
const std::vector<std::string>& BaselineNames();
// Throws Error naming the known methods when `name` is unknown.
std::unique_ptr<Baseline> MakeBaseline(const std::string& name);

// The factories (one per file), listed in baseline.cpp.
std::unique_ptr<Baseline> MakeMeanPoseBaseline();
std::unique_ptr<Baseline> MakeRidgeBaseline();
std::unique_ptr<Baseline> MakeKnnBaseline();
std::unique_ptr<Baseline> MakeGlobalMdnBaseline();
std::unique_ptr<Baseline> MakeOracleBaseline();
std::unique_ptr<Baseline> MakeSoftBaseline();
std::unique_ptr<Baseline> MakeSequenceBaseline();
std::unique_ptr<Baseline> MakeFallbackBaseline();
std::unique_ptr<Baseline> MakeBlendBaseline();
std::unique_ptr<Baseline> MakePeakBaseline();

// Mean squared error per frame (sum over the 16 angles) of `estimate`.
double MeanSquaredError(const Eigen::MatrixXd& estimate, const Eigen::MatrixXd& truth);

// Every module's most probable candidate (N x 16 per module) and
// reconstruction error ||x - forward(candidate)||^2 (N x M), in double.
struct BankCandidates {
  std::vector<Eigen::MatrixXd> candidates;
  Eigen::MatrixXd errors;
};
BankCandidates ComputeCandidates(const ModuleBank& bank, const Eigen::MatrixXd& x,
                                 MdnReadout readout = MdnReadout::kLargestPrior);
// ComputeCandidates once for the methods that read the same bank's
// candidates of the same features (soft, sequence, fallback and blend all
// read those of the test frames, three of them those of the validation
// frames). An entry is found by the bank, the read-out and the values of x,
// so a memo shared with a copy of the data whose x changed (ROBUST's
// perturbed frames) computes afresh; it keeps the last few entries. For one
// thread at a time.
class CandidateMemo {
 public:
  std::shared_ptr<const BankCandidates> Get(const ModuleBank& bank, const Eigen::MatrixXd& x,
                                            MdnReadout readout = MdnReadout::kLargestPrior);
  int computed() const { return computed_; }  // entries computed so far

 private:
  struct Entry {
    const ModuleBank* bank;
    MdnReadout readout;
    Eigen::MatrixXd x;
    std::shared_ptr<const BankCandidates> candidates;
  };
  std::vector<Entry> entries_;  // newest last
  int computed_ = 0;
};
// memo->Get, or ComputeCandidates where memo is null.
std::shared_ptr<const BankCandidates> SharedCandidates(CandidateMemo* memo, const ModuleBank& bank,
                                                       const Eigen::MatrixXd& x,
                                                       MdnReadout readout = MdnReadout::kLargestPrior);
// The module of frame i with the smallest error, the first one on a tie (the
// paper's selection, as ModuleBank::Estimate makes it).
int SmallestErrorModule(const BankCandidates& c, long i);

}  // namespace grasptune
