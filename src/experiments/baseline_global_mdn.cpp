// global-mdn: one inverse model on the pooled training frames of every
// module, trained by the bank's own TrainModules over the bank's MDN grid
// with the bank's training options (skip path included) and selection rule:
// the architecture without action tuning. The same result whatever the
// thread count, as the bank's.
#include <fmt/format.h>

#include "bank/bank_training.h"
#include "bank/seeds.h"
#include "experiments/baseline.h"
#include "util/error.h"

namespace grasptune {
namespace {

class GlobalMdn : public Baseline {
 public:
  std::string name() const override { return "global-mdn"; }
  void Fit(const BaselineFitData& d) override {
    if (!d.train) Fail("global-mdn: no training options");
    if (d.x_train.rows() == 0 || d.x_val.rows() == 0) Fail("global-mdn: needs training and validation frames");
    // One module on the pooled frames, trained as the bank trains its modules;
    // its forward model would not be used, so none is trained.
    BankTrainOptions o = *d.train;
    o.train_forward = false;
    o.seed = DeriveSeed(d.seed, "global-mdn");
    o.threads = d.threads;
    std::vector<ModuleData> pooled(1);
    pooled[0].key = {"pooled", 0, 0};
    pooled[0].x_train = d.x_train;
    pooled[0].t_train = d.t_train;
    pooled[0].x_val = d.x_val;
    pooled[0].t_val = d.t_val;
    module_ = std::move(TrainModules(pooled, o).front());
    const ModuleSelection& s = module_.selection;
    const GridResult& g = s.mdn_grid.at(size_t(s.mdn_choice));
    describe_ = fmt::format("{}MDN H={} K={} of {} grid points (validation {} {:.4g})",
                            module_.skip.empty() ? "" : "skip ridge + ", g.hidden, g.kernels, s.mdn_grid.size(),
                            o.select_mdn_by_estimate ? "MSE" : "NLL", g.validation_score);
  }
  BaselineOutput Predict(const BaselineTestData& test) const override {
    BaselineOutput out;
    out.angles = ModuleCandidates(module_, test.x);
    return out;
  }
  std::string Describe() const override { return describe_; }

 private:
  Module module_;
  std::string describe_;
};

}  // namespace

std::unique_ptr<Baseline> MakeGlobalMdnBaseline() { return std::make_unique<GlobalMdn>(); }

}  // namespace grasptune
