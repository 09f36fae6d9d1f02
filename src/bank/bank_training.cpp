#include "bank/bank_training.h"

#include <cmath>
#include <limits>
#include <mutex>

#include <fmt/format.h>

#include "bank/seeds.h"
#include "bank/training_json.h"
#include "pose/angles.h"
#include "util/error.h"
#include "util/parallel.h"
#include "util/progress.h"

namespace grasptune {

BankTrainOptions::BankTrainOptions() {
  normalization.enabled = true;
  augmentation.enabled = true;
  // Measured on DA-TEST (about 300 training frames from only 5 actions per
  // module; own-module test RMS, mean of PG and WH): with NLL early stopping
  // the best validation point came after 1-6 SCG iterations, because the
  // kernel widths shrink onto the training actions and the validation NLL
  // rises long before the estimate stops improving; the kept network stayed
  // at its initial kernel centres (RMS 1.19). Run to the end, the network
  // overfits (train RMS 0.03, test 0.5-1.2). What helped, each on top of the
  // last: early stopping on the validation error of the estimate itself (0.47),
  // one shared input scale so low-variance PCA components are not amplified
  // into noise (0.36), a width floor of 0.3 in standardised target units and
  // 600 iterations (0.31; ridge regression on the same features: 0.28).
  // Weight decay (alpha 0.01-100) did not help and stays off.
  mdn.optimizer = OptimizerType::kScg;
  mdn.optimizer_options.max_iterations = 600;
  // With the skip path the MDN only models the skip path's residual, and its
  // best validation point comes within the first few iterations (on `paper`,
  // R = 2: after 0-12 of them in DA-TEST and DV-TEST-1), so 50 iterations
  // without improvement are enough; the MDN alone needs 200 to pass its
  // initial rise (kLongMdnPatience, restored with the skip path's departure).
  mdn.optimizer_options.patience = 50;
  mdn.validate_estimate = true;
  mdn.shared_input_scale = true;
  mdn.sigma_floor = 0.3;
  mlp.optimizer = OptimizerType::kRprop;
  mlp.optimizer_options.max_iterations = 500;
  mlp.optimizer_options.patience = 50;
}

void BankTrainOptions::UseQuickGrid() {
  mdn_hidden = {9};
  mdn_kernels = {4};
  mlp_hidden = {9};
}

bool BankTrainOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& e) {
    if (error) *error = e;
    return false;
  };
  if (mdn_hidden.empty() || mdn_kernels.empty() || mlp_hidden.empty()) return fail("every grid needs at least one value");
  for (int v : mdn_hidden)
    if (v < 1) return fail("MDN hidden units must be positive");
  for (int v : mdn_kernels)
    if (v < 1) return fail("MDN kernels must be positive");
  for (int v : mlp_hidden)
    if (v < 1) return fail("forward hidden units must be positive");
  std::string why;
  if (!mdn.IsValid(&why)) return fail("MDN training: " + why);
  if (!mlp.IsValid(&why)) return fail("forward training: " + why);
  if (!normalization.IsValid(&why)) return fail(why);
  if (!augmentation.IsValid(&why)) return fail(why);
  if (threads < 0) return fail("threads must be >= 0");
  if (default_components < 1) return fail("the default number of features must be positive");
  return true;
}

nlohmann::json BankTrainOptions::ToJson() const {
  auto train = [](const TrainOptions& t) {
    return nlohmann::json{{"optimizer", OptimizerTypeToString(t.optimizer)},
                          {"max_iterations", t.optimizer_options.max_iterations},
                          {"patience", t.optimizer_options.patience},
                          {"restarts", t.restarts},
                          {"weight_decay", t.weight_decay},
                          {"sigma_floor", t.sigma_floor},
                          {"validate_estimate", t.validate_estimate},
                          {"shared_input_scale", t.shared_input_scale}};
  };
  return {{"mdn_hidden", mdn_hidden}, {"mdn_kernels", mdn_kernels}, {"mlp_hidden", mlp_hidden},
          {"mdn", train(mdn)},        {"mlp", train(mlp)},          {"seed", seed},
          {"select_mdn_by_estimate", select_mdn_by_estimate}, {"mdn_skip", SkipPathToString(mdn_skip)},
          {"normalization", normalization.ToJson()}, {"augmentation", augmentation.ToJson()},
          {"default_components", default_components}};
}

