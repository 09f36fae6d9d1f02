#include "bank/module_bank.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "features/pca.h"
#include "../common/test_support.h"
#include "synthetic_bank.h"
#include "util/archive.h"
#include "util/error.h"
#include "test_paths.h"

namespace grasptune {
namespace {

using namespace grasptune::testing;

// Two classes, trained on one set of frames and tested on fresh ones.
struct Problem {
  SyntheticFrames train, val, test;
  ModuleBank bank;
};

std::vector<ModuleData> ModuleDataFor(const ModuleBank& features_of, const SyntheticFrames& train,
                                      const SyntheticFrames& val) {
  RowMatrixF xt = features_of.Features(train.images.data(), train.cls.size());
  RowMatrixF xv = features_of.Features(val.images.data(), val.cls.size());
  std::vector<ModuleData> data(2);
  for (int c = 0; c < 2; ++c) {
    data[c].key = {c == 0 ? "AA" : "BB", 0, 0};
    auto pick = [c](const SyntheticFrames& f, const RowMatrixF& x, Eigen::MatrixXd* xo, Eigen::MatrixXd* to) {
      std::vector<int> rows;
      for (int i = 0; i < int(f.cls.size()); ++i)
        if (f.cls[i] == c) rows.push_back(i);
      xo->resize(rows.size(), x.cols());
      to->resize(rows.size(), kNumAngles);
      for (size_t r = 0; r < rows.size(); ++r) {
        xo->row(r) = x.row(rows[r]).cast<double>();
        to->row(r) = f.angles.row(rows[r]);
      }
    };
    pick(train, xt, &data[c].x_train, &data[c].t_train);
    pick(val, xv, &data[c].x_val, &data[c].t_val);
  }
  return data;
}

// Builds the bank the way the experiments do: PCA on the training images,
// then modules trained on PCA features. A throw-away bank with placeholder
// modules gives the features (so training and estimation share one FE path).
ModuleBank TrainBank(const SyntheticFrames& train, const SyntheticFrames& val, int threads, uint64_t seed,
                     BankTrainSummary* summary = nullptr) {
  std::mt19937_64 rng(seed);
  auto make_pca = [&] {
    auto pca = std::make_unique<Pca>(8);
    std::mt19937_64 r(seed);
    pca->Fit(ToFloatImages(train.images), r);
    return pca;
  };
  // Placeholder module: any trained pair of the right sizes.
  Module placeholder;
  placeholder.key = {"tmp", 0, 0};
  placeholder.inverse = Mdn(8, 2, 1, kNumAngles);
  placeholder.inverse.input_standardizer().Fit(Eigen::MatrixXd::Random(4, 8));
  placeholder.inverse.target_standardizer().Fit(Eigen::MatrixXd::Random(4, kNumAngles));
  placeholder.forward = Mlp({kNumAngles, 2, 8});
  placeholder.forward.input_standardizer().Fit(Eigen::MatrixXd::Random(4, kNumAngles));
  placeholder.forward.target_standardizer().Fit(Eigen::MatrixXd::Random(4, 8));
  std::vector<Module> one;
  one.push_back(std::move(placeholder));
  ModuleBank fe_only(make_pca(), std::move(one));
  BankTrainOptions o = SmallGrid();
  o.threads = threads;
  o.seed = seed;
  std::vector<Module> modules = TrainModules(ModuleDataFor(fe_only, train, val), o, summary);
  return ModuleBank(make_pca(), std::move(modules), nlohmann::json{{"note", "synthetic"}});
}

class BankTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::mt19937_64 rng(42);
    SyntheticClass a = MakeClass(rng), b = MakeClass(rng);
    problem_ = new Problem;
    for (auto* f : {&problem_->train, &problem_->val, &problem_->test}) {
      AddFrames(a, 0, 120, rng, f);
      AddFrames(b, 1, 120, rng, f);
    }
    problem_->bank = TrainBank(problem_->train, problem_->val, 2, 3);
  }
  static void TearDownTestSuite() { delete problem_; }
  static Problem* problem_;
};
Problem* BankTest::problem_ = nullptr;

