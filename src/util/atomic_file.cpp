#include "util/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <system_error>

#include "util/error.h"
#include "util/interrupt.h"

namespace grasptune {
namespace fs = std::filesystem;

namespace {

// The umask, read without changing it (umask(2) sets it, for every thread).
mode_t CurrentUmask() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("Umask:", 0) == 0) return mode_t(std::strtoul(line.c_str() + 6, nullptr, 8));
  return 022;
}

// Six letters or digits for a temporary's name (what mkstemp would draw).
std::string RandomSuffix() {
  static const char kChars[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
  thread_local std::mt19937_64 rng(std::random_device{}() ^ (uint64_t(::getpid()) << 32));
  std::string s(6, 'X');
  for (char& c : s) c = kChars[rng() % (sizeof kChars - 1)];
  return s;
}

}  // namespace

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  // The name is registered with the interrupt handler before the file is
  // created (O_EXCL: only a name nobody holds), so that a signal at any
  // moment finds every temporary that exists; unlinking a name not yet
  // created is harmless.
  std::string name;
  for (int attempt = 0;; ++attempt) {
    name = target_.string() + ".tmp-" + RandomSuffix();
    interrupt_slot_ = RegisterTemporary(name);
    fd_ = ::open(name.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd_ >= 0) break;
    const int err = errno;
    UnregisterTemporary(interrupt_slot_);
    interrupt_slot_ = -1;
    if (err != EEXIST || attempt >= 100)
      Fail("cannot write {}: cannot create a temporary file beside it: {}", target_.string(), std::strerror(err));
  }
  temp_ = name;
  // mkstemp makes the file 0600; an output gets what open(2) would give it.
  if (::fchmod(fd_, 0666 & ~CurrentUmask()) != 0) {
    const int err = errno;
    ::close(fd_);
    ::unlink(name.c_str());
    UnregisterTemporary(interrupt_slot_);
    Fail("cannot write {}: cannot set the permissions of {}: {}", target_.string(), name, std::strerror(err));
  }
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
  UnregisterTemporary(interrupt_slot_);
}

void AtomicFile::Commit() {
  // fsync through our own descriptor: it flushes the file, whichever
  // descriptor (a stream, libhdf5) wrote it.
  if (::fsync(fd_) != 0) Fail("cannot write {}: {} (fsync failed)", target_.string(), std::strerror(errno));
  ::close(fd_);
  fd_ = -1;
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) Fail("cannot write {}: {}", target_.string(), ec.message());
  committed_ = true;
  UnregisterTemporary(interrupt_slot_);
  interrupt_slot_ = -1;
  // The rename itself is durable once the folder is.
  fs::path dir = target_.parent_path();
  if (dir.empty()) dir = ".";
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd < 0)
    Fail("cannot write {}: cannot open its folder to sync it: {}", target_.string(), std::strerror(errno));
  const int synced = ::fsync(dir_fd);
  const int err = errno;
  ::close(dir_fd);
  if (synced != 0) Fail("cannot write {}: {} (fsync of its folder failed)", target_.string(), std::strerror(err));
}

void CheckWritable(const fs::path& path, const std::string& what) {
  fs::path dir = path.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    Fail("cannot write {} '{}': directory '{}' does not exist", what, path.string(), dir.string());
  if (::access(dir.c_str(), W_OK) != 0)
    Fail("cannot write {} '{}': directory '{}' is not writable", what, path.string(), dir.string());
  if (fs::is_directory(path, ec)) Fail("cannot write {} '{}': it is a directory", what, path.string());
}

void WriteFileAtomic(const fs::path& path, const std::string& bytes) {
  CheckWritable(path, "file");
  AtomicFile file(path);
  {
    std::ofstream out(file.temp_path(), std::ios::binary);
    if (!out) Fail("cannot write {}: {}", path.string(), std::strerror(errno));
    // The stream buffers: a full disk may only show at flush or close, and
    // an unchecked close would commit a truncated file. On any failure the
    // temporary is removed (AtomicFile's destructor) and nothing is renamed.
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (out) out.flush();
    if (!out) Fail("cannot write {}: {}", path.string(), std::strerror(errno));
    out.close();
    if (out.fail()) Fail("cannot write {}: {} (closing the file failed)", path.string(), std::strerror(errno));
  }
  file.Commit();
}

std::string ReadFile(const fs::path& path, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(path, ec)) Fail("{} '{}' does not exist", what, path.string());
  if (fs::is_directory(path, ec)) Fail("{} '{}' is a directory, not a file", what, path.string());
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail("cannot open {} '{}'", what, path.string());
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace grasptune