std::string SkipPathToString(SkipPath p) {
  switch (p) {
    case SkipPath::kNone: return "none";
    case SkipPath::kModule: return "module";
    case SkipPath::kShared: return "shared";
  }
  return "?";
}

SkipPath SkipPathFromString(const std::string& s) {
  for (SkipPath p : {SkipPath::kNone, SkipPath::kModule, SkipPath::kShared})
    if (SkipPathToString(p) == s) return p;
  Fail("unknown skip path '{}' (known: none, module, shared)", s);
}

std::string BankTrainSummary::BriefReport() const {
  return fmt::format("trained {} modules ({} grid jobs) in {:.1f} s", modules, jobs, seconds);
}

std::string ModuleReport(const Module& m) {
  const auto& s = m.selection;
  const GridResult& a = s.mdn_grid.at(s.mdn_choice);
  const std::string skip =
      m.skip.empty() ? std::string()
                     : fmt::format("skip ridge (lambda {:g} x trace/D, val MSE {:.4g}) + ", m.skip.factor,
                                   m.skip.validation_mse);
  if (s.mlp_choice < 0)  // trained without forward models (BankTrainOptions::train_forward)
    return fmt::format("{}: {}MDN H={} K={} (val score {:.4g}, {} it, {}), no forward model, {} train / {} val frames",
                       m.key.Label(), skip, a.hidden, a.kernels, a.validation_score, a.iterations,
                       TerminationToString(s.mdn_summary.termination), s.train_frames, s.validation_frames);
  const GridResult& b = s.mlp_grid.at(s.mlp_choice);
  return fmt::format("{}: {}MDN H={} K={} (val score {:.4g}, {} it, {}), forward L={} (val MSE {:.4g}, {} it), "
                     "{} train / {} val frames",
                     m.key.Label(), skip, a.hidden, a.kernels, a.validation_score, a.iterations,
                     TerminationToString(s.mdn_summary.termination), b.hidden, b.validation_score, b.iterations,
                     s.train_frames, s.validation_frames);
}

