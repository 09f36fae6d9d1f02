#include "experiments/run_cache.h"

#include <fstream>
#include <iterator>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "util/archive.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/json_text.h"
#include "util/loaded_objects.h"
#include "util/version.h"

namespace grasptune {
namespace {

constexpr const char* kRunKind = "reproduce-run";
// 3: groups carry mae_deg, all_views and the per-action class accuracy,
// experiments their view sources (2: ROBUST's perturbed metrics).
constexpr int64_t kRunFormat = 3;

void StrList(ArchiveWriter& w, const std::string& key, const std::vector<std::string>& v) {
  w.U64(key + ".count", v.size());
  for (const auto& s : v) w.Str(key, s);
}
std::vector<std::string> StrList(ArchiveReader& r, const std::string& key) {
  const uint64_t n = r.U64(key + ".count");
  std::vector<std::string> v;
  for (uint64_t i = 0; i < n; ++i) v.push_back(r.Str(key));  // a false count fails at the first missing key
  return v;
}

void WriteGroups(ArchiveWriter& w, const std::string& prefix, const std::vector<GroupMetrics>& groups) {
  w.U64(prefix + "groups", groups.size());
  for (const GroupMetrics& g : groups) {
    w.Str(prefix + "group.class", g.grasp_class);
    w.F64(prefix + "group.view", g.view);
    w.I64(prefix + "group.frames", g.frames);
    w.F64(prefix + "group.rms", g.rms);
    w.F64(prefix + "group.enorm_mean", g.enorm_mean);
    w.F64(prefix + "group.enorm_std", g.enorm_std);
    w.F64(prefix + "group.mae_deg", g.mae_deg);
    w.I64(prefix + "group.all_views", g.all_views ? 1 : 0);
    w.I64(prefix + "group.has_action_class", g.action_class_pct ? 1 : 0);
    w.F64(prefix + "group.action_class_pct", g.action_class_pct.value_or(0.0));
    w.I64(prefix + "group.has_esel", g.esel_pct ? 1 : 0);
    w.F64(prefix + "group.esel_pct", g.esel_pct.value_or(0.0));
    w.VectorD(prefix + "group.joint_rmse", g.joint_rmse);
  }
}

std::vector<GroupMetrics> ReadGroups(ArchiveReader& r, const std::string& prefix, const std::string& source) {
  std::vector<GroupMetrics> out;
  const uint64_t groups = r.U64(prefix + "groups");
  for (uint64_t i = 0; i < groups; ++i) {
    GroupMetrics g;
    g.grasp_class = r.Str(prefix + "group.class");
    g.view = r.F64(prefix + "group.view");
    g.frames = int(r.I64(prefix + "group.frames"));
    g.rms = r.F64(prefix + "group.rms");
    g.enorm_mean = r.F64(prefix + "group.enorm_mean");
    g.enorm_std = r.F64(prefix + "group.enorm_std");
    g.mae_deg = r.F64(prefix + "group.mae_deg");
    g.all_views = r.I64(prefix + "group.all_views") != 0;
    const bool has_action_class = r.I64(prefix + "group.has_action_class") != 0;
    const double action_class = r.F64(prefix + "group.action_class_pct");
    if (has_action_class) g.action_class_pct = action_class;
    const bool has_esel = r.I64(prefix + "group.has_esel") != 0;
    const double esel = r.F64(prefix + "group.esel_pct");
    if (has_esel) g.esel_pct = esel;
    const Eigen::VectorXd joint = r.VectorD(prefix + "group.joint_rmse");
    if (joint.size() != kNumAngles) Fail("{}: a group's joint errors have {} entries", source, joint.size());
    g.joint_rmse = joint;
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace

std::string RunKeyJson(const RunKey& k, const ProtocolOptions& o) {
  const nlohmann::json j = {
      {"format", kRunFormat},
      {"code", k.code},
      {"dataset", k.dataset},
      {"dataset_options", k.dataset_options_json},
      {"experiment",
       {{"name", k.experiment.name},
        {"classes", k.experiment.classes},
        {"module_views", k.experiment.module_views},
        {"test_views", k.experiment.test_views},
        {"esel_applies", k.experiment.esel_applies},
        {"jittered_training", k.experiment.jittered_training},
        {"view_band_deg", k.experiment.view_band_deg},
        {"any_view", k.experiment.any_view}}},
      {"method", k.method.method},
      {"preset", k.method.preset},
      {"repeat", k.repeat},
      {"seed", o.seed},
      {"split", o.split.ToString()},
      {"quick", o.quick},
      {"features", o.features},
      {"components", o.components},
      {"robust", o.robust}};
  return DumpJson(j);
}

uint64_t RunKeyHash(const RunKey& k, const ProtocolOptions& o) {
  const std::string s = RunKeyJson(k, o);
  return Fnv1a64(s.data(), s.size());
}

std::string RunCacheFileName(const RunKey& k, const ProtocolOptions& o) {
  return fmt::format("{}-{}-{}-r{}-{:016x}.run", k.dataset, k.experiment.name, k.method.Slug(), k.repeat,
                     RunKeyHash(k, o));
}

std::vector<std::filesystem::path> GrasptuneObjects() {
  std::vector<std::filesystem::path> out;
  for (const auto& p : LoadedObjects())
    if (out.empty() || p.filename().string().find("grasptune") != std::string::npos) out.push_back(p);
  return out;
}

std::string CodeIdentityOf(const std::vector<std::filesystem::path>& objects) {
  std::string id = kVersion;
  for (const auto& p : objects) {
    std::ifstream in(p, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.empty()) {
      id += fmt::format(" {}:unreadable", p.filename().string());
      continue;
    }
    id += fmt::format(" {}:{:016x}", p.filename().string(), Fnv1a64(bytes.data(), bytes.size()));
  }
  return id;
}

const std::string& CodeIdentity() {
  static const std::string id = CodeIdentityOf(GrasptuneObjects());
  return id;
}

std::string SerializeRun(const MethodRun& run) {
  ArchiveWriter w(kRunKind);
  w.I64("format", kRunFormat);
  w.Str("method", run.method.method);
  w.Str("preset", run.method.preset);
  w.I64("repeat", run.repeat);
  w.U64("seed", run.seed);
  w.Str("split", DumpJson(run.split.ToJson()));
  w.I64("selects", run.selects ? 1 : 0);
  w.F64("seconds", run.seconds);
  StrList(w, "notes", run.notes);

  const size_t n = run.predictions.size();
  if (run.rows.size() != n) Fail("run {} repeat {}: {} rows for {} predictions", run.method.Label(), run.repeat,
                                 run.rows.size(), n);
  Eigen::MatrixXd numbers(long(n), 5), truth(long(n), kNumAngles), estimate(long(n), kNumAngles);
  std::vector<std::string> true_class, selected_class;
  for (size_t i = 0; i < n; ++i) {
    const Prediction& p = run.predictions[i];
    numbers.row(long(i)) << p.action, p.frame, p.true_view, p.selected_view, double(run.rows[i]);
    truth.row(long(i)) = p.truth.transpose();
    estimate.row(long(i)) = p.estimate.transpose();
    true_class.push_back(p.true_class);
    selected_class.push_back(p.selected_class);
  }
  w.MatrixD("predictions.numbers", numbers);
  w.MatrixD("predictions.truth", truth);
  w.MatrixD("predictions.estimate", estimate);
  StrList(w, "predictions.true_class", true_class);
  StrList(w, "predictions.selected_class", selected_class);

  WriteGroups(w, "", run.groups);
  w.U64("perturbed", run.perturbed.size());
  for (const PerturbedRun& p : run.perturbed) {
    w.Str("perturbed.name", p.perturbation);
    WriteGroups(w, "perturbed.", p.groups);
  }

  w.U64("confusion.rows", run.confusion.counts.size());
  StrList(w, "confusion.true_labels", run.confusion.true_labels);
  StrList(w, "confusion.selected_labels", run.confusion.selected_labels);
  for (const auto& row : run.confusion.counts) {
    Eigen::MatrixXd r(1, long(row.size()));
    for (size_t c = 0; c < row.size(); ++c) r(0, long(c)) = row[c];
    w.MatrixD("confusion.counts", r);
  }
  return w.Bytes();
}

MethodRun DeserializeRun(const std::string& bytes, const std::string& source) {
  ArchiveReader r(bytes, kRunKind, source);
  if (r.I64("format") != kRunFormat) Fail("{}: cached run of another format", source);
  MethodRun run;
  run.method.method = r.Str("method");
  run.method.preset = r.Str("preset");
  run.repeat = int(r.I64("repeat"));
  run.seed = r.U64("seed");
  try {
    run.split = ActionSplit::FromJson(ParseJson(r.Str("split")), source);
  } catch (const nlohmann::json::exception& e) {
    Fail("{}: malformed split ({})", source, e.what());
  }
  run.selects = r.I64("selects") != 0;
  run.seconds = r.F64("seconds");
  run.notes = StrList(r, "notes");

  const Eigen::MatrixXd numbers = r.MatrixD("predictions.numbers");
  const Eigen::MatrixXd truth = r.MatrixD("predictions.truth");
  const Eigen::MatrixXd estimate = r.MatrixD("predictions.estimate");
  const std::vector<std::string> true_class = StrList(r, "predictions.true_class");
  const std::vector<std::string> selected_class = StrList(r, "predictions.selected_class");
  const long n = numbers.rows();
  if ((n > 0 && numbers.cols() != 5) || truth.rows() != n || estimate.rows() != n ||
      (n > 0 && (truth.cols() != kNumAngles || estimate.cols() != kNumAngles)) || long(true_class.size()) != n ||
      long(selected_class.size()) != n)
    Fail("{}: the predictions' fields disagree in size", source);
  for (long i = 0; i < n; ++i) {
    Prediction p;
    p.action = int(numbers(i, 0));
    p.frame = int(numbers(i, 1));
    p.true_view = numbers(i, 2);
    p.selected_view = numbers(i, 3);
    if (!(numbers(i, 4) >= 0)) Fail("{}: negative data set row", source);
    run.rows.push_back(size_t(numbers(i, 4)));
    p.truth = truth.row(i).transpose();
    p.estimate = estimate.row(i).transpose();
    p.true_class = true_class[size_t(i)];
    p.selected_class = selected_class[size_t(i)];
    run.predictions.push_back(std::move(p));
  }

  run.groups = ReadGroups(r, "", source);
  const uint64_t perturbed = r.U64("perturbed");
  for (uint64_t i = 0; i < perturbed; ++i) {
    PerturbedRun p;
    p.perturbation = r.Str("perturbed.name");
    p.groups = ReadGroups(r, "perturbed.", source);
    run.perturbed.push_back(std::move(p));
  }

  const uint64_t rows = r.U64("confusion.rows");
  run.confusion.true_labels = StrList(r, "confusion.true_labels");
  run.confusion.selected_labels = StrList(r, "confusion.selected_labels");
  for (uint64_t i = 0; i < rows; ++i) {
    const Eigen::MatrixXd m = r.MatrixD("confusion.counts");
    std::vector<int> row;
    for (long c = 0; c < m.size(); ++c) row.push_back(int(m(c)));
    run.confusion.counts.push_back(std::move(row));
  }
  return run;
}

std::optional<MethodRun> LoadCachedRun(const std::filesystem::path& path, std::string* why) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  try {
    return DeserializeRun(ReadFile(path, "cached run"), path.string());
  } catch (const Error& e) {
    if (why) *why = e.what();
    return std::nullopt;
  }
}

void SaveCachedRun(const std::filesystem::path& path, const MethodRun& run) {
  WriteFileAtomic(path, SerializeRun(run));
}

}  // namespace grasptune
