#include "bank/sequence_decoding.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "util/error.h"

namespace grasptune {

bool SequenceOptions::IsValid(std::string* error) const {
  std::string e;
  if (!(error_scale > 0 && std::isfinite(error_scale)))
    e = fmt::format("sequence error scale must be positive and finite, got {}", error_scale);
  else if (!(view_step_cost >= 0))
    e = fmt::format("sequence view step cost must be >= 0 (or infinite), got {}", view_step_cost);
  if (error) *error = e;
  return e.empty();
}

SequenceDecoding DecodeSequence(const std::vector<ModuleKey>& keys, const Eigen::Ref<const Eigen::MatrixXd>& errors,
                                const SequenceOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) Fail("decode sequence: {}", why);
  const long T = errors.rows();
  if (T == 0) Fail("decode sequence: no frames");
  if (errors.cols() != long(keys.size()) || keys.empty())
    Fail("decode sequence: {} errors per frame for {} modules", errors.cols(), keys.size());
  if (!errors.allFinite()) Fail("decode sequence: a reconstruction error is not finite");

  // The classes in order of first appearance, each with its modules by azimuth.
  std::vector<std::string> classes;
  for (const auto& k : keys)
    if (std::find(classes.begin(), classes.end(), k.grasp_class) == classes.end()) classes.push_back(k.grasp_class);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  SequenceDecoding best;
  best.cost = kInf;
  for (const auto& cls : classes) {
    std::vector<int> m;
    for (int j = 0; j < int(keys.size()); ++j)
      if (keys[size_t(j)].grasp_class == cls) m.push_back(j);
    std::stable_sort(m.begin(), m.end(), [&](int a, int b) {
      return keys[size_t(a)].azimuth_deg < keys[size_t(b)].azimuth_deg;
    });
    const int S = int(m.size());
    std::vector<double> cost(static_cast<size_t>(S)), next(static_cast<size_t>(S));
    std::vector<std::vector<int>> back(size_t(T), std::vector<int>(size_t(S), 0));
    for (int s = 0; s < S; ++s) cost[size_t(s)] = errors(0, m[size_t(s)]) / options.error_scale;
    for (long t = 1; t < T; ++t) {
      for (int s = 0; s < S; ++s) {
        // From the same view (free) or a neighbour (one step); the same
        // view wins a tie, then the lower neighbour.
        double c = cost[size_t(s)];
        int from = s;
        for (int n : {s - 1, s + 1}) {
          if (n < 0 || n >= S || std::isinf(options.view_step_cost)) continue;
          const double via = cost[size_t(n)] + options.view_step_cost;
          if (via < c) c = via, from = n;
        }
        next[size_t(s)] = c + errors(t, m[size_t(s)]) / options.error_scale;
        back[size_t(t)][size_t(s)] = from;
      }
      std::swap(cost, next);
    }
    const int end = int(std::min_element(cost.begin(), cost.end()) - cost.begin());
    if (!(cost[size_t(end)] < best.cost)) continue;
    best.cost = cost[size_t(end)];
    best.grasp_class = cls;
    best.modules.assign(size_t(T), 0);
    int s = end;
    for (long t = T - 1; t >= 0; --t) {
      best.modules[size_t(t)] = m[size_t(s)];
      s = back[size_t(t)][size_t(s)];
    }
  }
  return best;
}

double MedianSmallestError(const Eigen::Ref<const Eigen::MatrixXd>& errors) {
  if (errors.rows() == 0 || errors.cols() == 0) Fail("median smallest error: no frames or no modules");
  std::vector<double> smallest(static_cast<size_t>(errors.rows()));
  for (long i = 0; i < errors.rows(); ++i) smallest[size_t(i)] = errors.row(i).minCoeff();
  std::nth_element(smallest.begin(), smallest.begin() + smallest.size() / 2, smallest.end());
  return std::max(smallest[smallest.size() / 2], 1e-12);
}

SequenceDecoding DecodeEstimatesAsSequence(const ModuleBank& bank, SequenceOptions options, Estimates* e) {
  GT_CHECK(e);
  const long n = e->errors.rows();
  if (n == 0) Fail("decode sequence: no frames");
  const Eigen::MatrixXd err = e->errors.cast<double>();
  if (!(options.error_scale > 0)) options.error_scale = MedianSmallestError(err);
  std::vector<ModuleKey> keys;
  for (const auto& m : bank.modules()) keys.push_back(m.key);
  SequenceDecoding d = DecodeSequence(keys, err, options);
  const Eigen::MatrixXd x = e->features.cast<double>();
  for (int j = 0; j < bank.num_modules(); ++j) {
    std::vector<long> rows;
    for (long i = 0; i < n; ++i)
      if (d.modules[size_t(i)] == j && e->selected[size_t(i)] != j) rows.push_back(i);
    if (rows.empty()) continue;
    Eigen::MatrixXd xj(long(rows.size()), x.cols());
    for (size_t r = 0; r < rows.size(); ++r) xj.row(long(r)) = x.row(rows[r]);
    const Eigen::MatrixXd pose = ModuleCandidates(bank.modules()[size_t(j)], xj);
    for (size_t r = 0; r < rows.size(); ++r) {
      e->angles.row(rows[r]) = pose.row(long(r)).cast<float>();
      e->selected[size_t(rows[r])] = j;
    }
  }
  return d;
}

}  // namespace grasptune
