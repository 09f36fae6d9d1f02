#include "experiments/augmented_frames.h"

#include <fmt/format.h>

#include "util/parallel.h"

namespace grasptune {

std::vector<const AugmentedFrameCache::Frame*> AugmentedFrameCache::Get(
    const Dataset& data, const PhotometricAugmentation& options, uint64_t seed,
    const FrameNormalizationOptions& normalization, const std::vector<size_t>& rows, int threads) {
  const Key key{&data, seed, options.ToJson().dump() + normalization.ToJson().dump()};
  std::vector<size_t> missing;
  {
    std::lock_guard<std::mutex> lock(mu_);
    const auto it = frames_.find(key);
    for (size_t row : rows)
      if (it == frames_.end() || !it->second.count(row)) missing.push_back(row);
  }
  // The missing frames, computed outside the lock and kept only when all are done.
  std::vector<std::unique_ptr<Frame>> made(missing.size());
  const size_t pixels = data.pixels_per_image();
  ParallelFor(long(missing.size()), threads, [&](long i) {
    auto f = std::make_unique<Frame>();
    f->pixels.resize(pixels);
    AugmentFrame(options, seed, missing[size_t(i)], data.image(missing[size_t(i)]), f->pixels.data(), data.width,
                 data.height);
    if (normalization.enabled)
      f->measure = MeasureFrame(f->pixels.data(), data.width, data.height, normalization,
                                fmt::format("frame {} of the data set", missing[size_t(i)]));
    made[size_t(i)] = std::move(f);
  });
  std::lock_guard<std::mutex> lock(mu_);
  auto& held = frames_[key];
  for (size_t i = 0; i < missing.size(); ++i) held.emplace(missing[i], std::move(made[i]));
  std::vector<const Frame*> out;
  out.reserve(rows.size());
  for (size_t row : rows) out.push_back(held.at(row).get());
  return out;
}

size_t AugmentedFrameCache::size() const {
  std::lock_guard<std::mutex> lock(mu_);
  size_t n = 0;
  for (const auto& [key, frames] : frames_) n += frames.size();
  return n;
}

void AugmentedFrameCache::Release(const Dataset& data) {
  std::lock_guard<std::mutex> lock(mu_);
  for (auto it = frames_.begin(); it != frames_.end();) it = std::get<0>(it->first) == &data ? frames_.erase(it) : std::next(it);
}

}  // namespace grasptune
