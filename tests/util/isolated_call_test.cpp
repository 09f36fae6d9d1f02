#include "util/isolated_call.h"

#include <gtest/gtest.h>
#include <signal.h>

#include <cstdlib>
#include <string>

#include "util/error.h"

namespace grasptune {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(RunIsolated, ACleanCallReturns) {
  EXPECT_EQ(ErrorOf([] { RunIsolated([] {}, "file 'x'", "crashed"); }), "");
}

TEST(RunIsolated, AnErrorInTheChildIsRethrownWithItsMessage) {
  const std::string e = ErrorOf([] { RunIsolated([] { Fail("data set file 'x': bad field {}", 7); }, "file 'x'", "crashed"); });
  EXPECT_EQ(e, "data set file 'x': bad field 7");
}

TEST(RunIsolated, ACrashInTheChildIsAnErrorNamingWhatAndHow) {
  // SIGSEGV (a sanitizer build turns it into its report and exit status 1).
  const std::string segv =
      ErrorOf([] { RunIsolated([] { ::raise(SIGSEGV); }, "data set file 'x.h5'", "the reader crashed"); });
  EXPECT_NE(segv.find("data set file 'x.h5': the reader crashed ("), std::string::npos) << segv;
  const std::string kill = ErrorOf([] { RunIsolated([] { ::raise(SIGKILL); }, "w", "crashed"); });
  EXPECT_NE(kill.find("w: crashed (signal " + std::to_string(SIGKILL)), std::string::npos) << kill;
}

TEST(RunIsolated, AnAbortOrOtherExceptionIsAnErrorToo) {
  EXPECT_NE(ErrorOf([] { RunIsolated([] { std::abort(); }, "w", "crashed"); }).find("w: crashed (signal"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { RunIsolated([] { throw std::runtime_error("boom"); }, "w", "crashed"); })
                .find("unexpected exception: boom"),
            std::string::npos);
}

TEST(RunIsolated, TheChildsStateDoesNotReachTheParent) {
  int x = 1;
  RunIsolated([&] { x = 2; }, "w", "crashed");
  EXPECT_EQ(x, 1);
}

TEST(RunIsolated, CanBeSwitchedOff) {
  ::setenv("GRASPTUNE_NO_ISOLATION", "1", 1);
  int x = 1;
  RunIsolated([&] { x = 2; }, "w", "crashed");  // nothing runs: the caller's own call is the only one
  ::unsetenv("GRASPTUNE_NO_ISOLATION");
  EXPECT_EQ(x, 1);
  RunIsolated([&] { x = 3; }, "w", "crashed");
  EXPECT_EQ(x, 1);
}

}  // namespace
}  // namespace grasptune
