#pragma once
// Image -> feature vector. Images enter as rows of a row-major float matrix
// (one flattened gray image per row, pixel values in [0, 1]).
#include <Eigen/Core>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "util/archive.h"

namespace grasptune {

using RowMatrixXf = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class FeatureExtractor {
 public:
  virtual ~FeatureExtractor() = default;
  virtual std::string name() const = 0;  // "pca", "autoassociative", ...
  virtual int input_dim() const = 0;
  virtual int output_dim() const = 0;
  // Fits on N x P training images. Throws Error on empty or non-finite input.
  virtual void Fit(const Eigen::Ref<const RowMatrixXf>& images, std::mt19937_64& rng) = 0;
  // N x P images -> N x D features (out must be N x D).
  virtual void Transform(const Eigen::Ref<const RowMatrixXf>& images,
                         Eigen::Ref<RowMatrixXf> features) const = 0;
  RowMatrixXf Transform(const Eigen::Ref<const RowMatrixXf>& images) const {
    RowMatrixXf f(images.rows(), output_dim());
    Transform(images, f);
    return f;
  }
  // Writes kind-specific fields; LoadFeatureExtractor reads them back.
  virtual void Save(ArchiveWriter& out) const = 0;
};

// What to build: the registered extractor `name` with `components` outputs
// for images of height x width pixels.
struct FeatureSpec {
  std::string name = "pca";
  int components = 30;
  int height = 0, width = 0;
};
// Registered names with a one-line description each, for --help.
std::vector<std::pair<std::string, std::string>> FeatureExtractorNames();
// An unfitted extractor; throws Error naming the known ones for an unknown name.
std::unique_ptr<FeatureExtractor> MakeFeatureExtractor(const FeatureSpec& spec);

// Writes name() then the extractor's fields into a child archive "extractor".
void SaveFeatureExtractor(const FeatureExtractor& fe, ArchiveWriter& out);
std::unique_ptr<FeatureExtractor> LoadFeatureExtractor(ArchiveReader& in);
// A fitted copy (through its saved fields, so every kind copies alike).
std::unique_ptr<FeatureExtractor> CloneFeatureExtractor(const FeatureExtractor& fe);

}  // namespace grasptune
