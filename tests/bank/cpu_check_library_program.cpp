// test_cpu_check_library: a consumer of libgrasptune_inference.so for
// tests/bank/cpu_baseline_test.cpp. Loads a model that does not exist and
// prints the grasptune::api::Error it gets: on a CPU below the baseline
// (or with GRASPTUNE_TEST_CPU_LACKS=1) the check's message, and this
// program, the library's host, goes on to exit normally.
#include <cstdio>

#include "grasptune/model.h"

int main() {
  try {
    (void)grasptune::api::Model::Load("/nonexistent/model.gtm");
  } catch (const grasptune::api::Error& e) {
    std::printf("api::Error: %s\nthe host goes on\n", e.what());
    return 0;
  }
  return 2;
}
