#include "util/isolated_call.h"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "util/error.h"
#include "../common/test_support.h"

namespace grasptune {
namespace {

using test_support::ErrorOf;

// The helper of these tests (tests/util/isolated_helper_program.cpp), found
// beside this test as a library finds grasptune-isolated-read.
IsolatedRun Helper(std::vector<std::string> args, double timeout_s = 60) {
  IsolatedRun run;
  run.program = FindHelperProgram("test_isolated_helper");
  run.args = std::move(args);
  run.what = "data set file 'x.h5'";
  run.crash_message = "the reader crashed";
  run.timeout_s = timeout_s;
  return run;
}

TEST(RunIsolated, ACleanRunReturns) { EXPECT_EQ(ErrorOf([] { RunIsolated(Helper({"ok"})); }), ""); }

TEST(RunIsolated, AnErrorInTheHelperIsRethrownWithItsMessage) {
  EXPECT_EQ(ErrorOf([] { RunIsolated(Helper({"error", "data set file 'x': bad field 7"})); }),
            "data set file 'x': bad field 7");
}

TEST(RunIsolated, ACrashIsAnErrorNamingWhatAndHow) {
  // SIGSEGV (a sanitizer build turns it into its report and exit status 1).
  const std::string segv = ErrorOf([] { RunIsolated(Helper({"segv"})); });
  const bool by_signal =
      segv.rfind("data set file 'x.h5': the reader crashed (signal " + std::to_string(SIGSEGV) + ", ", 0) == 0;
  EXPECT_TRUE(by_signal || segv == "data set file 'x.h5': the reader crashed (exit status 1)") << segv;
  const std::string kill = ErrorOf([] { RunIsolated(Helper({"kill"})); });
  EXPECT_EQ(kill.rfind("data set file 'x.h5': the reader crashed (signal " + std::to_string(SIGKILL), 0), 0u)
      << kill;
  EXPECT_NE(ErrorOf([] { RunIsolated(Helper({"abort"})); }).find("the reader crashed (signal"), std::string::npos);
}

TEST(RunIsolated, NoReportOrAnOddOneIsACrashToo) {
  EXPECT_NE(ErrorOf([] { RunIsolated(Helper({"exit", "0"})); }).find("the reader crashed (exit status 0)"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { RunIsolated(Helper({"exit", "5"})); }).find("(exit status 5)"), std::string::npos);
  EXPECT_NE(ErrorOf([] { RunIsolated(Helper({"garbage"})); }).find("the reader crashed"), std::string::npos);
  EXPECT_NE(ErrorOf([] { RunIsolated(Helper({"other", "boom"})); }).find("unexpected exception: boom"),
            std::string::npos);
}

TEST(RunIsolated, AHelperPastItsTimeIsStoppedWithAClearError) {
  const auto start = std::chrono::steady_clock::now();
  const std::string e = ErrorOf([] { RunIsolated(Helper({"sleep", "30"}, 0.5)); });
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(e.find("data set file 'x.h5': the helper process reading it did not finish within 0.5 s and was stopped"),
            std::string::npos)
      << e;
  EXPECT_LT(took, 20.0);
}

TEST(RunIsolated, AMissingProgramIsAnError) {
  IsolatedRun run = Helper({"ok"});
  run.program = "/nonexistent/helper";
  EXPECT_NE(ErrorOf([&] { RunIsolated(run); }).find("data set file 'x.h5': cannot start the helper process"),
            std::string::npos);
  const std::string e = ErrorOf([] { FindHelperProgram("no-such-helper"); });
  EXPECT_NE(e.find("the helper program 'no-such-helper' is not installed (searched /"), std::string::npos) << e;
  ::setenv("GRASPTUNE_HELPER_DIR", "/nonexistent", 1);
  const std::string env = ErrorOf([] { FindHelperProgram("test_isolated_helper"); });
  ::unsetenv("GRASPTUNE_HELPER_DIR");
  EXPECT_NE(env.find("(searched /nonexistent/test_isolated_helper)"), std::string::npos) << env;
}

TEST(RunIsolated, TheHelperGetsNoPreloadAndNoInput) {
  ::setenv("LD_PRELOAD", "", 1);
  EXPECT_EQ(ErrorOf([] { RunIsolated(Helper({"env", "LD_PRELOAD"})); }), "");
  ::unsetenv("LD_PRELOAD");
  EXPECT_EQ(ErrorOf([] { RunIsolated(Helper({"stdin"})); }), "");
}

// A descriptor of this process opened without close-on-exec (as libhdf5
// opens its files) is not the helper's: it would keep the file's lock.
TEST(RunIsolated, TheHelperInheritsNoOtherDescriptor) {
  const int fd = ::open("/proc/self/exe", O_RDONLY);  // no O_CLOEXEC
  ASSERT_GE(fd, 0);
  EXPECT_EQ(ErrorOf([] { RunIsolated(Helper({"fds"})); }), "");
  ::close(fd);
}

// Many threads at once, each with its own helper: none waits for another's
// (every report pipe is close-on-exec, so no helper holds another's open).
TEST(RunIsolated, ConcurrentRunsFromManyThreadsAllFinish) {
  std::vector<std::string> errors(8);
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([t, &errors] {
      for (int i = 0; i < 10 && errors[size_t(t)].empty(); ++i)
        errors[size_t(t)] = ErrorOf([] { RunIsolated(Helper({"ok"})); });
    });
  for (auto& th : threads) th.join();
  for (const auto& e : errors) EXPECT_EQ(e, "");
}

TEST(RunIsolated, CanBeSwitchedOff) {
  EXPECT_FALSE(IsolationSwitchedOff());
  ::setenv("GRASPTUNE_NO_ISOLATION", "1", 1);
  EXPECT_TRUE(IsolationSwitchedOff());
  ::unsetenv("GRASPTUNE_NO_ISOLATION");
}

}  // namespace
}  // namespace grasptune
