#include "experiments/baseline.h"

#include <functional>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "pose/angles.h"
#include "util/error.h"

namespace grasptune {
namespace {

// The registration: name -> factory, in table order.
const std::vector<std::pair<std::string, std::function<std::unique_ptr<Baseline>()>>>& Registry() {
  static const std::vector<std::pair<std::string, std::function<std::unique_ptr<Baseline>()>>> table = {
      {"soft", MakeSoftBaseline},         {"sequence", MakeSequenceBaseline},
      {"fallback", MakeFallbackBaseline}, {"blend", MakeBlendBaseline},
      {"peak", MakePeakBaseline},
      {"oracle", MakeOracleBaseline},     {"global-mdn", MakeGlobalMdnBaseline},
      {"ridge", MakeRidgeBaseline},       {"knn", MakeKnnBaseline},       {"mean-pose", MakeMeanPoseBaseline},
  };
  return table;
}

}  // namespace

const std::vector<std::string>& BaselineNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, make] : Registry()) n.push_back(name);
    return n;
  }();
  return names;
}

std::unique_ptr<Baseline> MakeBaseline(const std::string& name) {
  for (const auto& [n, make] : Registry())
    if (n == name) return make();
  Fail("unknown method '{}' (known: action-tuned, {})", name, fmt::join(BaselineNames(), ", "));
}

double MeanSquaredError(const Eigen::MatrixXd& estimate, const Eigen::MatrixXd& truth) {
  if (estimate.rows() != truth.rows() || estimate.cols() != truth.cols() || truth.rows() == 0)
    Fail("mean squared error: {}x{} estimates for {}x{} targets", estimate.rows(), estimate.cols(), truth.rows(),
         truth.cols());
  return (estimate - truth).rowwise().squaredNorm().mean();
}

BankCandidates ComputeCandidates(const ModuleBank& bank, const Eigen::MatrixXd& x, MdnReadout readout) {
  BankCandidates c;
  c.errors.resize(x.rows(), bank.num_modules());
  for (int j = 0; j < bank.num_modules(); ++j) {
    const Module& m = bank.modules()[j];
    Eigen::MatrixXd pose = ModuleCandidates(m, x, readout);
    c.errors.col(j) = (m.forward.Predict(pose) - x).rowwise().squaredNorm();
    c.candidates.push_back(std::move(pose));
  }
  return c;
}

std::shared_ptr<const BankCandidates> CandidateMemo::Get(const ModuleBank& bank, const Eigen::MatrixXd& x,
                                                         MdnReadout readout) {
  for (const Entry& e : entries_)
    if (e.bank == &bank && e.readout == readout && e.x.rows() == x.rows() && e.x.cols() == x.cols() && e.x == x)
      return e.candidates;
  constexpr size_t kKept = 4;  // validation and test frames, both read-outs
  if (entries_.size() >= kKept) entries_.erase(entries_.begin());
  entries_.push_back({&bank, readout, x, std::make_shared<const BankCandidates>(ComputeCandidates(bank, x, readout))});
  ++computed_;
  return entries_.back().candidates;
}

std::shared_ptr<const BankCandidates> SharedCandidates(CandidateMemo* memo, const ModuleBank& bank,
                                                       const Eigen::MatrixXd& x, MdnReadout readout) {
  if (memo) return memo->Get(bank, x, readout);
  return std::make_shared<const BankCandidates>(ComputeCandidates(bank, x, readout));
}

int SmallestErrorModule(const BankCandidates& c, long i) {
  int best = 0;
  for (int j = 1; j < int(c.errors.cols()); ++j)
    if (c.errors(i, j) < c.errors(i, best)) best = j;
  return best;
}

}  // namespace grasptune
