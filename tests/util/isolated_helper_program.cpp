// test_isolated_helper MODE [ARG]: a helper program for tests/util/
// isolated_call_test.cpp that ends as MODE says.
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "util/isolated_call.h"

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  const char* arg = argc > 2 ? argv[2] : "";
  if (mode == "ok") grasptune::ReportIsolatedSuccess();
  if (mode == "error") grasptune::ReportIsolatedError(arg);
  if (mode == "other") grasptune::ReportIsolatedUnexpected(arg);
  if (mode == "segv") ::raise(SIGSEGV);
  if (mode == "kill") ::raise(SIGKILL);
  if (mode == "abort") std::abort();
  if (mode == "exit") return std::atoi(arg);
  if (mode == "sleep") ::sleep(unsigned(std::atoi(arg)));
  if (mode == "garbage") {
    const char junk[] = "okay?";
    if (::write(3, junk, std::strlen(junk)) < 0) return 4;
  }
  if (mode == "env") {  // "ok" only when the variable ARG is not set
    if (std::getenv(arg) == nullptr) grasptune::ReportIsolatedSuccess();
  }
  if (mode == "fds") {  // "ok" only when nothing but 0, 1, 2 and the report is open
    bool others = false;
    for (int fd = 4; fd < 1024; ++fd) others = others || ::fcntl(fd, F_GETFD) != -1;
    if (!others) grasptune::ReportIsolatedSuccess();
  }
  if (mode == "stdin") {  // reads its standard input: /dev/null ends at once
    char c;
    if (::read(0, &c, 1) == 0) grasptune::ReportIsolatedSuccess();
  }
  return 0;
}
