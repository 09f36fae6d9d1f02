#include "experiments/metrics.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "util/error.h"

namespace grasptune {

bool SameView(double a, double b) { return std::abs(a - b) < 1e-6; }

std::string ViewLabel(const std::string& grasp_class, double view) {
  return fmt::format("{}@{:g}", grasp_class, view);
}

GroupMetrics ComputeGroupMetrics(const std::vector<Prediction>& set, bool esel_applies) {
  if (set.empty()) Fail("metrics: empty set of test frames");
  GroupMetrics m;
  m.grasp_class = set.front().true_class;
  m.view = set.front().true_view;
  m.frames = static_cast<int>(set.size());
  const double n = double(set.size());
  JointAngles mean = JointAngles::Zero();
  for (const auto& p : set) mean += p.truth;
  mean /= n;
  double sq_err = 0, sq_spread = 0, sum_norm = 0, sum_norm2 = 0, sum_abs = 0;
  int wrong = 0;
  JointAngles joint_sq = JointAngles::Zero();
  for (const auto& p : set) {
    JointAngles d = p.truth - p.estimate;
    double e2 = d.squaredNorm();
    sq_err += e2;
    sq_spread += (p.truth - mean).squaredNorm();
    double e = std::sqrt(e2);
    sum_norm += e;
    sum_norm2 += e * e;
    joint_sq += d.cwiseAbs2();
    sum_abs += d.cwiseAbs().sum();
    if (p.selected_class != p.true_class || !SameView(p.selected_view, p.true_view)) ++wrong;
  }
  // A set whose poses are all identical has no spread; RMS is then undefined
  // and reported as infinite unless the estimate is exact.
  m.rms = sq_spread > 0 ? sq_err / sq_spread : (sq_err > 0 ? INFINITY : 0);
  m.enorm_mean = sum_norm / n;
  m.enorm_std = std::sqrt(std::max(0.0, sum_norm2 / n - m.enorm_mean * m.enorm_mean));
  m.mae_deg = sum_abs / (n * kNumAngles);
  // Scalar loop: GCC 12 warns falsely inside Eigen's vectorised cwiseSqrt here.
  for (int j = 0; j < kNumAngles; ++j) m.joint_rmse[j] = std::sqrt(joint_sq[j] / n);
  if (esel_applies) m.esel_pct = 100.0 * wrong / n;
  const bool selects = std::none_of(set.begin(), set.end(), [](const Prediction& p) { return p.selected_class.empty(); });
  if (selects) {
    // Per action: votes per selected class.
    std::map<int, std::map<std::string, int>> votes;
    for (const auto& p : set) ++votes[p.action][p.selected_class];
    int right = 0;
    for (const auto& [action, v] : votes) {
      const std::string& truth = set.front().true_class;
      const int own = v.count(truth) ? v.at(truth) : 0;
      bool majority = own > 0;
      for (const auto& [cls, count] : v)
        if (cls != truth && count >= own) majority = false;
      right += majority;
    }
    m.action_class_pct = 100.0 * right / double(votes.size());
  }
  return m;
}

std::vector<GroupMetrics> ComputeMetricsPerClass(const std::vector<Prediction>& predictions) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<Prediction>> by_class;
  for (const auto& p : predictions) {
    if (!by_class.count(p.true_class)) order.push_back(p.true_class);
    by_class[p.true_class].push_back(p);
  }
  std::vector<GroupMetrics> out;
  for (const auto& c : order) {
    GroupMetrics m = ComputeGroupMetrics(by_class[c], false);
    m.view = 0;
    m.all_views = true;
    out.push_back(m);
  }
  return out;
}

std::vector<std::vector<Prediction>> GroupPredictions(const std::vector<Prediction>& predictions) {
  std::vector<std::string> class_order;
  for (const auto& p : predictions)
    if (std::find(class_order.begin(), class_order.end(), p.true_class) == class_order.end())
      class_order.push_back(p.true_class);
  // Keyed by (class rank, view); views are grid values so rounding to 1e-6 is safe.
  std::map<std::pair<size_t, long long>, std::vector<Prediction>> groups;
  for (const auto& p : predictions) {
    size_t rank = std::find(class_order.begin(), class_order.end(), p.true_class) - class_order.begin();
    groups[{rank, std::llround(p.true_view * 1e6)}].push_back(p);
  }
  std::vector<std::vector<Prediction>> out;
  for (auto& [key, g] : groups) out.push_back(std::move(g));
  return out;
}

ConfusionMatrix SelectionConfusion(const std::vector<Prediction>& predictions) {
  ConfusionMatrix c;
  auto index = [](std::vector<std::string>& labels, const std::string& l) {
    auto it = std::find(labels.begin(), labels.end(), l);
    if (it != labels.end()) return size_t(it - labels.begin());
    labels.push_back(l);
    return labels.size() - 1;
  };
  for (const auto& g : GroupPredictions(predictions)) index(c.true_labels, ViewLabel(g[0].true_class, g[0].true_view));
  std::vector<std::pair<std::string, double>> sel;
  for (const auto& p : predictions) sel.emplace_back(p.selected_class, p.selected_view);
  std::sort(sel.begin(), sel.end());
  sel.erase(std::unique(sel.begin(), sel.end()), sel.end());
  for (const auto& [cls, view] : sel) index(c.selected_labels, ViewLabel(cls, view));
  c.counts.assign(c.true_labels.size(), std::vector<int>(c.selected_labels.size(), 0));
  for (const auto& p : predictions) {
    size_t r = index(c.true_labels, ViewLabel(p.true_class, p.true_view));
    size_t col = index(c.selected_labels, ViewLabel(p.selected_class, p.selected_view));
    ++c.counts[r][col];
  }
  return c;
}

}  // namespace grasptune
