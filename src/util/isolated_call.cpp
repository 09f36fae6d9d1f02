#include "util/isolated_call.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "util/error.h"
#include "util/loaded_objects.h"

extern char** environ;

namespace grasptune {
namespace fs = std::filesystem;
namespace {

constexpr int kReportFd = 3;

void WriteAll(int fd, const std::string& s) {
  size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += size_t(n);
  }
}

// Closes a descriptor on every path out of RunIsolated.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

// The helper's environment: this one's, less LD_PRELOAD.
std::vector<char*> HelperEnvironment() {
  std::vector<char*> env;
  for (char** e = environ; e && *e; ++e)
    if (std::strncmp(*e, "LD_PRELOAD=", 11) != 0) env.push_back(*e);
  env.push_back(nullptr);
  return env;
}

pid_t Spawn(const IsolatedRun& run, int report_fd) {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&actions);
  posix_spawnattr_init(&attr);
  // Standard input and output from /dev/null, the report pipe on fd 3 (dup2
  // clears its close-on-exec flag; every other descriptor of ours has it).
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, report_fd, kReportFd);
  // Nothing else of ours: a descriptor opened without close-on-exec (libhdf5
  // opens its files so) would keep, in the helper, the file lock another
  // thread's libhdf5 holds on it, and that thread's next open of the file
  // would fail while the helper runs.
#if defined(__GLIBC__) && (__GLIBC__ > 2 || __GLIBC_MINOR__ >= 34)
  posix_spawn_file_actions_addclosefrom_np(&actions, kReportFd + 1);
#else
#error "posix_spawn_file_actions_addclosefrom_np (glibc 2.34) is needed"
#endif
  // Default handlers and no blocked signal in the helper, whatever this
  // process (an interpreter, a command that catches SIGINT) set.
  sigset_t all, none;
  sigfillset(&all);
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&attr, &all);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  const std::string program = run.program.string();
  std::vector<std::string> args{program};
  args.insert(args.end(), run.args.begin(), run.args.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<char*> env = HelperEnvironment();
  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, program.c_str(), &actions, &attr, argv.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0)
    Fail("{}: cannot start the helper process '{}' that reads it safely: {}", run.what, program, std::strerror(rc));
  return pid;
}

// Reads the report until the helper closes its end, or the deadline passes
// (returns false).
bool ReadReport(int fd, double timeout_s, std::string* report) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  char buf[4096];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, int(std::min<long long>(left, 1 << 30)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;  // timed out: the loop's check ends it
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;
    if (report->size() < (size_t(1) << 20)) report->append(buf, size_t(n));
  }
}

int Wait(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;  // ECHILD: SIGCHLD ignored by the host; the report decides
  }
  return status;
}

}  // namespace

bool IsolatedRun::IsValid(std::string* error) const {
  if (program.empty()) return *error = "no helper program", false;
  if (!(timeout_s > 0) || !std::isfinite(timeout_s)) return *error = "timeout_s must be positive", false;
  return true;
}

bool IsolationSwitchedOff() {
  const char* off = std::getenv("GRASPTUNE_NO_ISOLATION");
  return off && std::strcmp(off, "1") == 0;
}

void RunIsolated(const IsolatedRun& run) {
  std::string invalid;
  if (!run.IsValid(&invalid)) Fail("{}: {}", run.what, invalid);
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    Fail("{}: cannot start the helper process that reads it safely: pipe: {}", run.what, std::strerror(errno));
  Fd read_end{fds[0]}, write_end{fds[1]};
  const pid_t pid = Spawn(run, write_end.fd);
  ::close(write_end.fd);
  write_end.fd = -1;
  std::string report;
  const bool finished = ReadReport(read_end.fd, run.timeout_s, &report);
  if (!finished) ::kill(pid, SIGKILL);
  const int status = Wait(pid);
  if (!finished)
    Fail("{}: the helper process reading it did not finish within {:g} s and was stopped (a damaged file, or "
         "a machine too busy)",
         run.what, run.timeout_s);
  const bool exited_ok = status == -1 || (WIFEXITED(status) && WEXITSTATUS(status) == 0);
  if (exited_ok && report == "ok") return;
  if (exited_ok && report.rfind("error:", 0) == 0) throw Error(report.substr(6));
  std::string how;
  if (status != -1 && WIFSIGNALED(status))
    how = std::string("signal ") + std::to_string(WTERMSIG(status)) + ", " + ::strsignal(WTERMSIG(status));
  else if (report.rfind("other:", 0) == 0)
    how = "unexpected exception: " + report.substr(6);
  else
    how = "exit status " + std::to_string(status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  Fail("{}: {} ({})", run.what, run.crash_message, how);
}

fs::path FindHelperProgram(const std::string& name) {
  std::vector<fs::path> places;
  if (const char* dir = std::getenv("GRASPTUNE_HELPER_DIR"); dir && *dir) {
    places.push_back(fs::path(dir) / name);
  } else {
    const fs::path here = ObjectContaining(reinterpret_cast<const void*>(&FindHelperProgram)).parent_path();
    if (!here.empty()) {
      places.push_back(here / name);
      places.push_back(here.parent_path() / name);
      places.push_back(here.parent_path() / "libexec/grasptune" / name);
      places.push_back(here.parent_path().parent_path().parent_path() / "libexec/grasptune" / name);
    }
  }
  std::string searched;
  for (const fs::path& p : places) {
    if (::access(p.c_str(), X_OK) == 0) return p;
    searched += (searched.empty() ? "" : ", ") + p.string();
  }
  Fail("the helper program '{}' is not installed (searched {}); set GRASPTUNE_HELPER_DIR to its folder",
       name, searched.empty() ? "nothing: the library's own file is unknown" : searched);
}

void ReportIsolatedSuccess() { WriteAll(kReportFd, "ok"); }

void ReportIsolatedError(const std::string& message) { WriteAll(kReportFd, "error:" + message); }

void ReportIsolatedUnexpected(const std::string& message) { WriteAll(kReportFd, "other:" + message); }

}  // namespace grasptune
