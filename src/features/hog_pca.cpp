#include "features/hog_pca.h"

#include "features/image_checks.h"
#include "util/error.h"
#include "util/parallel.h"

namespace grasptune {

HogPca::HogPca(int height, int width, int components, HogOptions hog)
    : hog_(height, width, hog), pca_(components) {
  if (components < 1) Fail("HOG-PCA needs at least one component (got {})", components);
}

RowMatrixXf HogPca::Descriptors(const Eigen::Ref<const RowMatrixXf>& images) const {
  if (images.cols() != input_dim())
    Fail("HOG-PCA: images have {} pixels, the extractor expects {} ({}x{})", images.cols(), input_dim(),
         hog_.width(), hog_.height());
  RowMatrixXf d(images.rows(), hog_.dim());
  // Each row is independent, so the bytes do not depend on the thread count;
  // ParallelFor, the one parallel loop, carries an exception out of the team.
  ParallelFor(long(images.rows()), 0, [&](long n) { hog_.Compute(images.row(n).data(), d.row(n).data()); });
  return d;
}

void HogPca::Fit(const Eigen::Ref<const RowMatrixXf>& images, std::mt19937_64& rng) {
  CheckImages("HOG-PCA", images);
  pca_.Fit(Descriptors(images), rng);
}

void HogPca::Transform(const Eigen::Ref<const RowMatrixXf>& images, Eigen::Ref<RowMatrixXf> features) const {
  pca_.Transform(Descriptors(images), features);
}

void HogPca::Save(ArchiveWriter& out) const {
  out.I64("height", hog_.height());
  out.I64("width", hog_.width());
  out.I64("bins", hog_.options().bins);
  out.I64("cell", hog_.options().cell);
  out.I64("block", hog_.options().block);
  ArchiveWriter pca("pca");
  pca_.Save(pca);
  out.Child("pca", pca);
}

std::unique_ptr<HogPca> HogPca::Load(ArchiveReader& in) {
  int64_t v[5];
  const char* names[5] = {"height", "width", "bins", "cell", "block"};
  for (int i = 0; i < 5; ++i) {
    v[i] = in.I64(names[i]);
    if (v[i] < 1 || v[i] > 100000) Fail("model file '{}': invalid HOG {} ({})", in.source(), names[i], v[i]);
  }
  ArchiveReader child = in.Child("pca", "pca");
  std::unique_ptr<Pca> pca = Pca::Load(child);
  HogOptions o;
  o.bins = int(v[2]);
  o.cell = int(v[3]);
  o.block = int(v[4]);
  std::string why;
  if (!o.IsValid(int(v[0]), int(v[1]), &why)) Fail("model file '{}': {}", in.source(), why);
  auto fe = std::make_unique<HogPca>(int(v[0]), int(v[1]), pca->output_dim(), o);
  if (pca->input_dim() != fe->hog_.dim())
    Fail("model file '{}': HOG-PCA basis has {} inputs, the descriptor has {}", in.source(), pca->input_dim(),
         fe->hog_.dim());
  fe->pca_ = std::move(*pca);
  return fe;
}

}  // namespace grasptune
