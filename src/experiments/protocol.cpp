#include "experiments/protocol.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "bank/seeds.h"
#include "experiments/baseline.h"
#include "experiments/perturbation.h"
#include "experiments/presets.h"
#include "util/error.h"
#include "util/progress.h"

namespace grasptune {

std::string MethodSpec::Label() const { return preset == "best" ? method : fmt::format("{} ({})", method, preset); }
std::string MethodSpec::Slug() const { return method + "-" + preset; }

std::vector<MethodSpec> DefaultMethods() {
  std::vector<MethodSpec> m{{"action-tuned", "best"}, {"action-tuned", "paper"}};
  for (const auto& b : BaselineNames()) m.push_back({b, "best"});
  return m;
}

std::vector<std::string> MethodNames() {
  std::vector<std::string> n{"action-tuned"};
  for (const auto& b : BaselineNames()) n.push_back(b);
  return n;
}

bool ProtocolOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& e) {
    if (error) *error = e;
    return false;
  };
  if (repeats < 1) return fail("repeats must be at least 1");
  if (components < 0) return fail("the number of features must be positive (0: each preset's)");
  if (threads < 0) return fail("threads must be >= 0");
  if (methods.empty()) return fail("no methods to run");
  const auto names = MethodNames();
  for (const auto& m : methods) {
    if (std::find(names.begin(), names.end(), m.method) == names.end())
      return fail(fmt::format("unknown method '{}' (known: {})", m.method, fmt::join(names, ", ")));
    if (!IsBankPreset(m.preset))
      return fail(fmt::format("unknown preset '{}' (known: {}, paper+<departure> or no-<departure>+no-<departure>...)", m.preset,
                              fmt::join(BankPresetNames(), ", ")));
    if (m.method != "action-tuned" && m.preset != "best")
      return fail(fmt::format("method '{}' has only the preset 'best'", m.method));
  }
  std::string why;
  if (!split.IsValid(&why)) return fail(why);
  return true;
}

BankTrainOptions ProtocolOptions::TrainOptions(const std::string& preset) const {
  BankTrainOptions o = BankPreset(preset);
  if (quick) {
    o.UseQuickGrid();
    o.mdn.optimizer_options.max_iterations = 100;
    o.mlp.optimizer_options.max_iterations = 150;
  }
  o.threads = threads;
  return o;
}

uint64_t RepeatSeed(uint64_t seed, int repeat) {
  // Repeat 0 keeps the seed itself, so one repeat is the single run of before.
  return repeat == 0 ? seed : DeriveSeed(seed, fmt::format("repeat:{}", repeat));
}

namespace {

MethodRun MakeRun(const MethodSpec& method, int repeat, uint64_t seed, const ActionSplit& split, const Dataset& data,
                  const std::vector<size_t>& rows, const Eigen::MatrixXd& angles, const std::vector<int>& selected,
                  const ModuleBank& bank, bool pooled_views) {
  MethodRun run;
  run.method = method;
  run.repeat = repeat;
  run.seed = seed;
  run.split = split;
  run.rows = rows;
  run.selects = !selected.empty();
  if (angles.rows() != long(rows.size()) || (run.selects && selected.size() != rows.size()))
    Fail("method {}: {} estimates for {} test frames", method.Label(), angles.rows(), rows.size());
  for (size_t r = 0; r < rows.size(); ++r) {
    const size_t i = rows[r];
    Prediction p;
    p.action = data.action[i];
    p.frame = data.frame[i];
    p.true_class = data.class_names[data.grasp_class[i]];
    p.true_view = data.view_azimuth_deg[i];
    if (run.selects) {
      const Module& sel = bank.modules().at(size_t(selected[r]));
      p.selected_class = sel.key.grasp_class;
      p.selected_view = sel.key.azimuth_deg;
    }
    p.truth = data.angles(i);
    p.estimate = angles.row(long(r)).transpose();
    run.predictions.push_back(std::move(p));
  }
  const bool selects = run.selects;
  run.groups = pooled_views ? ComputeMetricsPerClass(run.predictions)
                            : ComputeMetrics(run.predictions, [&](const std::string& c, double v) {
                                return selects && bank.FindModule(ModuleKey{c, v, 0}) >= 0;
                              });
  if (selects) run.confusion = SelectionConfusion(run.predictions);
  return run;
}

}  // namespace

