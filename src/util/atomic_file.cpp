#include "util/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "util/error.h"
#include "util/interrupt.h"

namespace grasptune {
namespace fs = std::filesystem;

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  temp_ = target_;
  temp_ += fmt::format(".tmp-{}", static_cast<long>(::getpid()));
  interrupt_slot_ = RegisterTemporary(temp_);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
  UnregisterTemporary(interrupt_slot_);
}

void AtomicFile::Commit() {
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) Fail("cannot write {}: {}", target_.string(), ec.message());
  committed_ = true;
  UnregisterTemporary(interrupt_slot_);
  interrupt_slot_ = -1;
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
