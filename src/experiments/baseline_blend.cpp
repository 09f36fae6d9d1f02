// `blend`: the action-tuned selection, then the selected module's candidate
// blended with that of its neighbour in view (the module of the same class at
// the next view on the side whose module reconstructs the frame better),
// weighted by the inverse of each one's reconstruction error. A frame between
// two trained views takes something of both; at a trained view the own
// module's error is much the smaller and the blend stays near it. On a class
// with one module (DA-TEST) it is the action-tuned estimate.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "experiments/baseline.h"
#include "util/error.h"

namespace grasptune {
namespace {

// For every module, the modules of its class just before and after it in
// azimuth (same elevation), -1 where there is none.
struct Neighbours {
  std::vector<int> lower, upper;
};

Neighbours FindNeighbours(const ModuleBank& bank) {
  const auto& m = bank.modules();
  Neighbours n;
  n.lower.assign(m.size(), -1);
  n.upper.assign(m.size(), -1);
  for (size_t i = 0; i < m.size(); ++i)
    for (size_t j = 0; j < m.size(); ++j) {
      if (i == j || m[j].key.grasp_class != m[i].key.grasp_class) continue;
      if (std::abs(m[j].key.elevation_deg - m[i].key.elevation_deg) > 1e-6) continue;
      const double a = m[j].key.azimuth_deg, self = m[i].key.azimuth_deg;
      if (a < self && (n.lower[i] < 0 || a > m[size_t(n.lower[i])].key.azimuth_deg)) n.lower[i] = int(j);
      if (a > self && (n.upper[i] < 0 || a < m[size_t(n.upper[i])].key.azimuth_deg)) n.upper[i] = int(j);
    }
  return n;
}

class Blend : public Baseline {
 public:
  std::string name() const override { return "blend"; }
  void Fit(const BaselineFitData& d) override {
    if (!d.bank) Fail("blend: needs the trained bank");
    bank_ = d.bank;
    neighbours_ = FindNeighbours(*bank_);
  }
  BaselineOutput Predict(const BaselineTestData& test) const override {
    const auto shared = SharedCandidates(test.candidates.get(), *bank_, test.x);
    const BankCandidates& c = *shared;
    BaselineOutput out;
    out.angles.resize(test.x.rows(), c.candidates.empty() ? 0 : c.candidates.front().cols());
    out.selected.assign(size_t(test.x.rows()), 0);
    weight_sum_ = 0;
    frames_ = test.x.rows();
    for (long i = 0; i < test.x.rows(); ++i) {
      const int best = SmallestErrorModule(c, i);
      out.selected[size_t(i)] = best;
      const int lo = neighbours_.lower[size_t(best)], hi = neighbours_.upper[size_t(best)];
      int other = lo;
      if (other < 0 || (hi >= 0 && c.errors(i, hi) < c.errors(i, lo))) other = hi;
      if (other < 0) {
        out.angles.row(i) = c.candidates[size_t(best)].row(i);
        continue;
      }
      // Inverse-error weights; a zero error keeps its own module alone.
      const double eb = c.errors(i, best), eo = c.errors(i, other);
      const double w_other = eb + eo > 0 ? eb / (eb + eo) : 0.0;
      out.angles.row(i) = (1 - w_other) * c.candidates[size_t(best)].row(i) + w_other * c.candidates[size_t(other)].row(i);
      weight_sum_ += w_other;
    }
    return out;
  }
  std::string Describe() const override {
    return fmt::format("mean weight of the neighbouring view's module {:.3f} over {} test frames",
                       frames_ > 0 ? weight_sum_ / double(frames_) : 0.0, frames_);
  }

 private:
  const ModuleBank* bank_ = nullptr;
  Neighbours neighbours_;
  mutable double weight_sum_ = 0;
  mutable long frames_ = 0;
};

// `peak`: the action-tuned bank with every module's candidate read out as
// Bishop's eq. 48 (the kernel of largest prior / sigma^c) instead of the
// kernel of largest prior; selection by the forward models as always.
class Peak : public Baseline {
 public:
  std::string name() const override { return "peak"; }
  void Fit(const BaselineFitData& d) override {
    if (!d.bank) Fail("peak: needs the trained bank");
    bank_ = d.bank;
  }
  BaselineOutput Predict(const BaselineTestData& test) const override {
    const auto shared = SharedCandidates(test.candidates.get(), *bank_, test.x, MdnReadout::kHighestPeak);
    const BankCandidates& c = *shared;
    BaselineOutput out;
    out.angles.resize(test.x.rows(), c.candidates.empty() ? 0 : c.candidates.front().cols());
    out.selected.assign(size_t(test.x.rows()), 0);
    for (long i = 0; i < test.x.rows(); ++i) {
      const int best = SmallestErrorModule(c, i);
      out.selected[size_t(i)] = best;
      out.angles.row(i) = c.candidates[size_t(best)].row(i);
    }
    return out;
  }
  std::string Describe() const override { return "kernel of largest prior / sigma^16 (Bishop 1994, eq. 48)"; }

 private:
  const ModuleBank* bank_ = nullptr;
};

}  // namespace

std::unique_ptr<Baseline> MakeBlendBaseline() { return std::make_unique<Blend>(); }
std::unique_ptr<Baseline> MakePeakBaseline() { return std::make_unique<Peak>(); }

}  // namespace grasptune
