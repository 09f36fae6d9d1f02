#include "dataset/stats.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "util/error.h"
#include "util/json_text.h"

namespace grasptune {

namespace {

struct ActionTrace {
  int cls = 0;
  std::vector<size_t> by_frame;  // record index of each frame, one view only
};

SynergyStats Summarise(const std::string& name, const std::vector<const ActionTrace*>& traces,
                       const Dataset& d,
                       const std::function<double(const JointAngles&)>& aperture) {
  SynergyStats s;
  s.name = name;
  s.actions = int(traces.size());
  if (traces.empty()) return s;
  Eigen::MatrixXd finals(traces.size(), kNumAngles);
  double sum = 0, lo = 1e300, hi = -1e300, peak_sum = 0;
  for (size_t t = 0; t < traces.size(); ++t) {
    const auto& frames = traces[t]->by_frame;
    finals.row(t) = d.angles(frames.back()).transpose();
    double best = -1e300;
    size_t best_f = 0;
    for (size_t f = 0; f < frames.size(); ++f) {
      const double a = aperture(d.angles(frames[f]));
      if (a > best) best = a, best_f = f;
    }
    const double frac = frames.size() > 1 ? double(best_f) / double(frames.size() - 1) : 0;
    sum += frac;
    lo = std::min(lo, frac);
    hi = std::max(hi, frac);
    peak_sum += best;
  }
  s.pc1_share = LeadingVarianceShare(finals, 1);
  s.pc12_share = LeadingVarianceShare(finals, 2);
  s.peak_mean = sum / double(traces.size());
  s.peak_min = lo;
  s.peak_max = hi;
  s.peak_aperture_mm_mean = peak_sum / double(traces.size());
  return s;
}

// Ascending eigenvalues of a small symmetric matrix by cyclic Jacobi
// rotations. Plain loops rather than Eigen's solver and reductions, whose
// AVX-512 instantiations make GCC 12 emit false -Wmaybe-uninitialized warnings.
std::vector<double> SymmetricEigenvalues(Eigen::MatrixXd a) {
  const int n = int(a.rows());
  for (int sweep = 0; sweep < 100; ++sweep) {
    double off = 0, diag = 0;
    for (int p = 0; p < n; ++p) {
      diag += a(p, p) * a(p, p);
      for (int q = p + 1; q < n; ++q) off += a(p, q) * a(p, q);
    }
    if (off <= 1e-30 * diag) break;
    for (int p = 0; p < n; ++p)
      for (int q = p + 1; q < n; ++q) {
        if (a(p, q) == 0) continue;
        const double theta = (a(q, q) - a(p, p)) / (2 * a(p, q));
        const double t = (theta >= 0 ? 1 : -1) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < n; ++k) {  // columns p, q
          const double akp = a(k, p), akq = a(k, q);
          a(k, p) = c * akp - s * akq;
          a(k, q) = s * akp + c * akq;
        }
        for (int k = 0; k < n; ++k) {  // rows p, q
          const double apk = a(p, k), aqk = a(q, k);
          a(p, k) = c * apk - s * aqk;
          a(q, k) = s * apk + c * aqk;
        }
      }
  }
  std::vector<double> values(n);
  for (int i = 0; i < n; ++i) values[i] = a(i, i);
  std::sort(values.begin(), values.end());
  return values;
}

nlohmann::json ToJsonObject(const SynergyStats& s) {
  return {{"name", s.name},
          {"actions", s.actions},
          {"pc1_share", s.pc1_share},
          {"pc12_share", s.pc12_share},
          {"peak_aperture_time_mean", s.peak_mean},
          {"peak_aperture_time_min", s.peak_min},
          {"peak_aperture_time_max", s.peak_max},
          {"peak_aperture_mm_mean", s.peak_aperture_mm_mean}};
}

}  // namespace

double LeadingVarianceShare(const Eigen::MatrixXd& samples, int k) {
  const int n = int(samples.rows()), d = int(samples.cols());
  if (n < 2) return 1;
  std::vector<double> mean(d, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < d; ++j) mean[j] += samples(i, j) / n;
  Eigen::MatrixXd cov(d, d);
  for (int a = 0; a < d; ++a)
    for (int b = 0; b <= a; ++b) {
      double sum = 0;
      for (int i = 0; i < n; ++i) sum += (samples(i, a) - mean[a]) * (samples(i, b) - mean[b]);
      cov(a, b) = cov(b, a) = sum / (n - 1);
    }
  const std::vector<double> values = SymmetricEigenvalues(cov);
  double total = 0, lead = 0;
  for (double v : values) total += std::max(0.0, v);
  if (total <= 0) return 1;
  for (int i = 0; i < k && i < d; ++i) lead += std::max(0.0, values[d - 1 - i]);
  return lead / total;
}

DatasetStats ComputeDatasetStats(const Dataset& d,
                                 const std::function<double(const JointAngles&)>& aperture) {
  if (d.size() == 0) Fail("stats: the data set has no frames");
  // Each action's frames from the first view it appears in.
  std::map<std::pair<int, int>, std::pair<float, float>> view_of;
  std::map<std::pair<int, int>, std::map<int, size_t>> frames_of;
  for (size_t i = 0; i < d.size(); ++i) {
    const std::pair<int, int> key{d.grasp_class[i], d.action[i]};
    const std::pair<float, float> view{d.view_azimuth_deg[i], d.view_elevation_deg[i]};
    auto [it, fresh] = view_of.emplace(key, view);
    if (it->second == view) frames_of[key].emplace(d.frame[i], i);
  }
  std::vector<ActionTrace> traces;
  for (const auto& [key, frames] : frames_of) {
    ActionTrace t;
    t.cls = key.first;
    for (const auto& [f, index] : frames) t.by_frame.push_back(index);
    traces.push_back(std::move(t));
  }
  DatasetStats out;
  std::vector<const ActionTrace*> all;
  for (size_t c = 0; c < d.class_names.size(); ++c) {
    std::vector<const ActionTrace*> mine;
    for (const auto& t : traces)
      if (t.cls == int(c)) mine.push_back(&t);
    if (mine.empty()) continue;
    out.classes.push_back(Summarise(d.class_names[c], mine, d, aperture));
    all.insert(all.end(), mine.begin(), mine.end());
  }
  out.overall = Summarise("all", all, d, aperture);
  return out;
}

std::string DatasetStats::Table() const {
  std::string t = fmt::format("{:<8} {:>7} {:>7} {:>9}   {:>23} {:>12}\n", "class", "actions",
                              "PC1", "PC1+PC2", "peak aperture time", "peak (mm)");
  t += fmt::format("{:<8} {:>7} {:>7} {:>9}   {:>23} {:>12}\n", "", "", "", "(>0.80)",
                   "mean [min, max]", "mean");
  auto line = [&](const SynergyStats& s) {
    t += fmt::format("{:<8} {:>7} {:>7.3f} {:>9.3f}   {:>9.3f} [{:.3f}, {:.3f}] {:>12.1f}\n",
                     s.name, s.actions, s.pc1_share, s.pc12_share, s.peak_mean, s.peak_min,
                     s.peak_max, s.peak_aperture_mm_mean);
  };
  for (const auto& c : classes) line(c);
  line(overall);
  return t;
}

std::string DatasetStats::ToJson() const {
  nlohmann::json j;
  j["classes"] = nlohmann::json::array();
  for (const auto& c : classes) j["classes"].push_back(ToJsonObject(c));
  j["overall"] = ToJsonObject(overall);
  return DumpJson(j, 2) + "\n";
}

}  // namespace grasptune
