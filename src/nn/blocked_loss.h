#pragma once
// A loss that is a sum over samples, evaluated over fixed blocks of samples
// on OpenMP threads and summed in block order. The blocks depend only on the
// number of samples, never on the thread count, so the loss and gradient are
// the same bytes with any number of threads. Nested inside a parallel region
// (the bank trains its modules in parallel) the blocks run on the calling
// thread.
#include <Eigen/Core>
#include <algorithm>
#include <utility>
#include <vector>

#include "util/parallel.h"

namespace grasptune {

// Samples per block: large enough that each block's products run at full
// speed, small enough that 2,000 samples make 8 blocks for 2 threads.
inline constexpr Eigen::Index kLossBlockSamples = 256;

// The scratch slot of a block of `count` samples: 0 for a whole block, 1 for
// the shorter last one. A block's thread-local scratch kept per slot keeps its
// size from call to call; one set for both would be reallocated twice per
// evaluation, from 256 columns to the tail's and back.
inline int BlockScratchSlot(Eigen::Index count) { return count == kLossBlockSamples ? 0 : 1; }

// block_loss(begin, count, g) returns the loss of samples [begin, begin +
// count) and, when g is not null, writes its gradient to *g (resized by it).
template <typename BlockLoss>
double BlockedLoss(Eigen::Index samples, Eigen::VectorXd* g, const BlockLoss& block_loss) {
  const long blocks = std::max<long>(1, long((samples + kLossBlockSamples - 1) / kLossBlockSamples));
  if (blocks == 1) return block_loss(Eigen::Index(0), samples, g);
  // Kept per calling thread (one set per loss type), so that the block
  // gradients keep their memory from one evaluation to the next; used through
  // references, so that the worker threads write into the caller's buffers.
  thread_local std::vector<double> loss_buffer;
  thread_local std::vector<Eigen::VectorXd> grad_buffer;
  std::vector<double>& loss = loss_buffer;
  std::vector<Eigen::VectorXd>& grad = grad_buffer;
  loss.resize(size_t(blocks));
  if (g && grad.size() < size_t(blocks)) grad.resize(size_t(blocks));
  ParallelFor(blocks, 0, [&](long b) {
    const Eigen::Index begin = b * kLossBlockSamples;
    loss[b] = block_loss(begin, std::min(kLossBlockSamples, samples - begin), g ? &grad[b] : nullptr);
  });
  double total = 0;
  for (long b = 0; b < blocks; ++b) total += loss[b];
  if (g) {
    *g = grad[0];
    for (long b = 1; b < blocks; ++b) *g += grad[b];
  }
  return total;
}

}  // namespace grasptune
