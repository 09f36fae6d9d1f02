// global-mdn: one MDN on the pooled training frames of every module, trained
// over the bank's MDN grid (hidden units x kernels) with the bank's MDN
// training options and selection rule: the architecture without action
// tuning. Grid points train in parallel, each with a seed derived from (seed,
// grid point), and the selection is made after all finish (strictly better
// wins, so the first grid point wins ties): the same result whatever the
// thread count.
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "bank/seeds.h"
#include "experiments/baseline.h"
#include "hand/angles.h"
#include "util/error.h"
#include "util/parallel.h"

namespace grasptune {
namespace {

class GlobalMdn : public Baseline {
 public:
  std::string name() const override { return "global-mdn"; }
  void Fit(const BaselineFitData& d) override {
    if (!d.train) Fail("global-mdn: no training options");
    if (d.x_train.rows() == 0 || d.x_val.rows() == 0) Fail("global-mdn: needs training and validation frames");
    const BankTrainOptions& o = *d.train;
    struct Point {
      int hidden, kernels;
    };
    std::vector<Point> grid;
    for (int h : o.mdn_hidden)
      for (int k : o.mdn_kernels) grid.push_back({h, k});
    std::vector<Mdn> nets(grid.size());
    std::vector<double> score(grid.size(), std::numeric_limits<double>::infinity());
    ParallelFor(long(grid.size()), d.threads, [&](long g) {
      TrainOptions t = o.mdn;
      t.seed = DeriveSeed(d.seed, fmt::format("global-mdn:H{}:K{}", grid[g].hidden, grid[g].kernels));
      Mdn m(int(d.x_train.cols()), grid[g].hidden, grid[g].kernels, kNumAngles);
      TrainMdn(m, d.x_train, d.t_train, d.x_val, d.t_val, t);
      const double s = o.select_mdn_by_estimate ? MeanSquaredError(m.PredictMostProbable(d.x_val), d.t_val)
                                                : m.MeanNegLogLikelihood(d.x_val, d.t_val);
      score[g] = std::isfinite(s) ? s : std::numeric_limits<double>::infinity();
      nets[g] = std::move(m);
    });
    int best = -1;
    for (int g = 0; g < int(grid.size()); ++g)
      if (std::isfinite(score[g]) && (best < 0 || score[g] < score[best])) best = g;
    if (best < 0) Fail("global-mdn: every grid point diverged");
    mdn_ = std::move(nets[best]);
    describe_ = fmt::format("H={} K={} of {} grid points (validation {} {:.4g})", grid[best].hidden,
                            grid[best].kernels, grid.size(), o.select_mdn_by_estimate ? "MSE" : "NLL", score[best]);
  }
  BaselineOutput Predict(const BaselineTestData& test) const override {
    BaselineOutput out;
    out.angles = mdn_.PredictMostProbable(test.x);
    return out;
  }
  std::string Describe() const override { return describe_; }

 private:
  Mdn mdn_;
  std::string describe_;
};

}  // namespace

std::unique_ptr<Baseline> MakeGlobalMdnBaseline() { return std::make_unique<GlobalMdn>(); }

}  // namespace grasptune
