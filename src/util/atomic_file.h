#pragma once
// Outputs are written to a temporary "<path>.tmp-XXXXXX" (made by mkstemp,
// beside <path>) and renamed onto <path> only when complete, so a failed run
// never leaves a half-written file behind. Durable: the temporary's data
// reach the disk (fsync) before the rename, and the folder's entry after it,
// so a power loss leaves the old file or the new one, never an empty one. The
// temporary is registered with util/interrupt.h, so SIGINT or SIGTERM
// removes it too.
#include <filesystem>
#include <functional>
#include <string>

namespace grasptune {

class AtomicFile {
 public:
  // Creates the temporary (throws Error naming `target` when it cannot),
  // with the permissions a new file gets (0666 less the umask).
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  // removes the temporary if Commit() was not reached
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  // fsync the temporary, rename it onto target, fsync the folder; throws
  // Error on failure (the temporary is then removed).
  void Commit();

 private:
  std::filesystem::path target_, temp_;
  int fd_ = -1;  // the temporary, open from its creation to the commit
  bool committed_ = false;
  int interrupt_slot_ = -1;
};

// Checks that the directory of `path` exists and is writable; throws Error
// naming `what` (e.g. "output file") otherwise.
void CheckWritable(const std::filesystem::path& path, const std::string& what);

// Writes `bytes` to `path` atomically and durably: a write, flush, close or
// fsync error (a full disk) throws Error, removes the temporary and leaves
// `path` untouched.
void WriteFileAtomic(const std::filesystem::path& path, const std::string& bytes);
std::string ReadFile(const std::filesystem::path& path, const std::string& what);

}  // namespace grasptune