namespace {

struct Job {
  int module = 0;
  bool mdn = true;
  int hidden = 0, kernels = 0;
};

struct JobResult {
  Mdn mdn;
  Mlp mlp;
  TrainingSummary summary;
  double score = std::numeric_limits<double>::infinity();
};

// A non-finite validation score (a diverged run) never wins.
double Finite(double v) { return std::isfinite(v) ? v : std::numeric_limits<double>::infinity(); }

// Mean squared error per frame (raw degrees^2) of the most probable kernel's mean.
double MdnEstimateMse(const Mdn& m, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t) {
  return (m.PredictMostProbable(x) - t).rowwise().squaredNorm().mean();
}

// d: the module's data; residual: its MDN targets (t, or t - skip(x)).
JobResult RunJob(const Job& job, const ModuleData& d, const ModuleData& residual, const BankTrainOptions& options) {
  JobResult r;
  const std::string label = fmt::format("{}:{}:H{}:K{}", d.key.Label(), job.mdn ? "mdn" : "mlp", job.hidden, job.kernels);
  if (job.mdn) {
    TrainOptions t = options.mdn;
    t.seed = DeriveSeed(options.seed, label);
    r.mdn = Mdn(int(d.x_train.cols()), job.hidden, job.kernels, kNumAngles);
    r.summary = TrainMdn(r.mdn, d.x_train, residual.t_train, d.x_val, residual.t_val, t);
    // The paper keeps the highest validation likelihood; with the width floor
    // the likelihood ranks grid points by how well their widths fit, not by
    // their estimates, so by default the estimate's error ranks them.
    // On residuals both scores equal those of the whole inverse model: the
    // skip path only shifts every kernel's mean by the same skip(x).
    r.score = options.select_mdn_by_estimate ? Finite(MdnEstimateMse(r.mdn, d.x_val, residual.t_val))
                                             : Finite(r.mdn.MeanNegLogLikelihood(d.x_val, residual.t_val));
  } else {
    TrainOptions t = options.mlp;
    t.seed = DeriveSeed(options.seed, label);
    r.mlp = Mlp({kNumAngles, job.hidden, int(d.x_train.cols())});
    r.summary = TrainMlp(r.mlp, d.t_train, d.x_train, d.t_val, d.x_val, t);
    r.score = Finite(MlpMeanSquaredError(r.mlp, d.t_val, d.x_val));
  }
  return r;
}

// One skip path per module (empty maps for SkipPath::kNone).
std::vector<LinearMap> FitSkipPaths(const std::vector<ModuleData>& data, SkipPath path) {
  std::vector<LinearMap> skips(data.size());
  if (path == SkipPath::kNone) return skips;
  LinearMap shared;
  if (path == SkipPath::kShared) {
    try {
      shared = FitRidge(StackRows(data, &ModuleData::x_train), StackRows(data, &ModuleData::t_train),
                        StackRows(data, &ModuleData::x_val), StackRows(data, &ModuleData::t_val));
    } catch (const Error& e) {
      Fail("bank training: shared skip path: {}", e.what());
    }
  }
  // The module's correction may be anything from a free fit (0) to none at
  // all (infinity: the shared map with the module's mean).
  static const std::vector<double> correction{0, 1e-4, 1e-3, 1e-2, 1e-1, 1, 10, 100, 1e3, 1e4, INFINITY};
  for (size_t m = 0; m < data.size(); ++m) {
    const ModuleData& d = data[m];
    try {
      skips[m] = path == SkipPath::kShared ? FitRidgeTowards(shared, d.x_train, d.t_train, d.x_val, d.t_val, correction)
                                           : FitRidge(d.x_train, d.t_train, d.x_val, d.t_val);
    } catch (const Error& e) {
      Fail("bank training: module {} skip path: {}", d.key.Label(), e.what());
    }
  }
  return skips;
}

}  // namespace

Eigen::MatrixXd StackRows(const std::vector<ModuleData>& data, Eigen::MatrixXd ModuleData::*field) {
  if (data.empty()) return {};
  long n = 0;
  for (const auto& d : data) n += (d.*field).rows();
  Eigen::MatrixXd out(n, (data.front().*field).cols());
  long r = 0;
  for (const auto& d : data) {
    out.middleRows(r, (d.*field).rows()) = d.*field;
    r += (d.*field).rows();
  }
  return out;
}

