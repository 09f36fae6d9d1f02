#include "experiments/bank_builder.h"

#include <algorithm>
#include <map>
#include <set>

#include <fmt/format.h>

#include "features/pca.h"
#include "bank/seeds.h"
#include "util/error.h"
#include "util/parallel.h"
#include "util/json_text.h"
#include "util/progress.h"

namespace grasptune {

bool BankSpec::IsValid(std::string* error) const {
  auto fail = [error](const std::string& e) {
    if (error) *error = e;
    return false;
  };
  if (classes.empty()) return fail("no grasp classes");
  if (views.empty()) return fail("no views");
  if (components < 0) return fail("the number of features must be positive (0: the preset's)");
  std::string why;
  if (!split.IsValid(&why)) return fail(why);
  if (!train.IsValid(&why)) return fail(why);
  return true;
}

std::string BuildSummary::BriefReport() const {
  return fmt::format("features: PCA on {} images in {:.1f} s; {}; total {:.1f} s", fe_images, fe_seconds,
                     train.BriefReport(), seconds);
}

namespace {

template <class AzimuthOk>
std::vector<size_t> SelectRows(const Dataset& data, const std::string& cls, double elevation,
                               const std::vector<int>& actions, AzimuthOk azimuth_ok) {
  auto it = std::find(data.class_names.begin(), data.class_names.end(), cls);
  if (it == data.class_names.end()) return {};
  const int c = int(it - data.class_names.begin());
  std::vector<size_t> rows;
  for (size_t i = 0; i < data.size(); ++i)
    if (data.grasp_class[i] == c && azimuth_ok(double(data.view_azimuth_deg[i])) &&
        SameView(data.view_elevation_deg[i], elevation) &&
        std::binary_search(actions.begin(), actions.end(), data.action[i]))
      rows.push_back(i);
  return rows;
}

}  // namespace

std::vector<size_t> SelectFrames(const Dataset& data, const std::string& cls, double azimuth, double elevation,
                                 const std::vector<int>& actions) {
  return SelectRows(data, cls, elevation, actions, [&](double az) { return SameView(az, azimuth); });
}

std::vector<size_t> SelectFramesNear(const Dataset& data, const std::string& cls, double azimuth, double band_deg,
                                     double elevation, const std::vector<int>& actions) {
  if (band_deg <= 0) return SelectFrames(data, cls, azimuth, elevation, actions);
  return SelectRows(data, cls, elevation, actions, [&](double az) { return std::abs(az - azimuth) <= band_deg; });
}

std::vector<size_t> SelectFramesAnyView(const Dataset& data, const std::string& cls, double elevation,
                                        const std::vector<int>& actions) {
  return SelectRows(data, cls, elevation, actions, [](double) { return true; });
}

std::vector<uint8_t> GatherImages(const Dataset& data, const std::vector<size_t>& rows) {
  const size_t p = data.pixels_per_image();
  std::vector<uint8_t> out(rows.size() * p);
  for (size_t r = 0; r < rows.size(); ++r) std::copy_n(data.image(rows[r]), p, out.data() + r * p);
  return out;
}

namespace {

std::map<std::string, int> ActionsPerClass(const Dataset& data, const std::vector<std::string>& classes,
                                           const std::string& source) {
  std::map<std::string, int> count;
  for (const auto& cls : classes) {
    auto it = std::find(data.class_names.begin(), data.class_names.end(), cls);
    if (it == data.class_names.end())
      Fail("data set '{}' has no grasp class '{}' (it has {})", source, cls, fmt::join(data.class_names, ", "));
    const int c = int(it - data.class_names.begin());
    std::set<int> actions;
    for (size_t i = 0; i < data.size(); ++i)
      if (data.grasp_class[i] == c) actions.insert(data.action[i]);
    // Actions are numbered 0..n-1 within a class; a gap would make the split
    // pick actions that do not exist.
    if (actions.empty() || *actions.rbegin() != int(actions.size()) - 1)
      Fail("data set '{}': actions of class '{}' are not numbered 0..n-1", source, cls);
    count[cls] = int(actions.size());
  }
  return count;
}

Eigen::MatrixXd AnglesOf(const Dataset& data, const std::vector<size_t>& rows) {
  Eigen::MatrixXd t(rows.size(), kNumAngles);
  for (size_t r = 0; r < rows.size(); ++r) t.row(r) = data.angles(rows[r]).transpose();
  return t;
}

// The frames a bank's extractor sees: the data set's, or their augmented
// and normalised copies (only the rows that training reads).
class FrameSource {
 public:
  FrameSource(const Dataset& data, const FrameNormalizer& fn, const PhotometricAugmentation& augmentation,
              uint64_t seed, std::vector<size_t> rows, int threads, AugmentedFrameCache* cache)
      : data_(data), pixels_(data.pixels_per_image()) {
    if (!fn.enabled() && !augmentation.enabled) return;
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    rows_ = std::move(rows);
    const long blocks = long((rows_.size() + 63) / 64);
    if (cache && augmentation.enabled) {  // augmented and measured once per run, normalised by this bank's fit
      const std::vector<const AugmentedFrameCache::Frame*> got =
          cache->Get(data, augmentation, seed, fn.options(), rows_, threads);
      normalized_.resize(rows_.size() * pixels_);
      ParallelFor(blocks, threads, [&](long b) {
        const size_t r0 = size_t(b) * 64, n = std::min<size_t>(64, rows_.size() - r0);
        for (size_t r = r0; r < r0 + n; ++r) {
          uint8_t* to = normalized_.data() + r * pixels_;
          if (fn.enabled())
            fn.Normalize(got[r]->pixels.data(), data.width, data.height, got[r]->measure, to);
          else
            std::copy_n(got[r]->pixels.data(), pixels_, to);
        }
      });
      return;
    }
    const std::vector<uint8_t> raw = GatherImages(data, rows_);
    normalized_.resize(raw.size());
    ParallelFor(blocks, threads, [&](long b) {
      const size_t r0 = size_t(b) * 64, n = std::min<size_t>(64, rows_.size() - r0);
      std::vector<uint8_t> augmented(augmentation.enabled ? pixels_ : 0);
      for (size_t r = r0; r < r0 + n; ++r) {
        const uint8_t* frame = raw.data() + r * pixels_;
        uint8_t* to = normalized_.data() + r * pixels_;
        if (!fn.enabled()) {  // augmented only (the early return above rules out neither)
          AugmentFrame(augmentation, seed, rows_[r], frame, to, data.width, data.height);
          continue;
        }
        if (augmentation.enabled) {
          AugmentFrame(augmentation, seed, rows_[r], frame, augmented.data(), data.width, data.height);
          frame = augmented.data();
        }
        fn.Normalize(frame, data.width, data.height, to, fmt::format("frame {} of the data set", rows_[r]));
      }
    });
  }
  const uint8_t* image(size_t row) const {
    if (rows_.empty()) return data_.image(row);
    const auto it = std::lower_bound(rows_.begin(), rows_.end(), row);
    GT_CHECK(it != rows_.end() && *it == row);
    return normalized_.data() + size_t(it - rows_.begin()) * pixels_;
  }