TEST_F(BankTest, SelectionPicksTheRightModuleAndPosesAreAccurate) {
  const auto& test = problem_->test;
  Estimates e = problem_->bank.Estimate(test.images.data(), test.cls.size());
  ASSERT_EQ(e.size(), int(test.cls.size()));
  int right = 0;
  double sq_err = 0, sq_spread = 0;
  Eigen::RowVectorXd mean = test.angles.colwise().mean();
  for (int i = 0; i < e.size(); ++i) {
    right += e.selected[i] == test.cls[i];
    // The selected module's error is the row minimum.
    EXPECT_FLOAT_EQ(e.errors(i, e.selected[i]), e.errors.row(i).minCoeff());
    sq_err += (e.angles.row(i).cast<double>() - test.angles.row(i)).squaredNorm();
    sq_spread += (test.angles.row(i) - mean).squaredNorm();
  }
  EXPECT_GE(right, 0.97 * e.size());
  EXPECT_LT(sq_err / sq_spread, 0.1);  // RMS in the paper's sense, far below 1
}

TEST_F(BankTest, SoftCombinationLimits) {
  const auto& test = problem_->test;
  const ModuleBank& bank = problem_->bank;
  Estimates hard = bank.Estimate(test.images.data(), 20);
  EstimateOptions cold;
  cold.soft_combination = true;
  cold.temperature = 1e-9;  // all weight on the best module
  Estimates c = bank.Estimate(test.images.data(), 20, cold);
  EXPECT_TRUE(c.angles.isApprox(hard.angles, 1e-5f));
  EstimateOptions hot = cold;
  hot.temperature = 1e12;  // equal weights: the mean of the candidates
  Estimates h = bank.Estimate(test.images.data(), 20, hot);
  // With equal weights the estimate lies between the two candidates; it is
  // not the hard one unless the candidates coincide.
  EXPECT_GT((h.angles - hard.angles).norm(), 1.0f);
  EstimateOptions bad = cold;
  bad.temperature = 0;
  EXPECT_THROW(bank.Estimate(test.images.data(), 2, bad), Error);
}

// The eq. 48 read-out: each module's candidate is its MDN's highest-peak
// kernel mean (plus skip path, clamped), the errors are its forward model's
// on that candidate, and selection is the smallest error, as in the default.
TEST_F(BankTest, HighestPeakReadoutSelectsAmongThePeakCandidates) {
  const auto& test = problem_->test;
  const ModuleBank& bank = problem_->bank;
  EstimateOptions peak;
  peak.readout = MdnReadout::kHighestPeak;
  const int n = 30;
  Estimates e = bank.Estimate(test.images.data(), n, peak);
  const Eigen::MatrixXd x = e.features.cast<double>();
  for (int j = 0; j < bank.num_modules(); ++j) {
    const Module& m = bank.modules()[size_t(j)];
    const Eigen::MatrixXd pose = ModuleCandidates(m, x, MdnReadout::kHighestPeak);
    const Eigen::VectorXd err = (m.forward.Predict(pose) - x).rowwise().squaredNorm();
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(e.errors(i, j), err(i), 1e-4 * std::max(1.0, err(i)));
      if (e.selected[size_t(i)] == j) {
        EXPECT_TRUE(e.angles.row(i).cast<double>().isApprox(pose.row(i), 1e-5)) << i;
      }
    }
  }
  for (int i = 0; i < n; ++i) EXPECT_FLOAT_EQ(e.errors(i, e.selected[size_t(i)]), e.errors.row(i).minCoeff());
}

void ExpectSameBytes(const Estimates& a, const Estimates& b, const std::string& what) {
  EXPECT_EQ(a.features, b.features) << what;
  EXPECT_EQ(a.errors, b.errors) << what;
  EXPECT_EQ(a.angles, b.angles) << what;
  EXPECT_EQ(a.selected, b.selected) << what;
}

// Rows [r0, r0 + n) of an estimate.
Estimates Rows(const Estimates& e, size_t r0, size_t n) {
  Estimates out;
  out.features = e.features.middleRows(r0, n);
  out.errors = e.errors.middleRows(r0, n);
  out.angles = e.angles.middleRows(r0, n);
  out.selected.assign(e.selected.begin() + r0, e.selected.begin() + r0 + n);
  return out;
}

