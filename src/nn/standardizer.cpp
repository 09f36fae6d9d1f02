#include "nn/standardizer.h"

#include <cmath>

#include "util/error.h"

namespace grasptune {

void Standardizer::Fit(const Eigen::MatrixXd& x) {
  if (x.rows() == 0 || x.cols() == 0) Fail("cannot standardise an empty data matrix ({}x{})", x.rows(), x.cols());
  if (!x.allFinite()) Fail("cannot standardise data with non-finite values");
  mean = x.colwise().mean();
  const double denom = x.rows() > 1 ? double(x.rows() - 1) : 1.0;
  Eigen::RowVectorXd var = (x.rowwise() - mean).array().square().colwise().sum() / denom;
  scale = var.array().sqrt();
  // A constant column carries no information; scale 1 keeps it at zero instead
  // of dividing by (almost) nothing.
  for (int c = 0; c < scale.size(); ++c)
    if (!(scale[c] > 1e-12 * std::max(1.0, std::abs(mean[c])))) scale[c] = 1.0;
}

void Standardizer::FitSharedScale(const Eigen::MatrixXd& x) {
  Fit(x);
  const double denom = x.rows() > 1 ? double(x.rows() - 1) : 1.0;
  const double var = (x.rowwise() - mean).array().square().sum() / (denom * double(x.cols()));
  const double s = std::sqrt(var);
  if (s > 1e-12 * std::max(1.0, mean.cwiseAbs().maxCoeff())) scale.setConstant(s);
}

Eigen::MatrixXd Standardizer::Apply(const Eigen::MatrixXd& x) const {
  if (x.cols() != mean.size())
    Fail("standardizer expects {} columns, the data has {}", mean.size(), x.cols());
  return (x.rowwise() - mean).array().rowwise() / scale.array();
}

Eigen::MatrixXd Standardizer::Invert(const Eigen::MatrixXd& z) const {
  if (z.cols() != mean.size())
    Fail("standardizer expects {} columns, the data has {}", mean.size(), z.cols());
  return (z.array().rowwise() * scale.array()).matrix().rowwise() + mean;
}

void Standardizer::Save(ArchiveWriter& out, const std::string& prefix) const {
  out.MatrixD(prefix + ".mean", mean);
  out.MatrixD(prefix + ".scale", scale);
}

void Standardizer::Load(ArchiveReader& in, const std::string& prefix) {
  Eigen::MatrixXd m = in.MatrixD(prefix + ".mean"), s = in.MatrixD(prefix + ".scale");
  if (m.rows() != 1 || s.rows() != 1 || m.cols() != s.cols())
    Fail("model file '{}': standardizer '{}' has inconsistent shapes", in.source(), prefix);
  if (!m.allFinite() || !(s.array() > 0).all())
    Fail("model file '{}': standardizer '{}' has invalid values", in.source(), prefix);
  mean = m;
  scale = s;
}

}  // namespace grasptune
