// The candidate memo the methods on the bank share: what it returns is
// ComputeCandidates' result, bit for bit; the same (bank, features,
// read-out) is computed once, other features or another read-out afresh;
// and soft, sequence, fallback, blend and peak predict the same with it as
// without.
#include <gtest/gtest.h>

#include "dataset/generator.h"
#include "experiments/bank_builder.h"
#include "experiments/baseline.h"

namespace grasptune {
namespace candidate_memo_test {

struct Fixture {
  Dataset data;
  ModuleBank bank;
  PreparedFeatures prep;
  Fixture() {
    GenerateOptions o;
    o.classes = {"PG"};
    o.azimuths_deg = {0, 40};
    o.actions = 5;
    o.action.frames = 6;
    o.render.width = 24;
    o.render.height = 33;
    o.render.supersample = 1;
    o.seed = 6;
    o.threads = 2;
    data = GenerateDataset(o);
    BankSpec spec;
    spec.classes = {"PG"};
    spec.views = {0, 40};
    spec.split = SplitOptions{2, 1, 2};
    spec.components = 5;
    spec.train.UseQuickGrid();
    spec.train.mdn.optimizer_options.max_iterations = 20;
    spec.train.mlp.optimizer_options.max_iterations = 20;
    prep = PrepareFeatures(data, "small", spec);
    bank = TrainBank(data, "small", spec, prep);
  }
};

const Fixture& Shared() {
  static const Fixture f;
  return f;
}

void ExpectSame(const BankCandidates& a, const BankCandidates& b) {
  ASSERT_EQ(a.candidates.size(), b.candidates.size());
  for (size_t j = 0; j < a.candidates.size(); ++j) EXPECT_EQ(a.candidates[j], b.candidates[j]);
  EXPECT_EQ(a.errors, b.errors);
}

TEST(CandidateMemo, ComputesEachBankFeaturesAndReadOutOnce) {
  const Fixture& f = Shared();
  const Eigen::MatrixXd x = f.prep.modules[0].x_val, y = f.prep.modules[1].x_val;
  CandidateMemo memo;
  const auto first = memo.Get(f.bank, x);
  ExpectSame(*first, ComputeCandidates(f.bank, x));
  EXPECT_EQ(memo.Get(f.bank, Eigen::MatrixXd(x)).get(), first.get());  // equal values: the same entry
  EXPECT_EQ(memo.computed(), 1);
  ExpectSame(*memo.Get(f.bank, x, MdnReadout::kHighestPeak), ComputeCandidates(f.bank, x, MdnReadout::kHighestPeak));
  ExpectSame(*memo.Get(f.bank, y), ComputeCandidates(f.bank, y));
  EXPECT_EQ(memo.computed(), 3);
  Eigen::MatrixXd moved = x;
  moved(0, 0) += 1e-9;  // one value changed: computed afresh
  ExpectSame(*memo.Get(f.bank, moved), ComputeCandidates(f.bank, moved));
  EXPECT_EQ(memo.computed(), 4);
  ExpectSame(*SharedCandidates(nullptr, f.bank, y), ComputeCandidates(f.bank, y));
}

TEST(CandidateMemo, MethodsPredictTheSameWithIt) {
  const Fixture& f = Shared();
  BaselineFitData fit;
  fit.x_train = StackRows(f.prep.modules, &ModuleData::x_train);
  fit.t_train = StackRows(f.prep.modules, &ModuleData::t_train);
  fit.x_val = StackRows(f.prep.modules, &ModuleData::x_val);
  fit.t_val = StackRows(f.prep.modules, &ModuleData::t_val);
  for (size_t m = 0; m < f.prep.modules.size(); ++m) {
    fit.val_module.insert(fit.val_module.end(), size_t(f.prep.modules[m].x_val.rows()), int(m));
    fit.val_sequence.insert(fit.val_sequence.end(), size_t(f.prep.modules[m].x_val.rows()), int(m));
  }
  fit.bank = &f.bank;
  BaselineTestData test;
  test.x = fit.x_val;
  for (size_t i = 0; i < size_t(test.x.rows()); ++i) {
    test.own_module.push_back(fit.val_module[i]);
    test.nearest_module.push_back(fit.val_module[i]);
    test.sequence.push_back(fit.val_sequence[i]);
  }
  BaselineFitData fit_shared = fit;
  BaselineTestData test_shared = test;
  fit_shared.candidates = std::make_shared<CandidateMemo>();
  test_shared.candidates = fit_shared.candidates;
  for (const std::string name : {"soft", "sequence", "fallback", "blend", "peak"}) {
    auto plain = MakeBaseline(name), shared = MakeBaseline(name);
    plain->Fit(fit);
    shared->Fit(fit_shared);
    const BaselineOutput a = plain->Predict(test), b = shared->Predict(test_shared);
    EXPECT_EQ(a.angles, b.angles) << name;
    EXPECT_EQ(a.selected, b.selected) << name;
    EXPECT_EQ(plain->Describe(), shared->Describe()) << name;
  }
  // The validation frames are the test frames here: one entry per read-out.
  EXPECT_EQ(fit_shared.candidates->computed(), 2);
}

}  // namespace candidate_memo_test
}  // namespace grasptune