std::vector<MethodRun> RunRepeat(const Dataset& data, const std::string& source, const ExperimentSpec& spec,
                                 const ProtocolOptions& options, int repeat,
                                 const std::function<void(const std::string&)>& status) {
  return RunRepeat(ExperimentFrames{&data, nullptr, nullptr}, source, spec, options, repeat, status);
}

std::vector<MethodRun> RunRepeat(const ExperimentFrames& frames, const std::string& source,
                                 const ExperimentSpec& spec, const ProtocolOptions& options, int repeat,
                                 const std::function<void(const std::string&)>& status) {
  if (!frames.grid) Fail("reproduce: {}: no data set", spec.name);
  if (spec.jittered_training && !frames.jittered)
    Fail("reproduce: {} trains on jittered views, but {} has no jittered companion", spec.name, source);
  if (spec.any_view && !frames.any_view)
    Fail("reproduce: {} tests on random views, but {} has no random-view companion", spec.name, source);
  // Training and validation frames, and test frames, may come from companions.
  const Dataset& data = spec.jittered_training ? *frames.jittered : *frames.grid;
  const Dataset& test_data = spec.any_view ? *frames.any_view : *frames.grid;
  std::string why;
  if (!options.IsValid(&why)) Fail("reproduce: {}", why);
  auto say = [&](const std::string& s) {
    if (status) status(s);
  };
  const uint64_t seed = RepeatSeed(options.seed, repeat);
  BankSpec b;
  b.classes = spec.classes;
  b.views = spec.module_views;
  b.split = options.split;
  b.seed = seed;
  b.components = options.components;
  b.features = options.features;
  b.train = options.TrainOptions("best");
  b.view_band_deg = spec.jittered_training ? spec.view_band_deg : 0;
  const PreparedFeatures prep = PrepareFeatures(data, source, b, frames.augmented);
  say(fmt::format("split and {} features on {} images in {:.1f} s", b.features, prep.fe_images, prep.fe_seconds));

  std::vector<size_t> test_rows;
  for (const auto& cls : spec.classes) {
    if (spec.any_view) {
      std::vector<size_t> rows = SelectFramesAnyView(test_data, cls, b.elevation, prep.split.test.at(cls));
      if (rows.empty()) Fail("the random-view companion of '{}' has no test frames of class {}", source, cls);
      test_rows.insert(test_rows.end(), rows.begin(), rows.end());
    }
    for (double v : spec.test_views) {
      std::vector<size_t> rows = SelectFrames(test_data, cls, v, b.elevation, prep.split.test.at(cls));
      if (rows.empty()) Fail("data set '{}' has no test frames of class {} at view {:g}", source, cls, v);
      test_rows.insert(test_rows.end(), rows.begin(), rows.end());
    }
  }
  std::sort(test_rows.begin(), test_rows.end());
  const std::vector<uint8_t> images = GatherImages(test_data, test_rows);

  // The banks: one per preset of action-tuned, and `best` for the methods built on it.
  std::vector<std::string> presets;
  for (const auto& m : options.methods) {
    const std::string p = m.method == "action-tuned" ? m.preset : "best";
    if (std::find(presets.begin(), presets.end(), p) == presets.end()) presets.push_back(p);
  }
  std::map<std::string, ModuleBank> banks;
  std::map<std::string, double> bank_seconds;
  std::map<std::string, std::vector<std::string>> bank_reports;
  // Features for presets whose frames or D differ from `best`'s (raw frames,
  // not augmented, the paper's D), keyed by (normalised, augmented, D).
  using FeatureKey = std::tuple<bool, bool, int>;
  std::map<FeatureKey, PreparedFeatures> other_prep;
  for (const auto& p : presets) {
    BankSpec bp = b;
    bp.train = options.TrainOptions(p);
    BuildSummary s;
    const FeatureKey kind{bp.train.normalization.enabled, bp.train.augmentation.enabled, bp.Components()};
    const bool other =
        kind != FeatureKey{b.train.normalization.enabled, b.train.augmentation.enabled, b.Components()};
    if (other && !other_prep.count(kind)) other_prep.emplace(kind, PrepareFeatures(data, source, bp, frames.augmented));
    banks.emplace(p, TrainBank(data, source, bp, other ? other_prep.at(kind) : prep, &s));
    bank_seconds[p] = s.seconds;
    bank_reports[p] = s.train.module_reports;
    say(fmt::format("action-tuned bank ({}) trained in {:.1f} s", p, s.seconds));
  }
  // The bank whose features the baselines use: `best`'s (they were fitted on
  // `prep`, best's frames and D) wherever there are baselines, whatever
  // preset of action-tuned came first.
  const ModuleBank& best = banks.count("best") ? banks.at("best") : banks.at(presets.front());

  EstimateOptions eo;
  eo.threads = options.threads;
  const Estimates test_est = best.Estimate(images.data(), test_rows.size(), eo);
  BaselineTestData test;
  test.x = test_est.features.cast<double>();
  for (size_t i : test_rows) {
    const std::string& cls = test_data.class_names[test_data.grasp_class[i]];
    const double view = test_data.view_azimuth_deg[i];
    const int own = best.FindModule(ModuleKey{cls, view, b.elevation});
    int nearest = own;
    for (int j = 0; j < best.num_modules() && own < 0; ++j) {
      const ModuleKey& k = best.modules()[j].key;
      if (k.grasp_class != cls) continue;
      if (nearest < 0 ||
          std::abs(k.azimuth_deg - view) < std::abs(best.modules()[nearest].key.azimuth_deg - view) - 1e-9)
        nearest = j;
    }
    test.own_module.push_back(own);
    test.nearest_module.push_back(nearest);
  }
  {
    // One sequence per test action and view (its frames are in frame order:
    // data set order is class, action, view, frame).
    std::map<std::tuple<int, int, float, float>, int> ids;
    for (size_t i : test_rows) {
      const auto key = std::make_tuple(test_data.grasp_class[i], test_data.action[i], test_data.view_azimuth_deg[i],
                                       test_data.view_elevation_deg[i]);
      test.sequence.push_back(ids.emplace(key, int(ids.size())).first->second);
    }
  }

  BaselineFitData fit;
  fit.x_train = StackRows(prep.modules, &ModuleData::x_train);
  fit.t_train = StackRows(prep.modules, &ModuleData::t_train);
  fit.x_val = StackRows(prep.modules, &ModuleData::x_val);
  fit.t_val = StackRows(prep.modules, &ModuleData::t_val);
  for (size_t m = 0; m < prep.modules.size(); ++m) {
    fit.val_module.insert(fit.val_module.end(), size_t(prep.modules[m].x_val.rows()), int(m));
    // A module's validation frames of one action are one sequence.
    std::map<int, int> ids;
    const int base = int(fit.val_sequence.size());
    for (size_t row : prep.validation_rows[m])
      fit.val_sequence.push_back(base + ids.emplace(data.action[row], int(ids.size())).first->second);
  }
  const BankTrainOptions best_options = options.TrainOptions("best");
  fit.train = &best_options;
  fit.seed = seed;
  fit.threads = options.threads;
  if (banks.count("best")) fit.bank = &banks.at("best");
  // The methods on the bank read the same candidates: computed once.
  fit.candidates = std::make_shared<CandidateMemo>();
  test.candidates = fit.candidates;

  std::vector<MethodRun> runs;
  std::vector<std::unique_ptr<Baseline>> fitted(options.methods.size());  // kept for ROBUST
  for (const auto& m : options.methods) {
    Stopwatch clock;
    if (m.method == "action-tuned") {
      const ModuleBank& bank = banks.at(m.preset);
      const Estimates e = &bank == &best ? test_est : bank.Estimate(images.data(), test_rows.size(), eo);
      runs.push_back(MakeRun(m, repeat, seed, prep.split, test_data, test_rows, e.angles.cast<double>(), e.selected,
                             bank, spec.any_view));
      runs.back().notes = bank_reports.at(m.preset);
      runs.back().seconds = bank_seconds.at(m.preset) + clock.Seconds();
    } else {
      std::unique_ptr<Baseline> method = MakeBaseline(m.method);
      method->Fit(fit);
      const BaselineOutput out = method->Predict(test);
      runs.push_back(
          MakeRun(m, repeat, seed, prep.split, test_data, test_rows, out.angles, out.selected, best, spec.any_view));
      runs.back().notes = {method->Describe()};
      runs.back().seconds = clock.Seconds();
      fitted[runs.size() - 1] = std::move(method);
    }
    say(fmt::format("{} in {:.1f} s", m.Label(), runs.back().seconds));
  }
  if (!options.robust) return runs;

  // ROBUST: the same test frames perturbed, estimated by what was fitted above.
  Stopwatch robust_clock;
  for (const Perturbation& p : RobustPerturbations()) {
    std::vector<uint8_t> perturbed = images;
    ApplyPerturbation(p, perturbed.data(), test_rows.size(), test_data.width, test_data.height, seed,
                      options.threads);
    const Estimates best_p = best.Estimate(perturbed.data(), test_rows.size(), eo);
    BaselineTestData test_p = test;
    test_p.x = best_p.features.cast<double>();
    for (size_t k = 0; k < options.methods.size(); ++k) {
      const MethodSpec& m = options.methods[k];
      MethodRun r;
      if (m.method == "action-tuned") {
        const ModuleBank& bank = banks.at(m.preset);
        const Estimates e = &bank == &best ? best_p : bank.Estimate(perturbed.data(), test_rows.size(), eo);
        r = MakeRun(m, repeat, seed, prep.split, test_data, test_rows, e.angles.cast<double>(), e.selected, bank,
                    spec.any_view);
      } else {
        const BaselineOutput out = fitted[k]->Predict(test_p);
        r = MakeRun(m, repeat, seed, prep.split, test_data, test_rows, out.angles, out.selected, best, spec.any_view);
      }
      runs[k].perturbed.push_back({p.name, std::move(r.groups)});
    }
  }
  say(fmt::format("ROBUST: {} perturbations of {} test frames in {:.1f} s", RobustPerturbations().size(),
                  test_rows.size(), robust_clock.Seconds()));
  return runs;
}