 private:
  const Dataset& data_;
  size_t pixels_;
  std::vector<size_t> rows_;
  std::vector<uint8_t> normalized_;
};

// Features through the fitted extractor's projector, so that training
// features come from exactly the code path that estimation uses.
RowMatrixF FeaturesOf(const ImageProjector& projector, const FrameSource& frames, size_t pixels,
                      const std::vector<size_t>& rows) {
  std::vector<uint8_t> images(rows.size() * pixels);
  for (size_t r = 0; r < rows.size(); ++r) std::copy_n(frames.image(rows[r]), pixels, images.data() + r * pixels);
  RowMatrixF f(rows.size(), projector.dims());
  std::vector<float> scratch;
  constexpr size_t kChunk = 64;
  for (size_t r = 0; r < rows.size(); r += kChunk) {
    const int n = int(std::min(kChunk, rows.size() - r));
    projector.Project(images.data() + r * pixels, n, f.data() + r * f.cols(), scratch);
  }
  return f;
}

}  // namespace

PreparedFeatures PrepareFeatures(const Dataset& data, const std::string& source, const BankSpec& spec,
                                 AugmentedFrameCache* cache) {
  std::string why;
  if (!spec.IsValid(&why)) Fail("train: {}", why);
  Stopwatch clock;
  PreparedFeatures out;
  out.split = MakeSplit(ActionsPerClass(data, spec.classes, source), spec.split, spec.seed);
  const ActionSplit& split = out.split;

  struct Part {
    ModuleKey key;
    std::vector<size_t> train, val;
  };
  std::vector<Part> parts;
  std::vector<size_t> fe_rows;
  for (const auto& cls : spec.classes)
    for (double view : spec.views) {
      Part p{{cls, view, spec.elevation},
             SelectFramesNear(data, cls, view, spec.view_band_deg, spec.elevation, split.train.at(cls)),
             SelectFramesNear(data, cls, view, spec.view_band_deg, spec.elevation, split.validation.at(cls))};
      if (p.train.empty() || p.val.empty())
        Fail("data set '{}' has no frames of class {} at view azimuth {:g}{}, elevation {:g}", source, cls, view,
             spec.view_band_deg > 0 ? fmt::format(" +- {:g}", spec.view_band_deg) : std::string(), spec.elevation);
      fe_rows.insert(fe_rows.end(), p.train.begin(), p.train.end());
      parts.push_back(std::move(p));
    }

  // Normalisation: fitted on the training images of every module.
  if (spec.train.normalization.enabled) {
    const std::vector<uint8_t> images = GatherImages(data, fe_rows);
    out.normalizer = FrameNormalizer::Fit(spec.train.normalization, images.data(), fe_rows.size(), data.width,
                                          data.height, spec.train.threads);
  }
  std::vector<size_t> all_rows = fe_rows;
  for (const auto& p : parts) all_rows.insert(all_rows.end(), p.val.begin(), p.val.end());
  out.augmented = spec.train.augmentation.enabled;
  const FrameSource frames(data, out.normalizer, spec.train.augmentation, DeriveSeed(spec.seed, "augmentation"),
                           std::move(all_rows), spec.train.threads, cache);

  // FE: fitted on the training images of every module, pixels scaled to [0, 1].
  // The preset's D (spec.components 0) is at most the training images, so
  // that a small data set still trains; a D asked for is taken as it is.
  const int d = spec.components > 0 ? spec.components : std::min<int>(spec.train.default_components, int(fe_rows.size()));
  std::shared_ptr<FeatureExtractor> fe = MakeFeatureExtractor({spec.features, d, data.height, data.width});
  {
    const size_t pix = data.pixels_per_image();
    RowMatrixXf images(fe_rows.size(), pix);
    for (size_t r = 0; r < fe_rows.size(); ++r) {
      const uint8_t* src = frames.image(fe_rows[r]);
      for (size_t k = 0; k < pix; ++k) images(r, k) = src[k] * (1.0f / 255.0f);
    }
    std::mt19937_64 rng(DeriveSeed(spec.seed, "pca"));
    fe->Fit(images, rng);
  }
  out.extractor = fe;
  out.fe_images = int(fe_rows.size());
  out.fe_seconds = clock.Seconds();
  const ImageProjector projector(*out.extractor);

  for (const auto& p : parts) {
    ModuleData d;
    d.key = p.key;
    d.x_train = FeaturesOf(projector, frames, data.pixels_per_image(), p.train).cast<double>();
    d.t_train = AnglesOf(data, p.train);
    d.x_val = FeaturesOf(projector, frames, data.pixels_per_image(), p.val).cast<double>();
    d.t_val = AnglesOf(data, p.val);
    out.modules.push_back(std::move(d));
    out.train_rows.push_back(p.train);
    out.validation_rows.push_back(p.val);
  }
  return out;
}

ModuleBank TrainBank(const Dataset& data, const std::string& source, const BankSpec& spec,
                     const PreparedFeatures& prepared, BuildSummary* summary,
                     const std::function<void(long, long)>& progress) {
  Stopwatch clock;
  BankTrainOptions train = spec.train;
  train.seed = spec.seed;
  BankTrainSummary train_summary;
  std::vector<Module> modules = TrainModules(prepared.modules, train, &train_summary, progress);

  nlohmann::json dataset_options;
  try {
    dataset_options = ParseJson(data.generator_options_json);
  } catch (const nlohmann::json::exception&) {
    dataset_options = data.generator_options_json;  // keep it verbatim
  }
  nlohmann::json info = {{"classes", spec.classes},
                         {"views", spec.views},
                         {"elevation", spec.elevation},
                         {"components", prepared.extractor->output_dim()},
                         {"features", spec.features},
                         {"seed", spec.seed},
                         {"split", prepared.split.ToJson()},
                         {"train_options", train.ToJson()},
                         {"image_width", data.width},
                         {"image_height", data.height},
                         {"dataset", {{"source", source},
                                      {"seed", data.seed},
                                      {"version", data.version},
                                      {"generator_options", dataset_options}}}};
  if (prepared.normalizer.enabled() != train.normalization.enabled)
    Fail("train: the prepared features were {}normalised, the training options say otherwise",
         prepared.normalizer.enabled() ? "" : "not ");
  if (prepared.augmented != train.augmentation.enabled)
    Fail("train: the prepared features were {}augmented, the training options say otherwise",
         prepared.augmented ? "" : "not ");
  ModuleBank bank(CloneFeatureExtractor(*prepared.extractor), std::move(modules), std::move(info), prepared.normalizer);
  if (summary) {
    summary->fe_images = prepared.fe_images;
    summary->fe_seconds = prepared.fe_seconds;
    summary->train = train_summary;
    summary->seconds = clock.Seconds();
  }
  return bank;
}

ModuleBank BuildBank(const Dataset& data, const std::string& source, const BankSpec& spec, BuildSummary* summary,
                     const std::function<void(long, long)>& progress) {
  Stopwatch clock;
  const PreparedFeatures prepared = PrepareFeatures(data, source, spec);
  ModuleBank bank = TrainBank(data, source, spec, prepared, summary, progress);
  if (summary) summary->seconds = clock.Seconds();
  return bank;
}

ActionSplit BankSplit(const ModuleBank& bank, const std::string& source) {
  if (!bank.info().contains("split")) Fail("model '{}' records no action split (was it built by 'grasptune train'?)", source);
  return ActionSplit::FromJson(bank.info()["split"], source);
}

Evaluation EvaluateBank(const ModuleBank& bank, const Dataset& data, const std::string& source,
                        const std::vector<std::string>& classes, const std::vector<double>& views,
                        const EstimateOptions& options) {
  Stopwatch clock;
  if (int(data.pixels_per_image()) != bank.pixels())
    Fail("data set '{}' has {}x{} images ({} pixels), the model was trained on {} pixels", source, data.width,
         data.height, data.pixels_per_image(), bank.pixels());
  const ActionSplit split = BankSplit(bank, source);
  const double elevation = bank.modules().front().key.elevation_deg;
  Evaluation ev;
  for (const auto& cls : classes) {
    auto it = split.test.find(cls);
    if (it == split.test.end()) Fail("the model has no test actions for class '{}'", cls);
    for (double v : views) {
      std::vector<size_t> rows = SelectFrames(data, cls, v, elevation, it->second);
      ev.rows.insert(ev.rows.end(), rows.begin(), rows.end());
    }
  }
  if (ev.rows.empty()) Fail("data set '{}' has no test frames for the model's classes and views", source);
  std::sort(ev.rows.begin(), ev.rows.end());
  std::vector<uint8_t> images = GatherImages(data, ev.rows);
  Estimates e = bank.Estimate(images.data(), ev.rows.size(), options);
  for (size_t r = 0; r < ev.rows.size(); ++r) {
    const size_t i = ev.rows[r];
    const Module& sel = bank.modules()[e.selected[r]];
    Prediction p;
    p.action = data.action[i];
    p.frame = data.frame[i];
    p.true_class = data.class_names[data.grasp_class[i]];
    p.true_view = data.view_azimuth_deg[i];
    p.selected_class = sel.key.grasp_class;
    p.selected_view = sel.key.azimuth_deg;
    p.truth = data.angles(i);
    p.estimate = e.angles.row(r).transpose().cast<double>();
    ev.predictions.push_back(std::move(p));
  }
  ev.groups = ComputeMetrics(ev.predictions, [&](const std::string& c, double v) {
    return bank.FindModule(ModuleKey{c, v, elevation}) >= 0;
  });
  ev.confusion = SelectionConfusion(ev.predictions);
  ev.seconds = clock.Seconds();
  return ev;
}

}  // namespace grasptune
