#pragma once
// Principal component analysis of images: centred, D components. Uses the
// N x N Gram matrix when N <= P, else the P x P covariance, so the matrix is
// min(N, P) square (float products, double eigen-decomposition); for more than
// 1,000 rows of that matrix the top D eigenpairs come from randomized block
// subspace iteration refined to a residual of 1e-9 (features/top_eigen.h).
//
// Memory of Fit: one m x m double matrix, m = min(N, P) (8 m^2 bytes; 1.4 GB
// at 135 x 98 pixels with more frames than pixels), plus about 2 MB per
// thread: no centred copy of the images is made. Each 256 x 256 tile of the
// matrix is one work item that centres its own panels of the images, 512
// pixels (or images) at a time, and adds their float product in double.
//
// Threads: Fit shares its work among omp_get_max_threads() threads in fixed
// blocks (tiles, column blocks, row blocks), each computed by one thread
// with single-threaded Eigen and combined in a fixed order, so the mean,
// basis and ratios are the same bytes whatever the thread count.
//
// Fit throws Error on empty or non-finite images, on D > min(N, P), and when
// the subspace iteration does not reach its tolerance within
// TopEigenOptions::max_iterations (an approximate basis is not returned
// silently).
#include "features/feature_extractor.h"
#include "features/top_eigen.h"

namespace grasptune {

class Pca : public FeatureExtractor {
 public:
  explicit Pca(int components = 30) : components_(components) {}
  // Which matrix Fit decomposes; kAuto picks the smaller. The others exist so
  // tests can check that both forms give the same basis.
  enum class Form { kAuto, kGram, kCovariance };
  void set_form(Form form) { form_ = form; }
  void set_eigen_options(const TopEigenOptions& options) { eigen_options_ = options; }
  std::string name() const override { return "pca"; }
  int input_dim() const override { return static_cast<int>(mean_.size()); }
  int output_dim() const override { return components_; }
  void Fit(const Eigen::Ref<const RowMatrixXf>& images, std::mt19937_64& rng) override;
  using FeatureExtractor::Transform;  // keep the allocating overload visible
  void Transform(const Eigen::Ref<const RowMatrixXf>& images,
                 Eigen::Ref<RowMatrixXf> features) const override;
  RowMatrixXf Reconstruct(const Eigen::Ref<const RowMatrixXf>& features) const;  // N x P
  void Save(ArchiveWriter& out) const override;
  static std::unique_ptr<Pca> Load(ArchiveReader& in);

  const Eigen::VectorXf& mean() const { return mean_; }           // P
  const RowMatrixXf& basis() const { return basis_; }             // D x P, orthonormal rows
  const Eigen::VectorXd& explained_variance_ratio() const { return evr_; }  // D
  // Whether the last Fit took its Gram matrix from exact integer products
  // (8-bit images, features/integer_gram.h) rather than from floats.
  bool used_integer_gram() const { return integer_gram_; }

 private:
  int components_;
  Form form_ = Form::kAuto;
  bool integer_gram_ = false;
  TopEigenOptions eigen_options_;
  Eigen::VectorXf mean_;
  RowMatrixXf basis_;
  Eigen::VectorXd evr_;
  Eigen::VectorXf projected_mean_;  // basis * mean, so Transform is one GEMM
};

}  // namespace grasptune
