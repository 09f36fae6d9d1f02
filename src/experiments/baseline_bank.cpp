// The two methods built on the trained action-tuned bank: `oracle` (the
// candidate of the frame's own module; the bound of selection) and `soft`
// (every candidate weighted by softmax(-err_j / T)). Both evaluate the bank's
// double-precision networks on the features (the bank's float path gives the
// same poses to about 1e-5 degrees).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "bank/sequence_decoding.h"
#include "experiments/baseline.h"
#include "pose/angles.h"
#include "util/error.h"

namespace grasptune {
namespace {

class Oracle : public Baseline {
 public:
  std::string name() const override { return "oracle"; }
  void Fit(const BaselineFitData& d) override {
    if (!d.bank) Fail("oracle: needs the trained bank");
    bank_ = d.bank;
  }
  BaselineOutput Predict(const BaselineTestData& test) const override {
    if (test.nearest_module.size() != size_t(test.x.rows())) Fail("oracle: every test frame needs a module");
    for (int m : test.nearest_module)
      if (m < 0 || m >= bank_->num_modules()) Fail("oracle: a test frame has no module of its class");
    BaselineOutput out;
    out.angles.resize(test.x.rows(), kNumAngles);
    out.selected = test.nearest_module;
    for (int j = 0; j < bank_->num_modules(); ++j) {
      std::vector<long> rows;
      for (long i = 0; i < test.x.rows(); ++i)
        if (test.nearest_module[i] == j) rows.push_back(i);
      if (rows.empty()) continue;
      Eigen::MatrixXd x(long(rows.size()), test.x.cols());
      for (size_t r = 0; r < rows.size(); ++r) x.row(long(r)) = test.x.row(rows[r]);
      const Eigen::MatrixXd pose = ModuleCandidates(bank_->modules()[j], x);
      for (size_t r = 0; r < rows.size(); ++r) out.angles.row(rows[r]) = pose.row(long(r));
    }
    return out;
  }
  std::string Describe() const override { return "candidate of the frame's own module"; }

 private:
  const ModuleBank* bank_ = nullptr;
};

// Softmax of -err / T over the modules, shifted by the smallest error.
Eigen::MatrixXd Combine(const BankCandidates& c, double temperature, std::vector<int>* selected) {
  const long n = c.errors.rows();
  const int m = int(c.errors.cols());
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n, kNumAngles);
  if (selected) selected->assign(size_t(n), 0);
  for (long i = 0; i < n; ++i) {
    const int best = SmallestErrorModule(c, i);
    if (selected) (*selected)[size_t(i)] = best;
    if (temperature <= 0) {
      out.row(i) = c.candidates[best].row(i);
      continue;
    }
    double total = 0;
    for (int j = 0; j < m; ++j) {
      const double w = std::exp(-(c.errors(i, j) - c.errors(i, best)) / temperature);
      total += w;
      out.row(i) += w * c.candidates[j].row(i);
    }
    out.row(i) /= total;
  }
  return out;
}

class Soft : public Baseline {
 public:
  std::string name() const override { return "soft"; }
  void Fit(const BaselineFitData& d) override {
    if (!d.bank) Fail("soft: needs the trained bank");
    if (d.x_val.rows() == 0) Fail("soft: needs validation frames");
    bank_ = d.bank;
    const auto shared = SharedCandidates(d.candidates.get(), *bank_, d.x_val);
    const BankCandidates& c = *shared;
    scale_ = MedianSmallestError(c.errors);
    best_ = INFINITY;
    // factor 0: hard selection (the action-tuned rule), so soft can only match or beat it on validation.
    for (double f : {0.0, 0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0}) {
      const double err = MeanSquaredError(Combine(c, f * scale_, nullptr), d.t_val);
      if (err < best_) {
        best_ = err;
        factor_ = f;
      }
    }
  }
  BaselineOutput Predict(const BaselineTestData& test) const override {
    BaselineOutput out;
    out.angles = Combine(*SharedCandidates(test.candidates.get(), *bank_, test.x), factor_ * scale_, &out.selected);
    return out;
  }
  std::string Describe() const override {
    return fmt::format("T {:.4g} = {:g} x median smallest validation error {:.4g} (validation MSE {:.4g} deg^2)",
                       factor_ * scale_, factor_, scale_, best_);
  }

 private:
  const ModuleBank* bank_ = nullptr;
  double scale_ = 1, factor_ = 1, best_ = INFINITY;
};

}  // namespace

std::unique_ptr<Baseline> MakeOracleBaseline() { return std::make_unique<Oracle>(); }
std::unique_ptr<Baseline> MakeSoftBaseline() { return std::make_unique<Soft>(); }

}  // namespace grasptune
