#include "bank/module.h"

#include <cmath>

#include <fmt/format.h>

namespace grasptune {

std::string ModuleKey::Label() const {
  std::string s = fmt::format("{}@{:g}", grasp_class, azimuth_deg);
  if (elevation_deg != 0) s += fmt::format("/{:g}", elevation_deg);
  return s;
}

const char* MdnReadoutName(MdnReadout r) { return r == MdnReadout::kHighestPeak ? "peak" : "prior"; }

Eigen::MatrixXd ModuleCandidates(const Module& m, const Eigen::MatrixXd& x, MdnReadout readout) {
  Eigen::MatrixXd t =
      readout == MdnReadout::kHighestPeak ? m.inverse.PredictHighestPeak(x) : m.inverse.PredictMostProbable(x);
  if (!m.skip.empty()) t += m.skip.Apply(x);
  ClampToPoseRange(m, &t);
  return t;
}

void ClampToPoseRange(const Module& m, Eigen::MatrixXd* poses) {
  if (m.pose_min.size() != poses->cols()) return;
  for (Eigen::Index i = 0; i < poses->rows(); ++i)
    poses->row(i) = poses->row(i).cwiseMax(m.pose_min).cwiseMin(m.pose_max);
}

bool ModuleKey::operator==(const ModuleKey& o) const {
  return grasp_class == o.grasp_class && std::abs(azimuth_deg - o.azimuth_deg) < 1e-6 &&
         std::abs(elevation_deg - o.elevation_deg) < 1e-6;
}

}  // namespace grasptune
