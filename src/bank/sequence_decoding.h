#pragma once
// Selection over a whole action. The paper selects a module frame by frame;
// the frames of one grasping action share its grasp class, and the camera
// moves little between frames. DecodeSequence finds the path of modules
// through an ordered sequence of frames that minimises
//   sum_t err(t, m_t) / error_scale + view_step_cost * (number of view steps),
// with the class constant over the path and the view moving at most to a
// neighbouring view of the class (adjacent in azimuth among the class's
// modules) from one frame to the next: Viterbi over the modules of each
// class, then the class with the cheapest path. err / error_scale reads as a
// negative log-likelihood of the frame under the module (the forward model's
// residual taken as Gaussian), view_step_cost as -log of the probability of a
// view step.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bank/module.h"
#include "bank/module_bank.h"

namespace grasptune {

struct SequenceOptions {
  double error_scale = 1;     // > 0, squared feature units
  double view_step_cost = 4;  // >= 0; infinity: the view stays that of the first frame
  bool IsValid(std::string* error) const;
};

struct SequenceDecoding {
  std::vector<int> modules;  // per frame, index into the bank's modules
  std::string grasp_class;   // the class of the whole sequence
  double cost = 0;           // of the path (the objective above)
};

// `keys`: the bank's module keys (index = module); `errors`: T x M
// reconstruction errors of the sequence's frames, in order. Throws Error on
// options out of range, an empty sequence, a non-finite error or a size
// mismatch. Ties go to the earlier class, then the earlier module.
SequenceDecoding DecodeSequence(const std::vector<ModuleKey>& keys, const Eigen::Ref<const Eigen::MatrixXd>& errors,
                                const SequenceOptions& options);

// The median over the rows (frames) of their smallest error (columns:
// modules), at least 1e-12: the scale that the sequence decoding and the
// soft combination divide errors by. Throws Error on no rows.
double MedianSmallestError(const Eigen::Ref<const Eigen::MatrixXd>& errors);

// `estimates` of one ordered sequence of frames (bank.Estimate of them, in
// order) decoded as one action: each frame's selected module becomes its
// decoded module and its angles that module's candidate. error_scale <= 0
// takes the median over the frames of their smallest error.
SequenceDecoding DecodeEstimatesAsSequence(const ModuleBank& bank, SequenceOptions options, Estimates* estimates);

}  // namespace grasptune
