#include "util/archive.h"

#include <bit>
#include <cstring>

#include "util/atomic_file.h"
#include "util/error.h"

// Every number is stored as its in-memory bytes, so the format is
// little-endian only because the hosts are: refuse to build elsewhere rather
// than write files no other machine reads.
static_assert(std::endian::native == std::endian::little,
              "the grasptune model archive is little-endian; this host is not");

namespace grasptune {
namespace {
constexpr char kMagic[8] = {'G', 'R', 'A', 'S', 'P', 'T', 'N', '\0'};
}

uint64_t Fnv1a64(const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  uint64_t h = 1469598103934665603ull;
  for (size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

void ArchiveWriter::Key(const std::string& key) {
  uint32_t n = static_cast<uint32_t>(key.size());
  Raw(&n, 4);
  Raw(key.data(), n);
}
void ArchiveWriter::U64(const std::string& key, uint64_t v) { Key(key); Raw(&v, 8); }
void ArchiveWriter::I64(const std::string& key, int64_t v) { Key(key); Raw(&v, 8); }
void ArchiveWriter::F64(const std::string& key, double v) { Key(key); Raw(&v, 8); }
void ArchiveWriter::Str(const std::string& key, const std::string& v) {
  Key(key);
  uint64_t n = v.size();
  Raw(&n, 8);
  Raw(v.data(), n);
}
void ArchiveWriter::MatrixD(const std::string& key, const Eigen::MatrixXd& m) {
  Key(key);
  int64_t r = m.rows(), c = m.cols();
  Raw(&r, 8);
  Raw(&c, 8);
  Raw(m.data(), sizeof(double) * size_t(r * c));
}
void ArchiveWriter::MatrixF(const std::string& key, const Eigen::MatrixXf& m) {
  Key(key);
  int64_t r = m.rows(), c = m.cols();
  Raw(&r, 8);
  Raw(&c, 8);
  Raw(m.data(), sizeof(float) * size_t(r * c));
}
void ArchiveWriter::Child(const std::string& key, const ArchiveWriter& child) {
  Str(key, child.Bytes());
}

std::string ArchiveWriter::Bytes() const {
  std::string out(kMagic, 8);
  auto put = [&out](const void* p, size_t n) { out.append(static_cast<const char*>(p), n); };
  uint32_t version = kArchiveVersion, klen = static_cast<uint32_t>(kind_.size());
  uint64_t size = payload_.size(), sum = Fnv1a64(payload_.data(), payload_.size());
  put(&version, 4);
  put(&klen, 4);
  put(kind_.data(), klen);
  put(&size, 8);
  out += payload_;
  put(&sum, 8);
  return out;
}

void ArchiveWriter::Save(const std::filesystem::path& path) const { WriteFileAtomic(path, Bytes()); }

ArchiveReader::ArchiveReader(const std::string& bytes, const std::string& expected_kind,
                             std::string source)
    : source_(std::move(source)) {
  size_t pos = 0;
  auto get = [&](void* p, size_t n) {
    if (pos + n > bytes.size()) Fail("model file '{}' is truncated", source_);
    std::memcpy(p, bytes.data() + pos, n);
    pos += n;
  };
  char magic[8];
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kMagic, 8) != 0)
    Fail("'{}' is not a grasptune model file (bad magic bytes)", source_);
  get(magic, 8);
  uint32_t version = 0, klen = 0;
  get(&version, 4);
  if (version != kArchiveVersion)
    Fail("model file '{}' has format version {}, this grasptune reads version {}", source_, version,
         kArchiveVersion);
  get(&klen, 4);
  if (klen > 256) Fail("model file '{}' is corrupt (kind length {})", source_, klen);
  kind_.resize(klen);
  get(kind_.data(), klen);
  if (!expected_kind.empty() && kind_ != expected_kind)
    Fail("model file '{}' holds a '{}', expected a '{}'", source_, kind_, expected_kind);
  uint64_t size = 0;
  get(&size, 8);
  if (size > bytes.size() - pos) Fail("model file '{}' is truncated", source_);
  payload_ = bytes.substr(pos, size);
  pos += size;
  uint64_t sum = 0;
  get(&sum, 8);
  if (sum != Fnv1a64(payload_.data(), payload_.size()))
    Fail("model file '{}' is corrupt (checksum mismatch)", source_);
}

ArchiveReader ArchiveReader::Load(const std::filesystem::path& path, const std::string& expected_kind) {
  return ArchiveReader(ReadFile(path, "model file"), expected_kind, path.string());
}

void ArchiveReader::Raw(void* p, size_t n) {
  if (n > payload_.size() - pos_) Fail("model file '{}' is truncated or of another layout", source_);
  if (n == 0) return;  // an empty matrix has no storage: memcpy must not see its null pointer
  std::memcpy(p, payload_.data() + pos_, n);
  pos_ += n;
}
void ArchiveReader::Key(const std::string& key) {
  uint32_t n = 0;
  Raw(&n, 4);
  if (n > 1024) Fail("model file '{}' is corrupt near field '{}'", source_, key);
  std::string got(n, '\0');
  Raw(got.data(), n);
  if (got != key) Fail("model file '{}': expected field '{}', found '{}'", source_, key, got);
}
uint64_t ArchiveReader::U64(const std::string& key) { Key(key); uint64_t v; Raw(&v, 8); return v; }
int64_t ArchiveReader::I64(const std::string& key) { Key(key); int64_t v; Raw(&v, 8); return v; }
double ArchiveReader::F64(const std::string& key) { Key(key); double v; Raw(&v, 8); return v; }
std::string ArchiveReader::Str(const std::string& key) {
  Key(key);
  uint64_t n = 0;
  Raw(&n, 8);
  if (n > payload_.size() - pos_) Fail("model file '{}' is truncated in field '{}'", source_, key);
  std::string s(n, '\0');
  Raw(s.data(), n);
  return s;
}
namespace {
// Checks a stored r x c shape against the bytes left, without overflow:
// r * c * sizeof(Scalar) is never formed unless it fits.
template <typename M>
M ReadMatrix(ArchiveReader&, int64_t r, int64_t c, size_t remaining, const std::string& src,
             const std::string& key) {
  const uint64_t scalars = remaining / sizeof(typename M::Scalar);
  if (r < 0 || c < 0 || (c > 0 && uint64_t(r) > scalars / uint64_t(c)))
    Fail("model file '{}' is corrupt in matrix '{}' ({}x{})", src, key, r, c);
  return M(r, c);
}
}  // namespace
Eigen::MatrixXd ArchiveReader::MatrixD(const std::string& key) {
  Key(key);
  int64_t r, c;
  Raw(&r, 8);
  Raw(&c, 8);
  auto m = ReadMatrix<Eigen::MatrixXd>(*this, r, c, payload_.size() - pos_, source_, key);
  Raw(m.data(), sizeof(double) * size_t(r * c));
  return m;
}
Eigen::MatrixXf ArchiveReader::MatrixF(const std::string& key) {
  Key(key);
  int64_t r, c;
  Raw(&r, 8);
  Raw(&c, 8);
  auto m = ReadMatrix<Eigen::MatrixXf>(*this, r, c, payload_.size() - pos_, source_, key);
  Raw(m.data(), sizeof(float) * size_t(r * c));
  return m;
}
Eigen::VectorXd ArchiveReader::VectorD(const std::string& key) {
  Eigen::MatrixXd m = MatrixD(key);
  if (m.cols() != 1 && m.rows() != 0) Fail("model file '{}': field '{}' is not a vector", source_, key);
  return Eigen::VectorXd(Eigen::Map<Eigen::VectorXd>(m.data(), m.size()));
}
ArchiveReader ArchiveReader::Child(const std::string& key, const std::string& expected_kind) {
  std::string bytes = Str(key);
  return ArchiveReader(bytes, expected_kind, source_ + ":" + key);
}

}  // namespace grasptune
