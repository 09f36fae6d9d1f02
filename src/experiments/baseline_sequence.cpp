// `sequence`: the bank's modules decoded over each whole action instead of
// frame by frame (bank/sequence_decoding.h), on the trained action-tuned bank.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "bank/sequence_decoding.h"
#include "experiments/baseline.h"
#include "pose/angles.h"
#include "util/error.h"

namespace grasptune {
namespace {

std::vector<ModuleKey> Keys(const ModuleBank& bank) {
  std::vector<ModuleKey> k;
  for (const auto& m : bank.modules()) k.push_back(m.key);
  return k;
}

// Frames of each sequence id, in the order they appear (frame order).
std::vector<std::vector<long>> Sequences(const std::vector<int>& ids) {
  std::map<int, size_t> slot;
  std::vector<std::vector<long>> out;
  for (size_t i = 0; i < ids.size(); ++i) {
    auto [it, fresh] = slot.emplace(ids[i], out.size());
    if (fresh) out.emplace_back();
    out[it->second].push_back(long(i));
  }
  return out;
}

// Every sequence decoded; candidates of the decoded modules.
Eigen::MatrixXd Decode(const BankCandidates& c, const std::vector<ModuleKey>& keys, const std::vector<int>& ids,
                       const SequenceOptions& o, std::vector<int>* selected) {
  Eigen::MatrixXd out(c.errors.rows(), kNumAngles);
  if (selected) selected->assign(size_t(c.errors.rows()), 0);
  for (const auto& frames : Sequences(ids)) {
    Eigen::MatrixXd err(long(frames.size()), c.errors.cols());
    for (size_t t = 0; t < frames.size(); ++t) err.row(long(t)) = c.errors.row(frames[t]);
    const SequenceDecoding d = DecodeSequence(keys, err, o);
    for (size_t t = 0; t < frames.size(); ++t) {
      const int m = d.modules[t];
      out.row(frames[t]) = c.candidates[size_t(m)].row(frames[t]);
      if (selected) (*selected)[size_t(frames[t])] = m;
    }
  }
  return out;
}

class Sequence : public Baseline {
 public:
  std::string name() const override { return "sequence"; }
  void Fit(const BaselineFitData& d) override {
    if (!d.bank) Fail("sequence: needs the trained bank");
    if (d.x_val.rows() == 0) Fail("sequence: needs validation frames");
    if (d.val_sequence.size() != size_t(d.x_val.rows())) Fail("sequence: every validation frame needs its action");
    bank_ = d.bank;
    keys_ = Keys(*bank_);
    const auto shared = SharedCandidates(d.candidates.get(), *bank_, d.x_val);
    const BankCandidates& c = *shared;
    options_.error_scale = MedianSmallestError(c.errors);
    best_ = INFINITY;
    for (double cost : {0.0, 1.0, 4.0, 16.0, 64.0, std::numeric_limits<double>::infinity()}) {
      SequenceOptions o = options_;
      o.view_step_cost = cost;
      const double err = MeanSquaredError(Decode(c, keys_, d.val_sequence, o, nullptr), d.t_val);
      if (err < best_) {
        best_ = err;
        options_.view_step_cost = cost;
      }
    }
  }
  BaselineOutput Predict(const BaselineTestData& test) const override {
    if (test.sequence.size() != size_t(test.x.rows())) Fail("sequence: every test frame needs its action");
    BaselineOutput out;
    out.angles = Decode(*SharedCandidates(test.candidates.get(), *bank_, test.x), keys_, test.sequence, options_, &out.selected);
    return out;
  }
  std::string Describe() const override {
    return fmt::format("one class per action, view step cost {:g}, error scale {:.4g} = median smallest validation "
                       "error (validation MSE {:.4g} deg^2)",
                       options_.view_step_cost, options_.error_scale, best_);
  }

 private:
  const ModuleBank* bank_ = nullptr;
  std::vector<ModuleKey> keys_;
  SequenceOptions options_;
  double best_ = INFINITY;
};

}  // namespace

std::unique_ptr<Baseline> MakeSequenceBaseline() { return std::make_unique<Sequence>(); }

}  // namespace grasptune
