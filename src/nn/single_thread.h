#pragma once
// Keeps Eigen's products on the calling thread for the scope of one network
// evaluation. These networks are tiny: OpenMP threads inside a product cost
// more than they save, fight with the bank's parallelism across modules, and
// spin on a loaded machine. Eigen reads the calling thread's OpenMP limit, so
// setting it for the scope (and restoring it) affects no other thread.
#include <omp.h>

namespace grasptune {

class SingleThreadedEigen {
 public:
  SingleThreadedEigen() : saved_(omp_get_max_threads()) {
    if (saved_ != 1) omp_set_num_threads(1);
  }
  ~SingleThreadedEigen() {
    if (saved_ != 1) omp_set_num_threads(saved_);
  }
  SingleThreadedEigen(const SingleThreadedEigen&) = delete;
  SingleThreadedEigen& operator=(const SingleThreadedEigen&) = delete;

 private:
  int saved_;
};

}  // namespace grasptune
