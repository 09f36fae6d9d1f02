#pragma once
// A linear map t = (x - x_mean) W + t_mean fitted by ridge regression, with
// lambda chosen on validation data. Used as the ridge baseline and as the
// linear skip path of a module's inverse model (bank/module.h).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "util/archive.h"

namespace grasptune {

struct LinearMap {
  Eigen::RowVectorXd x_mean, t_mean;  // 1 x D, 1 x T
  Eigen::MatrixXd w;                  // D x T
  double lambda = 0;                  // the ridge penalty chosen
  double factor = 0;                  // lambda / (trace(X'X) / D)
  double validation_mse = 0;          // mean squared error per frame on the validation data
  bool empty() const { return w.size() == 0; }
  int inputs() const { return int(w.rows()); }
  int outputs() const { return int(w.cols()); }
  // x: N x D raw -> N x T. Throws Error on a column mismatch.
  Eigen::MatrixXd Apply(const Eigen::MatrixXd& x) const;
  // Keys `prefix.*`; an empty map is stored as empty matrices.
  void Save(ArchiveWriter& out, const std::string& prefix) const;
  void Load(ArchiveReader& in, const std::string& prefix);
};

// The penalty factors c tried by FitRidge: {0, 1e-6, 1e-5, ..., 1e-1, 3e-1, 1, 3, 10}.
const std::vector<double>& DefaultRidgeFactors();

// Ridge regression on the centred training data: W = (X'X + lambda I)^-1 X'T
// with lambda = c * trace(X'X) / D, c from `factors` (ascending; infinity
// allowed: W = 0, the training mean); the lowest mean squared error on
// (x_val, t_val) wins, the smallest lambda on ties. Without validation rows
// the smallest lambda with a finite solution is kept. Throws Error on empty
// or mismatched data.
LinearMap FitRidge(const Eigen::MatrixXd& x, const Eigen::MatrixXd& t, const Eigen::MatrixXd& x_val,
                   const Eigen::MatrixXd& t_val, const std::vector<double>& factors = DefaultRidgeFactors());

// Ridge regression shrunk towards `prior` instead of towards zero: the map
// prior(x) + C(x), C fitted by FitRidge on the residuals t - prior(x) (the
// penalty on C's weights, so c = infinity keeps the prior's weights with only
// the mean shifted). One LinearMap; its lambda and factor are C's.
LinearMap FitRidgeTowards(const LinearMap& prior, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                          const Eigen::MatrixXd& x_val, const Eigen::MatrixXd& t_val,
                          const std::vector<double>& factors);

}  // namespace grasptune
