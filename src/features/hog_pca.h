#pragma once
// HOG descriptors (features/hog.h) reduced to D components by PCA: the
// feature extractor the paper's conclusions propose in place of PCA on pixels.
#include <memory>

#include "features/feature_extractor.h"
#include "features/hog.h"
#include "features/pca.h"

namespace grasptune {

class HogPca : public FeatureExtractor {
 public:
  HogPca(int height, int width, int components = 30, HogOptions hog = {});
  std::string name() const override { return "hog-pca"; }
  int input_dim() const override { return hog_.height() * hog_.width(); }
  int output_dim() const override { return pca_.output_dim(); }
  void Fit(const Eigen::Ref<const RowMatrixXf>& images, std::mt19937_64& rng) override;
  using FeatureExtractor::Transform;
  void Transform(const Eigen::Ref<const RowMatrixXf>& images, Eigen::Ref<RowMatrixXf> features) const override;
  void Save(ArchiveWriter& out) const override;
  static std::unique_ptr<HogPca> Load(ArchiveReader& in);

  const HogDescriptor& hog() const { return hog_; }
  const Pca& pca() const { return pca_; }
  // N x P images -> N x hog().dim() descriptors.
  RowMatrixXf Descriptors(const Eigen::Ref<const RowMatrixXf>& images) const;

 private:
  HogDescriptor hog_;
  Pca pca_;
};

}  // namespace grasptune
