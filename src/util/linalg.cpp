#include "util/linalg.h"

#include <Eigen/QR>

namespace grasptune {

Eigen::MatrixXd OrthonormalColumns(const Eigen::MatrixXd& a) {
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  return qr.householderQ() * Eigen::MatrixXd::Identity(a.rows(), a.cols());
}

}  // namespace grasptune
