// Reading a dataset's elements without H5Dread. libhdf5 1.10 trusts the
// sizes a file states for its raw data: fuzzing found crafted chunk shapes and
// storage sizes that make H5Dread copy past its buffers. Here libhdf5 only
// parses the metadata (shape, type, layout, where the data lies) and hands
// back raw stored bytes (H5Dread_chunk); the bytes are placed, checked and
// decoded by this file, against sizes it computed itself.
#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <cstring>

#include "dataset/hdf5_file.h"
#include "util/error.h"

namespace grasptune::h5 {
namespace {

// The largest chunk read (HDF5 itself allows 4 GiB): more is a damaged file.
constexpr size_t kMaxChunkBytes = size_t(256) << 20;
// libhdf5 keeps a few hundred bytes of bookkeeping per chunk of a dataset it
// indexes, so a crafted file of millions of tiny chunks costs gigabytes; no
// sane writer uses more (grasptune and h5py's automatic chunking use far fewer).
constexpr double kMaxChunks = 1 << 20;

// The element types a data set may store: plain little- or big-endian
// integers and IEEE floats. Anything else (crafted bit layouts included) is
// refused before libhdf5 converts a byte of it.
bool StandardNumericType(hid_t type) {
  const hid_t types[] = {H5T_STD_I8LE,  H5T_STD_I8BE,  H5T_STD_U8LE,    H5T_STD_U8BE,    H5T_STD_I16LE,
                         H5T_STD_I16BE, H5T_STD_U16LE, H5T_STD_U16BE,   H5T_STD_I32LE,   H5T_STD_I32BE,
                         H5T_STD_U32LE, H5T_STD_U32BE, H5T_STD_I64LE,   H5T_STD_I64BE,   H5T_STD_U64LE,
                         H5T_STD_U64BE, H5T_IEEE_F32LE, H5T_IEEE_F32BE, H5T_IEEE_F64LE, H5T_IEEE_F64BE};
  for (hid_t t : types)
    if (H5Tequal(type, t) > 0) return true;
  return false;
}

struct Filters {
  bool shuffle_first = false;  // applied before deflate when writing
  bool shuffle = false, deflate = false;
};

Filters ReadFilters(hid_t dcpl, const std::string& name, const std::string& path) {
  Filters f;
  const int n = H5Pget_nfilters(dcpl);
  if (n < 0 || n > 2)
    Fail("data set file '{}': dataset '{}' has {} filters; grasptune reads deflate (gzip) and shuffle only", path,
         name, n);
  for (int i = 0; i < n; ++i) {
    unsigned flags = 0, config = 0;
    size_t nvalues = 0;
    const H5Z_filter_t id = H5Pget_filter2(dcpl, unsigned(i), &flags, &nvalues, nullptr, 0, nullptr, &config);
    if (id == H5Z_FILTER_DEFLATE && !f.deflate) {
      f.deflate = true;
    } else if (id == H5Z_FILTER_SHUFFLE && !f.shuffle) {
      f.shuffle = true;
      f.shuffle_first = !f.deflate;
    } else {
      Fail("data set file '{}': dataset '{}' uses HDF5 filter {}; grasptune reads deflate (gzip) and shuffle only",
           path, name, int(id));
    }
  }
  return f;
}

void Unshuffle(std::vector<unsigned char>& bytes, size_t element_size) {
  if (element_size <= 1) return;
  const size_t n = bytes.size() / element_size;
  std::vector<unsigned char> out(bytes.size());
  for (size_t b = 0; b < element_size; ++b)
    for (size_t i = 0; i < n; ++i) out[i * element_size + b] = bytes[b * n + i];
  std::copy(bytes.begin() + std::ptrdiff_t(n * element_size), bytes.end(),
            out.begin() + std::ptrdiff_t(n * element_size));
  bytes.swap(out);
}

// Undoes the filters not skipped by `mask`, last first; the result must be
// exactly `chunk_bytes` long.
std::vector<unsigned char> Decode(std::vector<unsigned char> stored, uint32_t mask, const Filters& f,
                                  size_t chunk_bytes, size_t element_size, const std::string& name,
                                  const std::string& path) {
  auto damaged = [&] { Fail("data set file '{}': dataset '{}' is damaged (bad chunk)", path, name); };
  // Filter i of the pipeline is skipped when bit i of the mask is set.
  const int deflate_index = f.shuffle && f.shuffle_first ? 1 : 0;
  const int shuffle_index = f.shuffle && f.shuffle_first ? 0 : 1;
  const bool inflate = f.deflate && !(mask & (1u << deflate_index));
  const bool unshuffle = f.shuffle && !(mask & (1u << shuffle_index));
  auto unshuffle_now = [&] {
    if (stored.size() != chunk_bytes) damaged();
    Unshuffle(stored, element_size);
  };
  if (unshuffle && !f.shuffle_first) unshuffle_now();  // shuffle was applied after deflate
  if (inflate) {
    std::vector<unsigned char> out(chunk_bytes);
    uLongf len = uLongf(chunk_bytes);
    if (uncompress(out.data(), &len, stored.data(), uLong(stored.size())) != Z_OK || len != chunk_bytes) damaged();
    stored.swap(out);
  }
  if (unshuffle && f.shuffle_first) unshuffle_now();
  if (stored.size() < chunk_bytes) damaged();
  stored.resize(chunk_bytes);
  return stored;
}

// Copies the part of a chunk at `origin` (element coordinates) that lies
// inside `dims` from the chunk's bytes into the whole array's bytes.
void PlaceChunk(const unsigned char* chunk_data, const std::vector<hsize_t>& chunk, const std::vector<hsize_t>& origin,
                const std::vector<hsize_t>& dims, size_t element_size, unsigned char* out) {
  const size_t rank = dims.size();
  std::vector<hsize_t> extent(rank), at(rank, 0);
  for (size_t i = 0; i < rank; ++i) extent[i] = std::min(chunk[i], dims[i] - origin[i]);
  const size_t row_bytes = size_t(extent[rank - 1]) * element_size;
  while (true) {
    size_t src = 0, dst = 0;
    for (size_t i = 0; i < rank; ++i) {
      src = src * size_t(chunk[i]) + size_t(at[i]);
      dst = dst * size_t(dims[i]) + size_t(origin[i] + at[i]);
    }
    std::memcpy(out + dst * element_size, chunk_data + src * element_size, row_bytes);
    size_t i = rank - 1;  // next row: advance every axis but the last, odometer style
    while (i > 0) {
      --i;
      if (++at[i] < extent[i]) break;
      at[i] = 0;
      if (i == 0) return;
    }
    if (rank == 1) return;
  }
}

void ReadContiguous(hid_t ds, size_t total_bytes, unsigned char* out, const std::string& name,
                    const std::string& path) {
  const haddr_t offset = H5Dget_offset(ds);
  if (offset == HADDR_UNDEF) Fail("data set file '{}': dataset '{}' holds no data (never written?)", path, name);
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) Fail("data set file '{}': cannot open it to read dataset '{}'", path, name);
  size_t done = 0;
  while (done < total_bytes) {
    const ssize_t got = ::pread(fd, out + done, total_bytes - done, off_t(offset + done));
    if (got <= 0) break;
    done += size_t(got);
  }
  ::close(fd);
  if (done != total_bytes)
    Fail("data set file '{}': dataset '{}' is cut off: {} bytes at offset {}, the file ends first", path, name,
         total_bytes, offset);
}

void ReadChunked(hid_t ds, hid_t dcpl, const std::vector<hsize_t>& dims, size_t element_size, unsigned char* out,
                 const std::string& name, const std::string& path) {
  const int rank = int(dims.size());
  std::vector<hsize_t> chunk(dims.size());
  if (H5Pget_chunk(dcpl, rank, chunk.data()) != rank)
    Fail("data set file '{}': cannot read the chunk shape of dataset '{}' (damaged file?)", path, name);
  size_t chunk_bytes = element_size;
  for (hsize_t c : chunk) {
    if (c == 0 || c > kMaxChunkBytes || (chunk_bytes *= size_t(c)) > kMaxChunkBytes)
      Fail("data set file '{}': dataset '{}' has chunks of more than {} MiB or of size 0 (damaged file?)", path, name,
           kMaxChunkBytes >> 20);
  }
  double chunks = 1;
  for (size_t i = 0; i < dims.size(); ++i) chunks *= std::ceil(double(dims[i]) / double(chunk[i]));
  if (chunks > kMaxChunks)
    Fail("data set file '{}': dataset '{}' is stored in {:.0f} chunks, more than {:.0f}: damaged, or rewrite it "
         "with larger chunks",
         path, name, chunks, kMaxChunks);
  const Filters filters = ReadFilters(dcpl, name, path);
  std::vector<hsize_t> index(dims.size(), 0), origin(dims.size());
  for (bool more = true; more;) {
    for (size_t i = 0; i < dims.size(); ++i) origin[i] = index[i] * chunk[i];
    hsize_t stored = 0;
    if (H5Dget_chunk_storage_size(ds, origin.data(), &stored) < 0) stored = 0;
    if (stored == 0)  // every chunk of a complete file is written
      Fail("data set file '{}': dataset '{}' has a chunk that was never written (incomplete file?)", path, name);
    {
      if (stored > 2 * kMaxChunkBytes)
        Fail("data set file '{}': dataset '{}' has a stored chunk of {} bytes (damaged file?)", path, name, stored);
      std::vector<unsigned char> raw(static_cast<size_t>(stored));
      uint32_t mask = 0;
      if (H5Dread_chunk(ds, H5P_DEFAULT, origin.data(), &mask, raw.data()) < 0)
        Fail("data set file '{}': cannot read dataset '{}' (damaged file?)", path, name);
      const auto bytes = Decode(std::move(raw), mask, filters, chunk_bytes, element_size, name, path);
      PlaceChunk(bytes.data(), chunk, origin, dims, element_size, out);
    }
    more = false;  // next chunk index, last axis fastest
    for (size_t i = dims.size(); i-- > 0;) {
      if (++index[i] * chunk[i] < dims[i]) {
        more = true;
        break;
      }
      index[i] = 0;
    }
  }
}

}  // namespace

