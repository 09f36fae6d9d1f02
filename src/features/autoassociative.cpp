#include "features/autoassociative.h"

#include <cmath>

#include "features/image_checks.h"
#include "nn/random.h"
#include "nn/single_thread.h"
#include "util/error.h"

namespace grasptune {

void Autoassociative::Fit(const Eigen::Ref<const RowMatrixXf>& images, std::mt19937_64& rng) {
  CheckImages("autoassociative network", images);
  const Eigen::Index n = images.rows(), p = images.cols(), d = components_;
  if (components_ < 1) Fail("autoassociative network: components must be positive (got {})", components_);
  if (d > std::min(n, p))
    Fail("autoassociative network: {} hidden units requested but the {} images of {} pixels give at most {}",
         d, n, p, std::min(n, p));
  mean_ = ColumnMeans(images);
  AutoassociativeLoss loss(images, mean_, components_);
  // Small random encoder with the decoder as its transpose: a start near the
  // origin saddle from which gradient descent finds the principal subspace.
  Eigen::VectorXd w(2 * d * p);
  const double scale = 1.0 / std::sqrt(double(p));
  for (Eigen::Index i = 0; i < d * p; ++i) w[i] = scale * Normal(rng);
  Eigen::Map<Eigen::MatrixXd>(w.data() + d * p, p, d) = Eigen::Map<Eigen::MatrixXd>(w.data(), d, p).transpose();
  auto optimizer = MakeOptimizer(options_.optimizer);
  summary_ = optimizer->Optimize(loss, w, nullptr, options_.optimizer_options);
  encoder_ = Eigen::Map<Eigen::MatrixXd>(w.data(), d, p).cast<float>();
  decoder_ = Eigen::Map<Eigen::MatrixXd>(w.data() + d * p, p, d).cast<float>();
  projected_mean_ = encoder_ * mean_;
}

void Autoassociative::Transform(const Eigen::Ref<const RowMatrixXf>& images,
                                Eigen::Ref<RowMatrixXf> features) const {
  CheckTransformShapes("autoassociative transform", images, features, input_dim(), components_);
  SingleThreadedEigen single_threaded;
  features.noalias() = images * encoder_.transpose();
  features.rowwise() -= projected_mean_.transpose();
}

RowMatrixXf Autoassociative::Reconstruct(const Eigen::Ref<const RowMatrixXf>& features) const {
  if (features.cols() != components_)
    Fail("autoassociative reconstruct: features have {} columns, the network has {} hidden units",
         features.cols(), components_);
  if (mean_.size() == 0) Fail("autoassociative reconstruct: the network is not fitted");
  SingleThreadedEigen single_threaded;
  RowMatrixXf out = features * decoder_.transpose();
  out.rowwise() += mean_.transpose();
  return out;
}

void Autoassociative::Save(ArchiveWriter& out) const {
  out.I64("components", components_);
  out.MatrixF("mean", mean_);
  out.MatrixF("encoder", Eigen::MatrixXf(encoder_));
  out.MatrixF("decoder", Eigen::MatrixXf(decoder_));
}

std::unique_ptr<Autoassociative> Autoassociative::Load(ArchiveReader& in) {
  const int64_t d = in.I64("components");
  if (d < 1 || d > 1000000) Fail("model file '{}': invalid hidden unit count {}", in.source(), d);
  auto net = std::make_unique<Autoassociative>(static_cast<int>(d));
  Eigen::MatrixXf mean = in.MatrixF("mean"), enc = in.MatrixF("encoder"), dec = in.MatrixF("decoder");
  if (mean.cols() != 1 || enc.rows() != d || enc.cols() != mean.rows() || dec.rows() != mean.rows() ||
      dec.cols() != d)
    Fail("model file '{}': autoassociative network fields have inconsistent shapes", in.source());
  if (!mean.allFinite() || !enc.allFinite() || !dec.allFinite())
    Fail("model file '{}': autoassociative network fields are not finite", in.source());
  net->mean_ = mean.col(0);
  net->encoder_ = enc;
  net->decoder_ = dec;
  net->projected_mean_ = net->encoder_ * net->mean_;
  return net;
}

}  // namespace grasptune
