#pragma once
// Outputs are written to "<path>.tmp-<pid>" and renamed onto <path> only when
// complete, so a failed run never leaves a half-written file behind. The
// temporary is registered with util/interrupt.h, so SIGINT or SIGTERM removes
// it too.
#include <filesystem>
#include <functional>
#include <string>

namespace grasptune {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  // removes the temporary if Commit() was not reached
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  void Commit();  // rename temp onto target; throws Error on failure

 private:
  std::filesystem::path target_, temp_;
  bool committed_ = false;
  int interrupt_slot_ = -1;
};

// Checks that the directory of `path` exists and is writable; throws Error
// naming `what` (e.g. "output file") otherwise.
void CheckWritable(const std::filesystem::path& path, const std::string& what);

// Writes `bytes` to `path` atomically: a write, flush or close error (a full
// disk) throws Error, removes the temporary and leaves `path` untouched.
void WriteFileAtomic(const std::filesystem::path& path, const std::string& bytes);
std::string ReadFile(const std::filesystem::path& path, const std::string& what);

}  // namespace grasptune