void ReadElements(hid_t ds, hid_t mem_type, void* out, const std::string& name, const std::string& path) {
  Handle type(H5Dget_type(ds), H5Tclose);
  if (!type.valid() || !StandardNumericType(type.get()))
    Fail("data set file '{}': dataset '{}' does not hold plain integers or IEEE floats", path, name);
  Handle space(H5Dget_space(ds), H5Sclose);
  const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  if (rank < 0 || rank > 32) Fail("data set file '{}': cannot read the shape of dataset '{}'", path, name);
  std::vector<hsize_t> dims(static_cast<size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  size_t count = 1;
  for (hsize_t d : dims)
    if (__builtin_mul_overflow(count, size_t(d), &count))
      Fail("data set file '{}': dataset '{}' claims more elements than can be addressed (damaged file?)", path, name);
  if (count == 0) return;
  const size_t file_size = H5Tget_size(type.get()), mem_size = H5Tget_size(mem_type);
  size_t total = 0;
  if (__builtin_mul_overflow(count, std::max(file_size, mem_size), &total))
    Fail("data set file '{}': dataset '{}' claims more bytes than can be addressed (damaged file?)", path, name);
  std::vector<unsigned char> bytes(total, 0);
  Handle dcpl(H5Dget_create_plist(ds), H5Pclose);
  const H5D_layout_t layout = dcpl.valid() ? H5Pget_layout(dcpl.get()) : H5D_LAYOUT_ERROR;
  if (layout == H5D_CONTIGUOUS)
    ReadContiguous(ds, count * file_size, bytes.data(), name, path);
  else if (layout == H5D_CHUNKED)
    ReadChunked(ds, dcpl.get(), dims, file_size, bytes.data(), name, path);
  else
    Fail("data set file '{}': dataset '{}' uses {} storage; grasptune reads contiguous and chunked datasets", path,
         name, layout == H5D_COMPACT ? "compact" : "unknown");
  if (H5Tequal(type.get(), mem_type) <= 0 &&
      H5Tconvert(type.get(), mem_type, count, bytes.data(), nullptr, H5P_DEFAULT) < 0)
    Fail("data set file '{}': cannot convert the elements of dataset '{}'", path, name);
  std::memcpy(out, bytes.data(), count * mem_size);
}

}  // namespace grasptune::h5