TEST_F(BankTest, BatchSizeAndThreadCountDoNotChangeABit) {
  const auto& test = problem_->test;
  const ModuleBank& bank = problem_->bank;
  const size_t n = test.cls.size();
  EstimateOptions one;
  one.threads = 1;
  const Estimates a = bank.Estimate(test.images.data(), n, one);
  for (int threads : {0, 2, 3}) {
    EstimateOptions o;
    o.threads = threads;
    ExpectSameBytes(a, bank.Estimate(test.images.data(), n, o), fmt::format("{} threads", threads));
  }
  // One image at a time, and batches that cut the internal blocks anywhere.
  for (size_t batch : {size_t(1), size_t(5), size_t(31), size_t(33), size_t(100)}) {
    Estimates part;
    for (size_t r0 = 0; r0 < n; r0 += batch) {
      const size_t rows = std::min(batch, n - r0);
      bank.EstimateInto(test.images.data() + r0 * kPixels, rows, one, &part);
      ExpectSameBytes(Rows(a, r0, rows), part, fmt::format("batch {} at row {}", batch, r0));
      if (HasFailure()) return;
    }
  }
}

TEST_F(BankTest, ConcurrentEstimatesFromOneModelGiveTheSameBytes) {
  // One loaded model, several std::threads estimating at once (each with its
  // own OpenMP threads as well): every result equals the one-thread result.
  const auto& test = problem_->test;
  const std::string bytes = problem_->bank.SaveToBytes();
  const ModuleBank bank = ModuleBank::LoadFromBytes(bytes, "mem");
  const size_t n = test.cls.size();
  EstimateOptions one;
  one.threads = 1;
  const Estimates reference = bank.Estimate(test.images.data(), n, one);
  constexpr int kThreads = 4;
  std::vector<Estimates> got(kThreads * 3);
  std::vector<std::thread> pool;
  for (int t = 0; t < kThreads; ++t)
    pool.emplace_back([&, t] {
      for (int rep = 0; rep < 3; ++rep) {
        EstimateOptions o;
        o.threads = 1 + (t + rep) % 2;
        bank.EstimateInto(test.images.data(), n, o, &got[t * 3 + rep]);
      }
    });
  for (auto& th : pool) th.join();
  for (size_t i = 0; i < got.size(); ++i) ExpectSameBytes(reference, got[i], fmt::format("run {}", i));
}

TEST_F(BankTest, SaveLoadRoundTripGivesIdenticalEstimates) {
  const auto& test = problem_->test;
  const ModuleBank& bank = problem_->bank;
  const auto path = test_support::TestTempDir() / "bank.gtm";
  bank.Save(path);
  ModuleBank loaded = ModuleBank::Load(path);
  std::filesystem::remove(path);
  ASSERT_EQ(loaded.num_modules(), 2);
  EXPECT_EQ(loaded.modules()[1].key.grasp_class, "BB");
  EXPECT_EQ(loaded.info()["note"].get<std::string>(), "synthetic");
  EXPECT_EQ(loaded.modules()[0].selection.mdn_grid.size(), 4u);
  EXPECT_EQ(loaded.modules()[0].selection.mdn_choice, bank.modules()[0].selection.mdn_choice);
  for (int m = 0; m < 2; ++m) {  // the default training fits a skip path
    ASSERT_FALSE(bank.modules()[m].skip.empty());
    EXPECT_EQ(loaded.modules()[m].skip.w, bank.modules()[m].skip.w);
    EXPECT_EQ(loaded.modules()[m].skip.t_mean, bank.modules()[m].skip.t_mean);
  }
  Estimates a = bank.Estimate(test.images.data(), test.cls.size());
  Estimates b = loaded.Estimate(test.images.data(), test.cls.size());
  EXPECT_EQ(a.angles, b.angles);
  EXPECT_EQ(a.errors, b.errors);
  EXPECT_EQ(a.selected, b.selected);
}

