// The one copy of Eigen's product kernels that util/eigen_kernels.h declares
// (an explicit instantiation may follow the header's extern declaration).
#include "util/eigen_kernels.h"

namespace Eigen::internal {
GT_EIGEN_KERNELS(, double)
GT_EIGEN_KERNELS(, float)
}  // namespace Eigen::internal
