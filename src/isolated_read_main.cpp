// grasptune-isolated-read: the helper program of util/isolated_call.h.
//   grasptune-isolated-read dataset PATH
// reads the data set file PATH as ReadDataset does, discards it, and reports
// "ok" or "error:<message>" on file descriptor 3. A crash inside libhdf5
// ends this process only. Installed in libexec/grasptune/ (beside the CLI
// and the libraries in the build folder).
#include <omp.h>
#if defined(__linux__)
#include <sys/prctl.h>
#endif

#include <csignal>
#include <cstring>
#include <exception>

#include "dataset/dataset.h"
#include "util/error.h"
#include "util/isolated_call.h"

int main(int argc, char** argv) {
#if defined(__linux__)
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // no orphan left reading when the caller dies
#endif
  omp_set_num_threads(1);
  if (argc != 3 || std::strcmp(argv[1], "dataset") != 0) {
    grasptune::ReportIsolatedError("grasptune-isolated-read: usage: grasptune-isolated-read dataset PATH");
    return 2;
  }
  try {
    (void)grasptune::ReadDatasetInThisProcess(argv[2]);
    grasptune::ReportIsolatedSuccess();
  } catch (const grasptune::Error& e) {
    grasptune::ReportIsolatedError(e.what());
  } catch (const std::exception& e) {
    grasptune::ReportIsolatedUnexpected(e.what());
    return 3;
  }
  return 0;
}