namespace {

void MeanSd(const std::vector<double>& v, double* mean, double* sd) {
  double s = 0;
  for (double x : v) s += x;
  *mean = s / double(v.size());
  double q = 0;
  for (double x : v) q += (x - *mean) * (x - *mean);
  *sd = v.size() > 1 ? std::sqrt(q / double(v.size() - 1)) : 0;
}

}  // namespace

std::vector<SummaryRow> Summarize(const std::vector<const MethodRun*>& runs) {
  if (runs.empty()) Fail("summary: no runs");
  std::vector<SummaryRow> out;
  for (size_t g = 0; g < runs.front()->groups.size(); ++g) {
    const GroupMetrics& first = runs.front()->groups[g];
    std::vector<double> rms, enorm, enorm_std, mae, esel, action_class;
    bool has_esel = true, has_action_class = true;
    for (const MethodRun* r : runs) {
      if (r->groups.size() != runs.front()->groups.size()) Fail("summary: repeats with different rows");
      const GroupMetrics& m = r->groups[g];
      if (m.grasp_class != first.grasp_class || !SameView(m.view, first.view))
        Fail("summary: repeats with different rows");
      rms.push_back(m.rms);
      enorm.push_back(m.enorm_mean);
      enorm_std.push_back(m.enorm_std);
      mae.push_back(m.mae_deg);
      if (m.esel_pct)
        esel.push_back(*m.esel_pct);
      else
        has_esel = false;
      if (m.action_class_pct)
        action_class.push_back(*m.action_class_pct);
      else
        has_action_class = false;
    }
    SummaryRow s;
    s.grasp_class = first.grasp_class;
    s.view = first.view;
    s.all_views = first.all_views;
    s.repeats = int(runs.size());
    MeanSd(rms, &s.rms_mean, &s.rms_sd);
    MeanSd(enorm, &s.enorm_mean, &s.enorm_sd);
    MeanSd(mae, &s.mae_mean, &s.mae_sd);
    double unused;
    MeanSd(enorm_std, &s.enorm_std_mean, &unused);
    if (has_esel) {
      double mean, sd;
      MeanSd(esel, &mean, &sd);
      s.esel_mean = mean;
      s.esel_sd = sd;
    }
    if (has_action_class) {
      double mean, sd;
      MeanSd(action_class, &mean, &sd);
      s.action_class_mean = mean;
      s.action_class_sd = sd;
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace grasptune
