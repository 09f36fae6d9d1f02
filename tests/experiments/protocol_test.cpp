// End-to-end tests of the experiment pipeline (repeated splits, the bank and
// every baseline) on a small generated set: 2 classes x 6 actions x 2 views x
// 8 frames of 24x33 images, split 2/1/3, quick grid.
#include "experiments/protocol.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "dataset/generator.h"
#include "experiments/baseline.h"
#include "experiments/perturbation.h"
#include "experiments/presets.h"
#include "util/error.h"
#include "util/json_text.h"
#include "../common/small_dataset.h"

namespace grasptune {
namespace {

GenerateOptions SmallSet() {
  GenerateOptions o = test_support::SmallDatasetOptions({0, 20}, 6, 8, 3);
  o.threads = 2;
  return o;
}

ProtocolOptions SmallProtocol(int threads = 0) {
  ProtocolOptions p;
  p.repeats = 2;
  p.seed = 7;
  p.split = SplitOptions{2, 1, 3};
  p.components = 8;
  p.quick = true;
  p.threads = threads;
  return p;
}

struct ProtocolFixture {
  Dataset data = GenerateDataset(SmallSet());
  std::vector<ExperimentSpec> specs = ExperimentsForViews({0, 20}, {"PG", "WH"});
  // runs[experiment][repeat] = every method's run
  std::vector<std::vector<std::vector<MethodRun>>> runs;
  ProtocolFixture() {
    const ProtocolOptions p = SmallProtocol();
    for (const auto& spec : specs) {
      runs.emplace_back();
      for (int r = 0; r < p.repeats; ++r) runs.back().push_back(RunRepeat(data, "small set", spec, p, r));
    }
  }
};

const ProtocolFixture& SharedProtocolRuns() {
  static const ProtocolFixture f;
  return f;
}

TEST(Protocol, ExperimentsForViewsFollowThePaper) {
  const auto paper = ExperimentsForViews({80, 60, 40, 20, 0, -20, -40, -60, -80}, {"PG", "WH"});
  const auto want = PaperExperiments();
  ASSERT_EQ(paper.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(paper[i].name, want[i].name);
    EXPECT_EQ(paper[i].classes, want[i].classes);
    EXPECT_EQ(paper[i].module_views, want[i].module_views);
    EXPECT_EQ(paper[i].test_views, want[i].test_views);
    EXPECT_EQ(paper[i].esel_applies, want[i].esel_applies);
  }
}

TEST(Protocol, TestFramesComeOnlyFromTestActionsAndEachIsPredictedOncePerMethod) {
  const ProtocolFixture& f = SharedProtocolRuns();
  ASSERT_EQ(f.specs.size(), 3u);
  for (size_t e = 0; e < f.specs.size(); ++e) {
    const ExperimentSpec& spec = f.specs[e];
    for (const auto& repeat : f.runs[e]) {
      ASSERT_EQ(repeat.size(), DefaultMethods().size());
      // Every frame of a test action at a test view, and nothing else.
      const ActionSplit& split = repeat.front().split;
      std::vector<size_t> want;
      for (const auto& cls : spec.classes)
        for (double v : spec.test_views)
          for (size_t i : SelectFrames(f.data, cls, v, 0, split.test.at(cls))) want.push_back(i);
      std::sort(want.begin(), want.end());
      ASSERT_FALSE(want.empty());
      for (const MethodRun& run : repeat) {
        SCOPED_TRACE(spec.name + " " + run.method.Label() + " repeat " + std::to_string(run.repeat));
        EXPECT_EQ(run.rows, want);
        EXPECT_EQ(std::set<size_t>(run.rows.begin(), run.rows.end()).size(), run.rows.size());
        ASSERT_EQ(run.predictions.size(), run.rows.size());
        for (size_t k = 0; k < run.rows.size(); ++k) {
          const Prediction& p = run.predictions[k];
          EXPECT_EQ(split.PartOf(p.true_class, p.action), SplitPart::kTest);
          EXPECT_EQ(p.action, f.data.action[run.rows[k]]);
          EXPECT_TRUE(p.estimate.allFinite());
        }
        // The same split for every method of a repeat.
        EXPECT_EQ(DumpJson(run.split.ToJson()), DumpJson(split.ToJson()));
        int frames = 0;
        for (const auto& g : run.groups) frames += g.frames;
        EXPECT_EQ(frames, int(want.size()));
      }
    }
  }
}

// blend mixes in a module of the same class at a neighbouring view: with one
// view per class it is the action-tuned estimate (to the 1e-5 degrees by which
// the bank's float path and the methods' double path differ), with several it
// changes some estimates, and it never changes which module was selected.
TEST(Protocol, BlendEqualsActionTunedWhereAClassHasOneView) {
  const ProtocolFixture& f = SharedProtocolRuns();
  int single = 0, several = 0;
  for (size_t e = 0; e < f.specs.size(); ++e)
    for (const auto& repeat : f.runs[e]) {
      const MethodRun *tuned = nullptr, *blend = nullptr;
      for (const MethodRun& run : repeat) {
        if (run.method.method == "action-tuned" && run.method.preset == "best") tuned = &run;
        if (run.method.method == "blend") blend = &run;
      }
      ASSERT_TRUE(tuned && blend) << f.specs[e].name;
      ASSERT_EQ(tuned->predictions.size(), blend->predictions.size());
      long differ = 0;
      for (size_t k = 0; k < tuned->predictions.size(); ++k) {
        EXPECT_EQ(tuned->predictions[k].selected_class, blend->predictions[k].selected_class);
        differ += (tuned->predictions[k].estimate - blend->predictions[k].estimate).cwiseAbs().maxCoeff() > 1e-3;
      }
      if (f.specs[e].module_views.size() == 1) {
        EXPECT_EQ(differ, 0) << f.specs[e].name;
        ++single;
      } else {
        EXPECT_GT(differ, 0) << f.specs[e].name;
        ++several;
      }
    }
  EXPECT_GT(single, 0);
  EXPECT_GT(several, 0);
}

TEST(Protocol, EselIsNullOnlyWhereTheOwnModuleDoesNotExist) {
  const ProtocolFixture& f = SharedProtocolRuns();
  for (size_t e = 0; e < f.specs.size(); ++e)
    for (const auto& repeat : f.runs[e])
      for (const MethodRun& run : repeat) {
        SCOPED_TRACE(f.specs[e].name + " " + run.method.Label());
        const bool selects = run.method.method == "action-tuned" || run.method.method == "soft" ||
                             run.method.method == "sequence" || run.method.method == "fallback" ||
                             run.method.method == "blend" || run.method.method == "peak" ||
                             run.method.method == "oracle";
        EXPECT_EQ(run.selects, selects);
        for (const auto& g : run.groups) {
          const bool own = std::any_of(f.specs[e].module_views.begin(), f.specs[e].module_views.end(),
                                       [&](double v) { return SameView(v, g.view); });
          EXPECT_EQ(g.esel_pct.has_value(), selects && own) << g.grasp_class << " " << g.view;
          if (run.method.method == "oracle" && g.esel_pct) {
            EXPECT_EQ(*g.esel_pct, 0.0);
          }
          EXPECT_TRUE(std::isfinite(g.rms));
        }
        for (const auto& p : run.predictions) EXPECT_EQ(p.selected_class.empty(), !selects);
      }
}

TEST(Protocol, RepeatsUseDifferentSplitsAndSeeds) {
  const ProtocolFixture& f = SharedProtocolRuns();
  for (size_t e = 0; e < f.specs.size(); ++e) {
    const auto& a = f.runs[e][0].front();
    const auto& b = f.runs[e][1].front();
    EXPECT_NE(a.seed, b.seed);
    EXPECT_NE(DumpJson(a.split.ToJson()["train"]), DumpJson(b.split.ToJson()["train"])) << f.specs[e].name;
  }
  EXPECT_EQ(RepeatSeed(7, 0), 7u);
}

TEST(Protocol, SummaryIsMeanAndSampleSdOverRepeats) {
  const ProtocolFixture& f = SharedProtocolRuns();
  const auto& repeats = f.runs[0];
  std::vector<const MethodRun*> runs{&repeats[0][0], &repeats[1][0]};
  const std::vector<SummaryRow> s = Summarize(runs);
  ASSERT_EQ(s.size(), runs[0]->groups.size());
  const double a = runs[0]->groups[0].rms, b = runs[1]->groups[0].rms;
  EXPECT_NEAR(s[0].rms_mean, (a + b) / 2, 1e-12);
  EXPECT_NEAR(s[0].rms_sd, std::abs(a - b) / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(s[0].repeats, 2);
}

TEST(Protocol, SameSeedGivesTheSameEstimatesWhateverTheThreadCount) {
  const ProtocolFixture& f = SharedProtocolRuns();
  const std::vector<MethodRun> one = RunRepeat(f.data, "small set", f.specs[0], SmallProtocol(1), 1);
  const std::vector<MethodRun>& many = f.runs[0][1];
  ASSERT_EQ(one.size(), many.size());
  for (size_t m = 0; m < one.size(); ++m) {
    SCOPED_TRACE(one[m].method.Label());
    ASSERT_EQ(one[m].predictions.size(), many[m].predictions.size());
    for (size_t k = 0; k < one[m].predictions.size(); ++k) {
      EXPECT_EQ(one[m].predictions[k].estimate, many[m].predictions[k].estimate);
      EXPECT_EQ(one[m].predictions[k].selected_view, many[m].predictions[k].selected_view);
    }
  }
}

// ROBUST: every method's run carries every perturbation's metrics on the
// same test sets; the unperturbed results are those of a run without ROBUST.
TEST(Protocol, RobustAddsPerturbedMetricsAndLeavesTheRunAlone) {
  const ProtocolFixture& f = SharedProtocolRuns();
  ProtocolOptions p = SmallProtocol();
  p.robust = true;
  const std::vector<MethodRun> robust = RunRepeat(f.data, "small set", f.specs[0], p, 0);
  const std::vector<MethodRun>& plain = f.runs[0][0];
  ASSERT_EQ(robust.size(), plain.size());
  for (size_t m = 0; m < robust.size(); ++m) {
    SCOPED_TRACE(robust[m].method.Label());
    EXPECT_TRUE(plain[m].perturbed.empty());
    ASSERT_EQ(robust[m].perturbed.size(), RobustPerturbations().size());
    ASSERT_EQ(robust[m].groups.size(), plain[m].groups.size());
    for (size_t g = 0; g < plain[m].groups.size(); ++g) EXPECT_EQ(robust[m].groups[g].rms, plain[m].groups[g].rms);
    bool any_differs = false;
    for (size_t k = 0; k < robust[m].perturbed.size(); ++k) {
      const PerturbedRun& pr = robust[m].perturbed[k];
      EXPECT_EQ(pr.perturbation, RobustPerturbations()[k].name);
      ASSERT_EQ(pr.groups.size(), plain[m].groups.size());
      for (size_t g = 0; g < pr.groups.size(); ++g) {
        EXPECT_EQ(pr.groups[g].frames, plain[m].groups[g].frames);
        EXPECT_EQ(pr.groups[g].esel_pct.has_value(), plain[m].groups[g].esel_pct.has_value());
        any_differs = any_differs || pr.groups[g].rms != plain[m].groups[g].rms;
      }
    }
    if (robust[m].method.method != "mean-pose") {
      EXPECT_TRUE(any_differs);
    }
  }
}

// The baselines are fitted on best's features, so they are tested on best's
// too, even where action-tuned with preset paper (raw frames) comes first.
TEST(Protocol, BaselinesUseBestsFeaturesWhateverPresetComesFirst) {
  const ProtocolFixture& f = SharedProtocolRuns();
  ProtocolOptions p = SmallProtocol();
  p.methods = {{"action-tuned", "paper"}, {"ridge", "best"}};
  const std::vector<MethodRun> paper_first = RunRepeat(f.data, "small set", f.specs[0], p, 0);
  p.methods = {{"ridge", "best"}};
  const std::vector<MethodRun> alone = RunRepeat(f.data, "small set", f.specs[0], p, 0);
  ASSERT_EQ(paper_first.size(), 2u);
  ASSERT_EQ(alone.size(), 1u);
  const MethodRun& a = paper_first[1];
  const MethodRun& b = alone[0];
  ASSERT_EQ(a.predictions.size(), b.predictions.size());
  for (size_t i = 0; i < a.predictions.size(); ++i)
    ASSERT_EQ(a.predictions[i].estimate, b.predictions[i].estimate) << "frame " << i;
}

TEST(Protocol, OptionsAreChecked) {
  ProtocolOptions p = SmallProtocol();
  std::string why;
  EXPECT_TRUE(p.IsValid(&why)) << why;
  p.repeats = 0;
  EXPECT_FALSE(p.IsValid(&why));
  p = SmallProtocol();
  p.methods = {{"ridge", "paper"}};
  EXPECT_FALSE(p.IsValid(&why));
  p.methods = {{"no-such-method", "best"}};
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("no-such-method"), std::string::npos);
}

TEST(Presets, PaperSwitchesOffEveryDepartureButTheNamedOne) {
  const BankTrainOptions best = BankPreset("best"), paper = BankPreset("paper"), strict = BankPreset("paper-strict");
  EXPECT_TRUE(best.select_mdn_by_estimate);
  EXPECT_FALSE(paper.select_mdn_by_estimate);
  EXPECT_FALSE(paper.mdn.validate_estimate);
  EXPECT_FALSE(paper.mdn.shared_input_scale);
  EXPECT_EQ(paper.mdn.sigma_floor, TrainOptions{}.sigma_floor);
  EXPECT_EQ(best.mdn_skip, SkipPath::kShared);
  // paper keeps the skip-layer path, each module's own; paper-strict is the MDN alone.
  EXPECT_EQ(paper.mdn_skip, SkipPath::kModule);
  EXPECT_EQ(paper.mdn.optimizer_options.patience, best.mdn.optimizer_options.patience);
  EXPECT_EQ(strict.mdn_skip, SkipPath::kNone);
  EXPECT_EQ(strict.mdn.optimizer_options.patience, kLongMdnPatience);
  int kept = 0;
  for (const auto& d : PaperDepartures()) {
    kept += d.in_paper;
    BankTrainOptions o = strict;
    if (d.in_paper) continue;
    d.revert(o);  // reverting a departure that paper-strict has off changes nothing
    EXPECT_EQ(DumpJson(o.ToJson()), DumpJson(strict.ToJson())) << d.name;
  }
  EXPECT_EQ(kept, 1);
  EXPECT_EQ(strict.select_mdn_by_estimate, paper.select_mdn_by_estimate);
  EXPECT_EQ(strict.mdn.sigma_floor, paper.mdn.sigma_floor);
  // The grid is the paper's in both.
  EXPECT_EQ(paper.mdn_hidden, best.mdn_hidden);
  EXPECT_EQ(paper.mdn_kernels, best.mdn_kernels);
  // Each departure alone changes `best`.
  for (const auto& d : PaperDepartures()) {
    BankTrainOptions o = best;
    d.revert(o);
    EXPECT_NE(DumpJson(o.ToJson()), DumpJson(best.ToJson())) << d.name;
  }
  EXPECT_THROW(BankPreset("fancy"), Error);
}

TEST(Presets, AblationPresetsSwitchOffOneDepartureEach) {
  const BankTrainOptions best = BankPreset("best");
  const auto& names = BankPresetNames();
  for (const auto& d : PaperDepartures()) {
    const std::string name = "no-" + d.name;
    ASSERT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
    BankTrainOptions expected = best;
    d.revert(expected);
    EXPECT_EQ(DumpJson(BankPreset(name).ToJson()), DumpJson(expected.ToJson())) << name;
    EXPECT_NE(DumpJson(BankPreset(name).ToJson()), DumpJson(best.ToJson())) << name;
  }
  EXPECT_EQ(BankPreset("no-mdn-linear-skip").mdn_skip, SkipPath::kNone);
  EXPECT_THROW(BankPreset("no-such-departure"), Error);
}

TEST(Presets, PaperPlusOneDepartureDiffersFromPaperInThatDepartureOnly) {
  const BankTrainOptions best = BankPreset("best"), paper = BankPreset("paper");
  for (const auto& kept : PaperDepartures()) {
    if (kept.in_paper) {
      EXPECT_FALSE(IsBankPreset("paper+" + kept.name)) << kept.name;
      EXPECT_THROW(BankPreset("paper+" + kept.name), Error);
      continue;
    }
    const BankTrainOptions plus = BankPreset("paper+" + kept.name);
    EXPECT_NE(DumpJson(plus.ToJson()), DumpJson(paper.ToJson())) << kept.name;
    BankTrainOptions reverted = plus;
    kept.revert(reverted);  // switching the kept one off again gives paper
    EXPECT_EQ(DumpJson(reverted.ToJson()), DumpJson(paper.ToJson())) << kept.name;
  }
  EXPECT_EQ(BankPreset("paper+mdn-shared-skip").mdn_skip, best.mdn_skip);
  EXPECT_THROW(BankPreset("paper+no-such-departure"), Error);
  EXPECT_TRUE(IsBankPreset("paper+mdn-sigma-floor"));
  EXPECT_FALSE(IsBankPreset("paper+"));
}

TEST(Presets, SeveralDeparturesSwitchedOffAtOnce) {
  const BankTrainOptions best = BankPreset("best");
  const std::string name = "no-frame-normalisation+no-photometric-augmentation";
  ASSERT_TRUE(IsBankPreset(name));
  const BankTrainOptions both = BankPreset(name);
  EXPECT_FALSE(both.normalization.enabled);
  EXPECT_FALSE(both.augmentation.enabled);
  BankTrainOptions expected = best;  // the same as switching the two off one after the other
  for (const auto& d : PaperDepartures())
    if (d.name == "frame-normalisation" || d.name == "photometric-augmentation") d.revert(expected);
  EXPECT_EQ(DumpJson(both.ToJson()), DumpJson(expected.ToJson()));
  EXPECT_EQ(DumpJson(BankPreset("no-photometric-augmentation+no-frame-normalisation").ToJson()),
            DumpJson(both.ToJson()));  // in either order
  // One part unknown, repeated, not a no-, or a single part: not this form.
  for (const std::string bad : {"no-frame-normalisation+no-such-departure", "no-frame-normalisation+no-frame-normalisation",
                                "no-frame-normalisation+paper", "no-frame-normalisation+", "+no-frame-normalisation"}) {
    EXPECT_FALSE(IsBankPreset(bad)) << bad;
    EXPECT_THROW(BankPreset(bad), Error) << bad;
  }
}

}  // namespace
}  // namespace grasptune
