#pragma once
// Checks that a data set's actions look like human grasping:
//  - postural synergies (Santello et al. 1998): the first two principal
//    components of the FINAL postures explain more than 80% of their variance;
//  - grip aperture (Jeannerod 1984): peaks at 60-75% of the movement time.
// Each action is taken once (from one view), since every view repeats its angles.
#include <functional>
#include <string>
#include <vector>

#include "dataset/dataset.h"

namespace grasptune {

struct SynergyStats {
  std::string name;  // class name or "all"
  int actions = 0;
  // Share of the final-posture variance in the first and first two components.
  double pc1_share = 0, pc12_share = 0;
  // Time of peak aperture / movement time over the actions.
  double peak_mean = 0, peak_min = 0, peak_max = 0;
  double peak_aperture_mm_mean = 0;  // mean peak aperture (units of `aperture`)
};

struct DatasetStats {
  std::vector<SynergyStats> classes;
  SynergyStats overall;
  std::string Table() const;   // human-readable, one line per class and "all"
  std::string ToJson() const;
};

// `aperture(angles)` is the grip aperture of a posture, usually
// GripApertureMm with the data set's hand model.
DatasetStats ComputeDatasetStats(const Dataset& data,
                                 const std::function<double(const JointAngles&)>& aperture);

// Share of variance in the first `k` principal components of the rows of
// `samples` (n x d); 1 when the samples do not vary.
double LeadingVarianceShare(const Eigen::MatrixXd& samples, int k);

}  // namespace grasptune
