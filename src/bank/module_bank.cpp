#include "bank/module_bank.h"

#include <algorithm>
#include <cmath>

#include "util/error.h"
#include "util/parallel.h"

namespace grasptune {
namespace {

// Images per block: a block's converted pixels (32 x 13,230 floats, 1.7 MB)
// stay near the core that projects them, and every block is a GEMM large
// enough to run at full speed. Blocks are fixed slices of the batch, so the
// result does not depend on the number of threads.
constexpr int kBlock = 32;

struct BlockScratch {
  std::vector<float> pixels;
  std::vector<uint8_t> normalized;  // the block's frames after the bank's normalisation
  RowMatrixF candidates;  // n x (M * 16)
  GroupScratch group;
};

BlockScratch& ThreadScratch() {
  thread_local BlockScratch s;
  return s;
}

}  // namespace

bool EstimateOptions::IsValid(std::string* error) const {
  if (soft_combination && !(temperature > 0 && std::isfinite(temperature))) {
    if (error) *error = "soft combination needs a positive, finite temperature";
    return false;
  }
  if (threads < 0) {
    if (error) *error = "threads must be >= 0";
    return false;
  }
  return true;
}

ModuleBank::ModuleBank(std::unique_ptr<FeatureExtractor> extractor, std::vector<Module> modules, nlohmann::json info,
                       FrameNormalizer normalizer)
    : extractor_(std::move(extractor)), modules_(std::move(modules)), info_(std::move(info)),
      normalizer_(std::move(normalizer)) {
  if (!extractor_) Fail("module bank: no feature extractor");
  if (normalizer_.enabled() && normalizer_.width() * normalizer_.height() != extractor_->input_dim())
    Fail("module bank: the normalisation makes {}x{} frames, the extractor reads {} pixels", normalizer_.width(),
         normalizer_.height(), extractor_->input_dim());
  if (modules_.empty()) Fail("module bank: no modules");
  for (size_t i = 0; i < modules_.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (modules_[i].key == modules_[j].key) Fail("module bank: module {} appears twice", modules_[i].key.Label());
  Compile();
}

ModuleBank::ModuleBank(ModuleBank&&) noexcept = default;
ModuleBank& ModuleBank::operator=(ModuleBank&&) noexcept = default;
ModuleBank::~ModuleBank() = default;

void ModuleBank::Compile() {
  projector_ = ImageProjector(*extractor_);
  std::vector<CompiledModule> compiled;
  for (const auto& m : modules_) {
    compiled.emplace_back(m);
    if (compiled.back().dims() != extractor_->output_dim())
      Fail("module {} expects {} features, the extractor gives {}", m.key.Label(), compiled.back().dims(),
           extractor_->output_dim());
  }
  groups_ = ModuleGroups(compiled);
}

int ModuleBank::FindModule(const ModuleKey& key) const {
  for (size_t i = 0; i < modules_.size(); ++i)
    if (modules_[i].key == key) return int(i);
  return -1;
}

Framing ModuleBank::NormalizeFrame(const uint8_t* image, int width, int height, uint8_t* out,
                                   const std::string& name) const {
  if (!normalizer_.enabled()) Fail("{}: the model has no image normalisation (it was trained on raw frames)", name);
  return normalizer_.Normalize(image, width, height, out, name);
}

namespace {

// The block's frames as the projector must see them: normalised into the
// scratch buffer when the bank normalises, else the caller's bytes.
const uint8_t* BlockFrames(const FrameNormalizer& fn, bool already, const uint8_t* images, int n, size_t row0,
                           int pixels, std::vector<uint8_t>& scratch) {
  if (!fn.enabled() || already) return images;
  scratch.resize(size_t(n) * pixels);
  fn.NormalizeBatch(images, size_t(n), scratch.data(), row0, 1);
  return scratch.data();
}

}  // namespace

RowMatrixF ModuleBank::Features(const uint8_t* images, size_t n, int threads) const {
  RowMatrixF f(n, projector_.dims());
  const long blocks = long((n + kBlock - 1) / kBlock);
  ParallelFor(blocks, threads, [&](long b) {
    const size_t r0 = size_t(b) * kBlock;
    const int rows = int(std::min<size_t>(kBlock, n - r0));
    BlockScratch& s = ThreadScratch();
    const uint8_t* frames =
        BlockFrames(normalizer_, false, images + r0 * projector_.pixels(), rows, r0, projector_.pixels(), s.normalized);
    projector_.Project(frames, rows, f.data() + r0 * f.cols(), s.pixels);
  });
  return f;
}

Estimates ModuleBank::Estimate(const uint8_t* images, size_t n, const EstimateOptions& options) const {
  Estimates out;
  EstimateInto(images, n, options, &out);
  return out;
}

void ModuleBank::EstimateInto(const uint8_t* images, size_t n, const EstimateOptions& options, Estimates* out) const {
  std::string why;
  if (!options.IsValid(&why)) Fail("estimate: {}", why);
  if (groups_.empty()) Fail("estimate: the module bank is empty (train or load a model first)");
  const int m = num_modules(), d = projector_.dims();
  out->angles.resize(n, kNumAngles);
  out->selected.resize(n);
  out->errors.resize(n, m);
  out->features.resize(n, d);
  const long blocks = long((n + kBlock - 1) / kBlock);
  if (blocks <= 1) {
    if (n > 0) EstimateBlock(images, int(n), options, out, 0);
    return;
  }
  ParallelFor(blocks, options.threads, [&](long b) {
    const size_t r0 = size_t(b) * kBlock;
    EstimateBlock(images + r0 * projector_.pixels(), int(std::min<size_t>(kBlock, n - r0)), options, out, r0);
  });
}

void ModuleBank::EstimateBlock(const uint8_t* images, int n, const EstimateOptions& options, Estimates* out,
                               size_t row0) const {
  BlockScratch& s = ThreadScratch();
  const int m = num_modules();
  float* x = out->features.data() + row0 * out->features.cols();
  const uint8_t* frames =
      BlockFrames(normalizer_, options.frames_normalized, images, n, row0, projector_.pixels(), s.normalized);
  projector_.Project(frames, n, x, s.pixels);
  s.candidates.resize(n, m * kNumAngles);
  float* err = out->errors.data() + row0 * m;
  if (options.readout == MdnReadout::kLargestPrior) {
    groups_.Evaluate(x, n, s.candidates.data(), err, s.group);
  } else {
    const Eigen::MatrixXd xd =
        Eigen::Map<const RowMatrixF>(x, n, out->features.cols()).cast<double>();
    for (int j = 0; j < m; ++j) {
      const Eigen::MatrixXd pose = ModuleCandidates(modules_[size_t(j)], xd, options.readout);
      const Eigen::VectorXd e = (modules_[size_t(j)].forward.Predict(pose) - xd).rowwise().squaredNorm();
      for (int i = 0; i < n; ++i) {
        s.candidates.row(i).segment<kNumAngles>(j * kNumAngles) = pose.row(i).cast<float>();
        err[size_t(i) * m + j] = float(e(i));
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    const float* e = err + size_t(i) * m;
    const int best = int(std::min_element(e, e + m) - e);  // first minimum on ties
    out->selected[row0 + i] = best;
    auto row = out->angles.row(row0 + i);
    if (!options.soft_combination) {
      row = s.candidates.row(i).segment<kNumAngles>(best * kNumAngles);
      continue;
    }
    // Softmax of -err / T, shifted by the best error so it cannot overflow.
    double total = 0;
    Eigen::Matrix<double, 1, kNumAngles> acc = Eigen::Matrix<double, 1, kNumAngles>::Zero();
    for (int j = 0; j < m; ++j) {
      const double w = std::exp(-(double(e[j]) - e[best]) / options.temperature);
      total += w;
      acc += w * s.candidates.row(i).segment<kNumAngles>(j * kNumAngles).cast<double>();
    }
    row = (acc / total).cast<float>();
  }
}

}  // namespace grasptune