TEST_F(BankTest, BadModelFilesAreErrors) {
  std::string bytes = problem_->bank.SaveToBytes();
  EXPECT_NO_THROW(ModuleBank::LoadFromBytes(bytes, "mem"));
  std::string flipped = bytes;
  flipped[bytes.size() / 3] ^= 0x10;
  EXPECT_THROW(ModuleBank::LoadFromBytes(flipped, "mem"), Error);
  EXPECT_THROW(ModuleBank::LoadFromBytes(bytes.substr(0, bytes.size() / 2), "mem"), Error);
  EXPECT_THROW(ModuleBank::LoadFromBytes("not a model", "mem"), Error);
  ArchiveWriter other("mdn");
  other.I64("bank_format", 1);
  EXPECT_THROW(ModuleBank::LoadFromBytes(other.Bytes(), "mem"), Error);  // wrong kind
  ArchiveWriter future("system");
  future.I64("bank_format", 99);
  try {
    ModuleBank::LoadFromBytes(future.Bytes(), "model.gtm");
    FAIL() << "a future format must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("model.gtm"), std::string::npos);
  }
  EXPECT_THROW(ModuleBank::Load("/nonexistent/dir/model.gtm"), Error);
}

TEST(BankTraining, SameResultWhateverTheThreadCount) {
  std::mt19937_64 rng(9);
  SyntheticClass a = MakeClass(rng), b = MakeClass(rng);
  SyntheticFrames train, val;
  for (auto* f : {&train, &val}) {
    AddFrames(a, 0, 60, rng, f);
    AddFrames(b, 1, 60, rng, f);
  }
  BankTrainSummary s1, s2;
  ModuleBank one = TrainBank(train, val, 1, 5, &s1);
  ModuleBank two = TrainBank(train, val, 2, 5, &s2);
  EXPECT_EQ(s1.jobs, 2 * (2 * 2 + 1));
  for (int m = 0; m < 2; ++m) {
    EXPECT_EQ(one.modules()[m].inverse.parameters(), two.modules()[m].inverse.parameters());
    EXPECT_EQ(one.modules()[m].forward.parameters(), two.modules()[m].forward.parameters());
    EXPECT_EQ(one.modules()[m].selection.mdn_choice, two.modules()[m].selection.mdn_choice);
  }
  EXPECT_EQ(s1.module_reports, s2.module_reports);
  BankTrainSummary s3;
  ModuleBank other_seed = TrainBank(train, val, 2, 6, &s3);
  EXPECT_NE(one.modules()[0].inverse.parameters(), other_seed.modules()[0].inverse.parameters());
}

TEST(BankTraining, BadInput) {
  std::vector<ModuleData> none;
  EXPECT_THROW(TrainModules(none, SmallGrid()), Error);
  std::vector<ModuleData> empty(1);
  empty[0].key = {"PG", 0, 0};
  EXPECT_THROW(TrainModules(empty, SmallGrid()), Error);
  BankTrainOptions o = SmallGrid();
  o.mdn_kernels.clear();
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
}

}  // namespace
}  // namespace grasptune

namespace grasptune {
namespace {

// Poses linear in the features (plus 0.1 degree noise): the skip path alone
// explains them, so the module's candidates must be near exact with it and
// clearly worse with the MDN alone under the same budget.
TEST(BankTraining, LinearSkipPathCapturesALinearMapping) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0, 1);
  const Eigen::MatrixXd a = Eigen::MatrixXd::NullaryExpr(5, kNumAngles, [&] { return 10 * g(rng); });
  auto make = [&](int n, Eigen::MatrixXd* x, Eigen::MatrixXd* t) {
    *x = Eigen::MatrixXd::NullaryExpr(n, 5, [&] { return g(rng); });
    *t = ((*x) * a).array() + 40;
    *t += Eigen::MatrixXd::NullaryExpr(n, kNumAngles, [&] { return 0.1 * g(rng); });
  };
  std::vector<ModuleData> data(1);
  data[0].key = {"PG", 0, 0};
  make(200, &data[0].x_train, &data[0].t_train);
  make(100, &data[0].x_val, &data[0].t_val);
  // Test features inside the training range (candidates are clamped to the
  // training poses' range).
  Eigen::MatrixXd x_test = 0.5 * Eigen::MatrixXd::NullaryExpr(100, 5, [&] { return g(rng); });
  Eigen::MatrixXd t_test = (x_test * a).array() + 40;
  BankTrainOptions o = SmallGrid();
  o.mdn.optimizer_options.max_iterations = 30;
  auto mse = [&](const Module& m) { return (ModuleCandidates(m, x_test) - t_test).rowwise().squaredNorm().mean(); };
  o.mdn_skip = SkipPath::kNone;
  const Module without = TrainModules(data, o).front();
  EXPECT_TRUE(without.skip.empty());
  const double variance = (t_test.rowwise() - t_test.colwise().mean()).rowwise().squaredNorm().mean();
  for (SkipPath path : {SkipPath::kModule, SkipPath::kShared}) {
    o.mdn_skip = path;
    const Module with = TrainModules(data, o).front();
    ASSERT_FALSE(with.skip.empty());
    EXPECT_LT(mse(with), 1e-3 * variance) << SkipPathToString(path);
    EXPECT_GT(mse(without), 10 * mse(with)) << SkipPathToString(path);
  }
  EXPECT_EQ(SkipPathFromString("shared"), SkipPath::kShared);
  EXPECT_THROW(SkipPathFromString("pooled"), Error);
}

