#pragma once
// Per-column mean and scale, stored with every model so that callers feed raw
// features and joint angles.
#include <Eigen/Core>

#include "util/archive.h"

namespace grasptune {

struct Standardizer {
  Eigen::RowVectorXd mean, scale;  // scale = std (floored), 1 x C
  void Fit(const Eigen::MatrixXd& x);  // x: N x C
  // Per-column means, one scale for all columns: sqrt(mean column variance).
  void FitSharedScale(const Eigen::MatrixXd& x);
  Eigen::MatrixXd Apply(const Eigen::MatrixXd& x) const;
  Eigen::MatrixXd Invert(const Eigen::MatrixXd& z) const;
  void Save(ArchiveWriter& out, const std::string& prefix) const;
  void Load(ArchiveReader& in, const std::string& prefix);
};

}  // namespace grasptune