std::vector<Module> TrainModules(const std::vector<ModuleData>& data, const BankTrainOptions& options,
                                 BankTrainSummary* summary, const std::function<void(long, long)>& progress) {
  std::string why;
  if (!options.IsValid(&why)) Fail("bank training options: {}", why);
  if (data.empty()) Fail("bank training: no modules to train");
  for (const auto& d : data) {
    if (d.x_train.rows() == 0) Fail("bank training: module {} has no training frames", d.key.Label());
    if (d.x_val.rows() == 0) Fail("bank training: module {} has no validation frames", d.key.Label());
  }
  Stopwatch clock;
  // The skip paths first (ridge fits), then the MDNs' targets.
  const std::vector<LinearMap> skips = FitSkipPaths(data, options.mdn_skip);
  std::vector<ModuleData> residuals;
  residuals.reserve(data.size());
  for (size_t m = 0; m < data.size(); ++m) {
    ModuleData r;
    r.key = data[m].key;
    r.t_train = data[m].t_train;
    r.t_val = data[m].t_val;
    if (!skips[m].empty()) {
      r.t_train -= skips[m].Apply(data[m].x_train);
      r.t_val -= skips[m].Apply(data[m].x_val);
    }
    residuals.push_back(std::move(r));
  }
  std::vector<Job> jobs;
  for (int m = 0; m < int(data.size()); ++m) {
    for (int h : options.mdn_hidden)
      for (int k : options.mdn_kernels) jobs.push_back({m, true, h, k});
    if (options.train_forward)
      for (int l : options.mlp_hidden) jobs.push_back({m, false, l, 0});
  }
  std::vector<JobResult> results(jobs.size());
  std::mutex mu;
  long done = 0;
  // Biggest jobs first would balance better, but grid order keeps the schedule
  // simple; the result does not depend on it either way.
  // A job's exception leaves through ParallelFor, its type and message intact.
  ParallelFor(long(jobs.size()), options.threads, [&](long j) {
    // A job runs on one thread: inside the team every product and blocked
    // loss of it already does; with one thread the jobs run on the caller,
    // outside a team, where each network evaluation would otherwise start a
    // team of every core. Only the jobs: the skip paths' products above
    // still take every core, and a thread count there moves their bytes.
    const OmpThreadLimit one_thread(1);
    results[j] = RunJob(jobs[j], data[jobs[j].module], residuals[jobs[j].module], options);
    std::lock_guard<std::mutex> lock(mu);
    ++done;
    if (progress) progress(done, long(jobs.size()));
  });

  std::vector<Module> modules(data.size());
  for (size_t m = 0; m < data.size(); ++m) {
    modules[m].key = data[m].key;
    modules[m].skip = skips[m];
    if (!skips[m].empty()) {
      modules[m].pose_min = data[m].t_train.colwise().minCoeff();
      modules[m].pose_max = data[m].t_train.colwise().maxCoeff();
    }
    modules[m].selection.train_frames = int(data[m].x_train.rows());
    modules[m].selection.validation_frames = int(data[m].x_val.rows());
  }
  // Selection after every job: strictly better wins, so the first grid point
  // wins ties and the choice is reproducible.
  std::vector<double> best_mdn(data.size(), INFINITY), best_mlp(data.size(), INFINITY);
  for (size_t j = 0; j < jobs.size(); ++j) {
    const Job& job = jobs[j];
    JobResult& r = results[j];
    ModuleSelection& s = modules[job.module].selection;
    GridResult g{job.hidden, job.kernels, r.score, r.summary.iterations, r.summary.seconds};
    auto& grid = job.mdn ? s.mdn_grid : s.mlp_grid;
    grid.push_back(g);
    double& best = job.mdn ? best_mdn[job.module] : best_mlp[job.module];
    int& choice = job.mdn ? s.mdn_choice : s.mlp_choice;
    if (choice < 0 || r.score < best) {
      best = r.score;
      choice = int(grid.size()) - 1;
      if (job.mdn) {
        modules[job.module].inverse = std::move(r.mdn);
        s.mdn_summary = r.summary;
      } else {
        modules[job.module].forward = std::move(r.mlp);
        s.mlp_summary = r.summary;
      }
    }
  }
  for (const auto& m : modules)
    if (!std::isfinite(m.selection.mdn_grid[m.selection.mdn_choice].validation_score) ||
        (options.train_forward && !std::isfinite(m.selection.mlp_grid[m.selection.mlp_choice].validation_score)))
      Fail("bank training: every grid point of module {} diverged", m.key.Label());
  if (summary) {
    summary->modules = int(modules.size());
    summary->jobs = int(jobs.size());
    summary->seconds = clock.Seconds();
    summary->module_reports.clear();
    for (const auto& m : modules) summary->module_reports.push_back(ModuleReport(m));
  }
  return modules;
}

}  // namespace grasptune
