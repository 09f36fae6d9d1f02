#include "util/isolated_call.h"

#include <omp.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "util/error.h"

namespace grasptune {
namespace {

void WriteAll(int fd, const std::string& s) {
  size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += size_t(n);
  }
}

std::string ReadAll(int fd) {
  std::string out;
  char buf[4096];
  while (true) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return out;
    out.append(buf, size_t(n));
  }
}

}  // namespace

void RunIsolated(const std::function<void()>& call, const std::string& what, const std::string& crash_message) {
  const char* off = std::getenv("GRASPTUNE_NO_ISOLATION");
  if (off && std::strcmp(off, "1") == 0) return;
  int fds[2];
  if (::pipe(fds) != 0) return;
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return;
  }
  if (pid == 0) {  // the child: one thread, report on the pipe, never return
    ::close(fds[0]);
    omp_set_num_threads(1);
    int status = 0;
    try {
      call();
      WriteAll(fds[1], "ok");
    } catch (const Error& e) {
      WriteAll(fds[1], std::string("error:") + e.what());
    } catch (const std::exception& e) {
      WriteAll(fds[1], std::string("other:") + e.what());
      status = 3;
    } catch (...) {
      status = 3;
    }
    ::close(fds[1]);
    ::_exit(status);  // no atexit handlers, no destructors of the parent's state
  }
  ::close(fds[1]);
  const std::string report = ReadAll(fds[0]);
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    if (report == "ok") return;
    if (report.rfind("error:", 0) == 0) throw Error(report.substr(6));
  }
  std::string how;
  if (WIFSIGNALED(status))
    how = std::string("signal ") + std::to_string(WTERMSIG(status)) + ", " + ::strsignal(WTERMSIG(status));
  else if (report.rfind("other:", 0) == 0)
    how = "unexpected exception: " + report.substr(6);
  else
    how = "exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  throw Error(what + ": " + crash_message + " (" + how + ")");
}

}  // namespace grasptune