// Two modules sharing one noisy linear mapping, the second with only 7
// training frames: the shared skip path lends it the first module's frames.
TEST(BankTraining, SharedSkipPathHelpsAModuleWithFewFrames) {
  std::mt19937_64 rng(12);
  std::normal_distribution<double> g(0, 1);
  const Eigen::MatrixXd a = Eigen::MatrixXd::NullaryExpr(5, kNumAngles, [&] { return 10 * g(rng); });
  auto make = [&](int n, Eigen::MatrixXd* x, Eigen::MatrixXd* t) {
    *x = Eigen::MatrixXd::NullaryExpr(n, 5, [&] { return g(rng); });
    *t = ((*x) * a).array() + 40;
    *t += Eigen::MatrixXd::NullaryExpr(n, kNumAngles, [&] { return 5 * g(rng); });
  };
  std::vector<ModuleData> data(2);
  data[0].key = {"PG", 0, 0};
  data[1].key = {"WH", 0, 0};
  make(300, &data[0].x_train, &data[0].t_train);
  make(100, &data[0].x_val, &data[0].t_val);
  make(7, &data[1].x_train, &data[1].t_train);
  make(100, &data[1].x_val, &data[1].t_val);
  Eigen::MatrixXd x_test, t_test;
  make(200, &x_test, &t_test);
  BankTrainOptions o = SmallGrid();
  o.mdn.optimizer_options.max_iterations = 10;
  auto skip_mse = [&](SkipPath path) {
    o.mdn_skip = path;
    const Module m = TrainModules(data, o)[1];
    return (m.skip.Apply(x_test) - t_test).rowwise().squaredNorm().mean();
  };
  const double noise = 25.0 * kNumAngles;  // the error of the true map
  const double shared = skip_mse(SkipPath::kShared), own = skip_mse(SkipPath::kModule);
  EXPECT_LT(shared, 1.2 * noise);
  EXPECT_GT(own, 1.5 * shared);
}

}  // namespace
}  // namespace grasptune

namespace grasptune {
namespace {
// The fuzzers' seeds must be valid inputs of today's readers: a format change
// that left the model seed stale once made fuzz_archive meet nothing but the
// version check (140 edges in 7.5 million runs).
TEST(FuzzSeeds, ModelSeedsLoad) {
  int seeds = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(GRASPTUNE_SOURCE_DIR) / "fuzz/corpus/archive")) {
    ++seeds;
    EXPECT_NO_THROW(ModuleBank::Load(entry.path())) << entry.path();
  }
  EXPECT_GE(seeds, 1);
}

// Model files of every earlier format still load (tests/bank/data/, made by
// make_old_formats.cpp there from the format 3 seed): the same modules, with
// what that format held: format 1 no skip path, formats 1 and 2 no pose
// range; and they estimate.
TEST(OldModelFiles, EveryEarlierFormatLoads) {
  const std::filesystem::path src(GRASPTUNE_SOURCE_DIR);
  const ModuleBank now = ModuleBank::Load(src / "fuzz/corpus/archive/tiny.gtm");
  std::mt19937 rng(4);
  std::vector<uint8_t> images(size_t(3 * now.pixels()));
  for (auto& p : images) p = uint8_t(rng() & 0xff);
  for (int format : {1, 2}) {
    SCOPED_TRACE(format);
    const ModuleBank old = ModuleBank::Load(src / fmt::format("tests/bank/data/bank_format{}.gtm", format));
    ASSERT_EQ(old.num_modules(), now.num_modules());
    for (int m = 0; m < now.num_modules(); ++m) {
      EXPECT_EQ(old.modules()[m].key.Label(), now.modules()[m].key.Label());
      EXPECT_EQ(old.modules()[m].skip.empty(), format == 1 || now.modules()[m].skip.empty());
      EXPECT_EQ(old.modules()[m].pose_min.size(), 0);
    }
    const Estimates e = old.Estimate(images.data(), 3);
    ASSERT_EQ(e.angles.rows(), 3);
    EXPECT_TRUE(e.angles.allFinite());
  }
  bool some_skip = false;
  for (const auto& m : now.modules()) some_skip = some_skip || !m.skip.empty();
  EXPECT_TRUE(some_skip) << "the seed has no skip path: format 1's file tests nothing more than format 2's";
}

TEST(OldModelFiles, AFormatFromTheFutureIsRefusedByName) {
  ArchiveWriter future("system");
  future.I64("bank_format", 5);
  const std::string e = test_support::ErrorOf([&] { ModuleBank::LoadFromBytes(future.Bytes(), "new.gtm"); });
  EXPECT_NE(e.find("model file 'new.gtm' has system format 5, this grasptune reads formats 1 to 4 (written by a "
                   "newer grasptune?)"),
            std::string::npos)
      << e;
}
}  // namespace
}  // namespace grasptune

namespace grasptune {
namespace train_forward_test {

// Without forward models (global-mdn's case) the inverse models and their
// selection are those of a full training, bit for bit (every job has its own
// seed), and no forward grid point is trained.
TEST(BankTraining, WithoutForwardModelsTheInverseModelsAreTheSame) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0, 1);
  const Eigen::MatrixXd a = Eigen::MatrixXd::NullaryExpr(5, kNumAngles, [&] { return 10 * g(rng); });
  auto make = [&](int n, Eigen::MatrixXd* x, Eigen::MatrixXd* t) {
    *x = Eigen::MatrixXd::NullaryExpr(n, 5, [&] { return g(rng); });
    *t = ((*x) * a).array() + 40;
    *t += Eigen::MatrixXd::NullaryExpr(n, kNumAngles, [&] { return 3 * g(rng); });
  };
  std::vector<ModuleData> data(2);
  data[0].key = {"PG", 0, 0};
  data[1].key = {"WH", 0, 0};
  for (auto& d : data) {
    make(120, &d.x_train, &d.t_train);
    make(60, &d.x_val, &d.t_val);
  }
  BankTrainOptions o = grasptune::testing::SmallGrid();
  o.mdn.optimizer_options.max_iterations = 20;
  o.mlp.optimizer_options.max_iterations = 20;
  o.threads = 2;
  BankTrainSummary full_summary, inverse_summary;
  const std::vector<Module> full = TrainModules(data, o, &full_summary);
  o.train_forward = false;
  const std::vector<Module> inverse = TrainModules(data, o, &inverse_summary);
  ASSERT_EQ(inverse.size(), full.size());
  EXPECT_EQ(inverse_summary.jobs, full_summary.jobs - int(data.size() * o.mlp_hidden.size()));
  const Eigen::MatrixXd x = data[0].x_val;
  for (size_t m = 0; m < full.size(); ++m) {
    EXPECT_TRUE(inverse[m].selection.mlp_grid.empty());
    EXPECT_EQ(inverse[m].selection.mdn_choice, full[m].selection.mdn_choice);
    ASSERT_EQ(inverse[m].selection.mdn_grid.size(), full[m].selection.mdn_grid.size());
    for (size_t j = 0; j < full[m].selection.mdn_grid.size(); ++j)
      EXPECT_EQ(inverse[m].selection.mdn_grid[j].validation_score, full[m].selection.mdn_grid[j].validation_score);
    EXPECT_EQ(ModuleCandidates(inverse[m], x), ModuleCandidates(full[m], x));
    EXPECT_NE(inverse_summary.module_reports[m].find("no forward model"), std::string::npos);
  }
}

}  // namespace train_forward_test
}  // namespace grasptune
