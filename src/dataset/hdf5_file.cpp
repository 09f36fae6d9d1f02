#include "dataset/hdf5_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <mutex>
#include "util/error.h"
#include "util/parallel.h"

namespace grasptune::h5 {
namespace {

Handle Check(hid_t id, Handle::Closer close, const std::string& what, const std::string& path) {
  if (id < 0) Fail("HDF5 file '{}': cannot {}", path, what);
  return Handle(id, close);
}

void CheckStatus(herr_t status, const std::string& what, const std::string& path) {
  if (status < 0) Fail("HDF5 file '{}': cannot {}", path, what);
}

// Variable-length UTF-8 strings: h5py reads them as str, MATLAB as char.
Handle VlenStringType(const std::string& path) {
  Handle t = Check(H5Tcopy(H5T_C_S1), H5Tclose, "create string type", path);
  CheckStatus(H5Tset_size(t.get(), H5T_VARIABLE), "create string type", path);
  CheckStatus(H5Tset_cset(t.get(), H5T_CSET_UTF8), "create string type", path);
  return t;
}

// Dataset creation properties shared by all datasets: no timestamps (so the
// same data give the same bytes), no fill pass (every element is written).
Handle CreationProperties(const std::vector<hsize_t>& chunk, int gzip_level,
                          const std::string& path) {
  Handle dcpl = Check(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "create properties", path);
  CheckStatus(H5Pset_obj_track_times(dcpl.get(), false), "disable timestamps", path);
  CheckStatus(H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER), "set fill time", path);
  if (!chunk.empty()) {
    CheckStatus(H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()),
                "set chunking", path);
    if (gzip_level > 0) CheckStatus(H5Pset_deflate(dcpl.get(), gzip_level), "set gzip", path);
  }
  return dcpl;
}

}  // namespace

void SilenceErrors() {
  static std::once_flag once;
  std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

void WriteArray(hid_t file, const std::string& name, hid_t file_type, hid_t mem_type,
                const std::vector<hsize_t>& dims, const void* data,
                const std::vector<hsize_t>& chunk, int gzip_level, const std::string& path) {
  Handle space = Check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                       H5Sclose, "create dataspace for '" + name + "'", path);
  Handle dcpl = CreationProperties(chunk, gzip_level, path);
  Handle ds = Check(H5Dcreate2(file, name.c_str(), file_type, space.get(), H5P_DEFAULT,
                               dcpl.get(), H5P_DEFAULT),
                    H5Dclose, "create dataset '" + name + "'", path);
  CheckStatus(H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
              "write dataset '" + name + "'", path);
}

void WriteImages(hid_t file, const std::string& name, const uint8_t* data, hsize_t n, hsize_t h,
                 hsize_t w, hsize_t chunk_images, int gzip_level, const std::string& path) {
  chunk_images = std::max<hsize_t>(1, std::min(chunk_images, n));
  const std::vector<hsize_t> dims{n, h, w}, chunk{chunk_images, h, w};
  Handle space = Check(H5Screate_simple(3, dims.data(), nullptr), H5Sclose,
                       "create dataspace for '" + name + "'", path);
  Handle dcpl = CreationProperties(chunk, gzip_level, path);
  Handle ds = Check(H5Dcreate2(file, name.c_str(), H5T_STD_U8LE, space.get(), H5P_DEFAULT,
                               dcpl.get(), H5P_DEFAULT),
                    H5Dclose, "create dataset '" + name + "'", path);
  const size_t image_bytes = size_t(h) * w, chunk_bytes = image_bytes * chunk_images;
  const long num_chunks = static_cast<long>((n + chunk_images - 1) / chunk_images);
  if (gzip_level <= 0) {
    CheckStatus(H5Dwrite(ds.get(), H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
                "write dataset '" + name + "'", path);
    return;
  }
  // Chunks are compressed in parallel in batches and written in index order;
  // zlib output depends only on the input, so the file does not depend on the
  // thread count.
  const long batch = 64;
  std::vector<std::vector<Bytef>> packed(batch);
  std::vector<Bytef> padded_tail;
  for (long first = 0; first < num_chunks; first += batch) {
    const long last = std::min(num_chunks, first + batch);
    ParallelFor(last - first, 0, [&](long i) {
      const long c = first + i;
      const size_t offset = size_t(c) * chunk_bytes;
      const size_t have = std::min(chunk_bytes, size_t(n) * image_bytes - offset);
      // The edge chunk is stored full size; its padding is never read back.
      std::vector<Bytef> tail;
      const Bytef* src = data + offset;
      if (have < chunk_bytes) {
        tail.assign(chunk_bytes, 0);
        std::copy(data + offset, data + offset + have, tail.begin());
        src = tail.data();
      }
      auto& out = packed[c - first];
      uLongf len = compressBound(chunk_bytes);
      out.resize(len);
      if (compress2(out.data(), &len, src, chunk_bytes, gzip_level) != Z_OK)
        Fail("HDF5 file '{}': cannot compress dataset '{}'", path, name);
      out.resize(len);
    });
    for (long c = first; c < last; ++c) {
      const hsize_t offset[3] = {hsize_t(c) * chunk_images, 0, 0};
      const auto& buf = packed[c - first];
      CheckStatus(H5Dwrite_chunk(ds.get(), H5P_DEFAULT, 0, offset, buf.size(), buf.data()),
                  "write dataset '" + name + "'", path);
    }
  }
}

void WriteStringAttribute(hid_t obj, const std::string& name, const std::string& value,
                          const std::string& path) {
  Handle type = VlenStringType(path);
  Handle space = Check(H5Screate(H5S_SCALAR), H5Sclose, "create attribute space", path);
  Handle attr = Check(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                                 H5P_DEFAULT),
                      H5Aclose, "create attribute '" + name + "'", path);
  const char* p = value.c_str();
  CheckStatus(H5Awrite(attr.get(), type.get(), &p), "write attribute '" + name + "'", path);
}

void WriteStringArrayAttribute(hid_t obj, const std::string& name,
                               const std::vector<std::string>& values, const std::string& path) {
  Handle type = VlenStringType(path);
  const hsize_t n = values.size();
  Handle space = Check(H5Screate_simple(1, &n, nullptr), H5Sclose, "create attribute space", path);
  Handle attr = Check(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                                 H5P_DEFAULT),
                      H5Aclose, "create attribute '" + name + "'", path);
  std::vector<const char*> ptrs;
  for (const auto& v : values) ptrs.push_back(v.c_str());
  CheckStatus(H5Awrite(attr.get(), type.get(), ptrs.data()), "write attribute '" + name + "'",
              path);
}

namespace {
void WriteScalarAttribute(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type,
                          const void* value, const std::string& path) {
  Handle space = Check(H5Screate(H5S_SCALAR), H5Sclose, "create attribute space", path);
  Handle attr = Check(H5Acreate2(obj, name.c_str(), file_type, space.get(), H5P_DEFAULT,
                                 H5P_DEFAULT),
                      H5Aclose, "create attribute '" + name + "'", path);
  CheckStatus(H5Awrite(attr.get(), mem_type, value), "write attribute '" + name + "'", path);
}
}  // namespace

void WriteU64Attribute(hid_t obj, const std::string& name, uint64_t value, const std::string& path) {
  WriteScalarAttribute(obj, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &value, path);
}

void WriteI32Attribute(hid_t obj, const std::string& name, int32_t value, const std::string& path) {
  WriteScalarAttribute(obj, name, H5T_STD_I32LE, H5T_NATIVE_INT32, &value, path);
}

bool Exists(hid_t file, const std::string& name) {
  return H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0;
}

std::vector<hsize_t> Dims(hid_t file, const std::string& name, const std::string& path) {
  if (!Exists(file, name)) Fail("data set file '{}' has no dataset '{}'", path, name);
  Handle ds = Check(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose,
                    "open dataset '" + name + "'", path);
  Handle space = Check(H5Dget_space(ds.get()), H5Sclose, "read the shape of '" + name + "'", path);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) Fail("data set file '{}': cannot read the shape of '{}'", path, name);
  std::vector<hsize_t> dims(rank);
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

void ReadArray(hid_t file, const std::string& name, hid_t mem_type, void* out,
               const std::string& path) {
  Handle ds = Check(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose,
                    "open dataset '" + name + "'", path);
  Handle type = Check(H5Dget_type(ds.get()), H5Tclose, "read the type of '" + name + "'", path);
  const H5T_class_t cls = H5Tget_class(type.get()), want = H5Tget_class(mem_type);
  if (cls != want)
    Fail("data set file '{}': dataset '{}' has the wrong element type (expected {})", path, name,
         want == H5T_FLOAT ? "float" : "integer");
  ReadElements(ds.get(), mem_type, out, name, path);
}

namespace {
// Chunk edge along the first axis when `ds` is [n, h, w] in whole-image
// chunks compressed by deflate alone; 0 otherwise.
hsize_t DeflatedImageChunk(hid_t ds, const std::vector<hsize_t>& dims) {
  Handle dcpl(H5Dget_create_plist(ds), H5Pclose);
  if (!dcpl.valid() || H5Pget_layout(dcpl.get()) != H5D_CHUNKED) return 0;
  hsize_t chunk[3] = {0, 0, 0};
  if (H5Pget_chunk(dcpl.get(), 3, chunk) != 3 || chunk[1] != dims[1] || chunk[2] != dims[2])
    return 0;
  if (H5Pget_nfilters(dcpl.get()) != 1) return 0;
  unsigned flags = 0, config = 0;
  size_t nvalues = 0;
  const H5Z_filter_t id =
      H5Pget_filter2(dcpl.get(), 0, &flags, &nvalues, nullptr, 0, nullptr, &config);
  return id == H5Z_FILTER_DEFLATE ? chunk[0] : 0;
}
}  // namespace

void ReadImages(hid_t file, const std::string& name, uint8_t* out, const std::string& path) {
  const std::vector<hsize_t> dims = Dims(file, name, path);
  Handle ds = Check(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose,
                    "open dataset '" + name + "'", path);
  Handle type = Check(H5Dget_type(ds.get()), H5Tclose, "read the type of '" + name + "'", path);
  const bool plain_bytes = H5Tget_class(type.get()) == H5T_INTEGER && H5Tget_size(type.get()) == 1;
  const hsize_t chunk_images = dims.size() == 3 && plain_bytes ? DeflatedImageChunk(ds.get(), dims) : 0;
  if (chunk_images == 0) {
    ds.Reset();
    ReadArray(file, name, H5T_NATIVE_UINT8, out, path);
    return;
  }
  const size_t image_bytes = size_t(dims[1]) * dims[2], chunk_bytes = image_bytes * chunk_images;
  const size_t total_bytes = size_t(dims[0]) * image_bytes;
  const long num_chunks = long((dims[0] + chunk_images - 1) / chunk_images);
  const long batch = 64;
  std::vector<std::vector<Bytef>> raw(batch);
  std::vector<uint32_t> masks(batch);
  auto damaged = [&] { Fail("data set file '{}': dataset '{}' is damaged (bad compressed chunk)", path, name); };
  for (long first = 0; first < num_chunks; first += batch) {
    const long last = std::min(num_chunks, first + batch);
    for (long c = first; c < last; ++c) {  // file reads stay sequential
      const hsize_t offset[3] = {hsize_t(c) * chunk_images, 0, 0};
      hsize_t stored = 0;
      if (H5Dget_chunk_storage_size(ds.get(), offset, &stored) < 0) stored = 0;
      auto& buf = raw[c - first];
      buf.resize(stored);
      masks[c - first] = 0;
      if (stored > 0 &&
          H5Dread_chunk(ds.get(), H5P_DEFAULT, offset, &masks[c - first], buf.data()) < 0)
        Fail("data set file '{}': cannot read dataset '{}' (damaged file?)", path, name);
    }
    ParallelFor(last - first, 0, [&](long i) {
      const long c = first + i;
      const size_t begin = size_t(c) * chunk_bytes;
      const size_t have = std::min(chunk_bytes, total_bytes - begin);
      const auto& buf = raw[c - first];
      if (buf.empty())  // every chunk of a complete file is written
        Fail("data set file '{}': dataset '{}' has a chunk that was never written (incomplete file?)", path, name);
      if (masks[c - first] & 1) {  // deflate was skipped for this chunk
        if (buf.size() < have) damaged();
        std::copy(buf.begin(), buf.begin() + have, out + begin);
        return;
      }
      std::vector<Bytef> tail;
      Bytef* dest = out + begin;
      if (have < chunk_bytes) {  // the edge chunk is stored full size
        tail.resize(chunk_bytes);
        dest = tail.data();
      }
      uLongf len = chunk_bytes;
      if (uncompress(dest, &len, buf.data(), buf.size()) != Z_OK || len != chunk_bytes) damaged();
      if (!tail.empty()) std::copy(tail.begin(), tail.begin() + have, out + begin);
    });
  }
}

bool HasAttribute(hid_t obj, const std::string& name) {
  return H5Aexists(obj, name.c_str()) > 0;
}

namespace {
Handle OpenAttribute(hid_t obj, const std::string& name, const std::string& path) {
  if (!HasAttribute(obj, name)) Fail("data set file '{}' has no attribute '{}'", path, name);
  return Check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose,
               "open attribute '" + name + "'", path);
}

// Reads string attribute elements whether stored variable- or fixed-length.
// A soft conversion from a variable-length string to a 16-byte opaque type
// that leaves the bytes as stored: H5Aread then hands back each element's
// reference in the file's own form (u32 length, u64 collection address, u32
// object index) without following it.
constexpr char kRawReferenceTag[] = "grasptune raw vlen string reference";
constexpr size_t kRawReferenceSize = 16;

extern "C" herr_t KeepRawReferences(hid_t src, hid_t dst, H5T_cdata_t* cdata, size_t, size_t, size_t, void*, void*,
                                    hid_t) {
  if (cdata->command != H5T_CONV_INIT) return 0;  // converting is leaving the bytes; freeing has nothing to do
  if (H5Tget_class(src) != H5T_STRING || H5Tis_variable_str(src) <= 0) return -1;
  if (H5Tget_class(dst) != H5T_OPAQUE || H5Tget_size(dst) != kRawReferenceSize) return -1;
  char* tag = H5Tget_tag(dst);
  const bool ours = tag && std::strcmp(tag, kRawReferenceTag) == 0;
  H5free_memory(tag);
  if (!ours || H5Tget_size(src) != kRawReferenceSize) return -1;  // 8-byte addresses only
  cdata->need_bkg = H5T_BKG_NO;
  return 0;
}

hid_t RawReferenceType() {
  static hid_t type = -1;
  static std::once_flag once;
  std::call_once(once, [] {
    type = H5Tcreate(H5T_OPAQUE, kRawReferenceSize);
    H5Tset_tag(type, kRawReferenceTag);
    const hid_t vlen = H5Tcopy(H5T_C_S1);
    H5Tset_size(vlen, H5T_VARIABLE);
    H5Tregister(H5T_PERS_SOFT, "grasptune_raw_vlen_reference", vlen, type, KeepRawReferences);
    H5Tclose(vlen);
  });
  return type;
}

uint64_t UserblockSize(hid_t obj, const std::string& path) {
  Handle file = Check(H5Iget_file_id(obj), H5Fclose, "find the file of an attribute", path);
  Handle plist = Check(H5Fget_create_plist(file.get()), H5Pclose, "read the file creation properties", path);
  hsize_t size = 0;
  CheckStatus(H5Pget_userblock(plist.get(), &size), "read the user block size", path);
  return size;
}

// The strings of a variable-length string attribute, each taken from the
// global heap object its reference names (CheckGlobalHeaps' copy), cut at
// the first NUL as libhdf5 would. A reference to an object that is not
// there, or a length other than the object's, is refused.
std::vector<std::string> ReadReferencedStrings(hid_t attr, hssize_t n, const GlobalHeaps& heaps,
                                               const std::string& name, const std::string& path) {
  std::vector<unsigned char> raw(size_t(n) * kRawReferenceSize);
  CheckStatus(H5Aread(attr, RawReferenceType(), raw.data()), "read the references of attribute '" + name + "'", path);
  const uint64_t base = UserblockSize(attr, path);
  std::vector<std::string> out;
  out.reserve(size_t(n));
  for (hssize_t i = 0; i < n; ++i) {
    const unsigned char* p = raw.data() + size_t(i) * kRawReferenceSize;
    uint32_t length = 0, index = 0;
    uint64_t address = 0;
    std::memcpy(&length, p, 4);  // little-endian in the file, as on every host grasptune builds for
    std::memcpy(&address, p + 4, 8);
    std::memcpy(&index, p + 12, 4);
    if (address == 0 || length == 0) {  // a null or empty string
      out.emplace_back();
      continue;
    }
    const auto object = heaps.objects.find({base + address, index});
    if (index == 0 || object == heaps.objects.end())
      Fail("data set file '{}': attribute '{}' string {} refers to global heap object {} at offset {}, which is not "
           "there (the strings of this file are damaged)",
           path, name, i, index, base + address);
    if (length != object->second.size())  // libhdf5 stores a string's bytes as an object of exactly that size
      Fail("data set file '{}': attribute '{}' string {} has length {} but its global heap object holds {} bytes "
           "(the strings of this file are damaged)",
           path, name, i, length, object->second.size());
    const std::string& bytes = object->second;
    out.emplace_back(bytes.data(), strnlen(bytes.data(), length));
  }
  return out;
}

std::vector<std::string> ReadStrings(hid_t attr, const std::string& name, const std::string& path,
                                     const GlobalHeaps& heaps) {
  Handle ftype = Check(H5Aget_type(attr), H5Tclose, "read attribute type", path);
  if (H5Tget_class(ftype.get()) != H5T_STRING)
    Fail("data set file '{}': attribute '{}' is not a string", path, name);
  Handle space = Check(H5Aget_space(attr), H5Sclose, "read attribute space", path);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) Fail("data set file '{}': cannot read attribute '{}'", path, name);
  std::vector<std::string> out;
  if (n > (1 << 20)) Fail("data set file '{}': attribute '{}' holds {} strings", path, name, n);
  if (H5Tis_variable_str(ftype.get()) > 0) {
    out = ReadReferencedStrings(attr, n, heaps, name, path);
  } else {
    const size_t len = H5Tget_size(ftype.get());
    std::vector<char> buf(len * size_t(n));
    CheckStatus(H5Aread(attr, ftype.get(), buf.data()), "read attribute '" + name + "'", path);
    for (hssize_t i = 0; i < n; ++i) {
      const char* p = buf.data() + size_t(i) * len;
      out.emplace_back(p, strnlen(p, len));
    }
  }
  return out;
}
}  // namespace

GlobalHeaps CheckGlobalHeaps(const std::string& path) {
  GlobalHeaps heaps;
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) Fail("HDF5 file '{}': cannot open it to check its global heap", path);
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    ::close(fd);
    Fail("HDF5 file '{}': cannot read its size", path);
  }
  const size_t size = size_t(st.st_size);
  if (size == 0) {
    ::close(fd);
    return heaps;
  }
  void* map = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (map == MAP_FAILED) Fail("HDF5 file '{}': cannot map it to check its global heap", path);
  struct Unmap {
    void* p;
    size_t n;
    ~Unmap() { ::munmap(p, n); }
  } unmap{map, size};
  const auto* bytes = static_cast<const unsigned char*>(map);
  auto u16 = [&](size_t at) { return uint64_t(bytes[at]) | uint64_t(bytes[at + 1]) << 8; };
  auto u64 = [&](size_t at) {
    uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = v << 8 | bytes[at + size_t(i)];
    return v;
  };
  // Collection: "GCOL", version 1, 3 reserved bytes, u64 size of the whole
  // collection, then objects: u16 index (0: the free space, the last one),
  // u16 reference count, 4 reserved bytes, u64 size, the data padded to 8.
  constexpr size_t kHeader = 16, kObjectHeader = 16;
  static const unsigned char kSignature[8] = {'G', 'C', 'O', 'L', 1, 0, 0, 0};
  size_t at = 0;
  while (at + kHeader <= size) {
    const void* hit = ::memmem(bytes + at, size - at, kSignature, sizeof kSignature);
    if (!hit) break;
    const size_t start = size_t(static_cast<const unsigned char*>(hit) - bytes);
    if (start + kHeader > size) Fail("HDF5 file '{}': global heap collection at offset {} is cut off", path, start);
    const uint64_t length = u64(start + 8);
    if (length < kHeader || length > size - start)
      Fail("HDF5 file '{}': global heap collection at offset {} claims {} bytes, beyond the file's end ({} bytes)",
           path, start, length, size);
    // The walk libhdf5 makes when it loads the collection: every object
    // advances by its header and its data padded to 8, the free space
    // (index 0) by its size, which counts its own header; the walk goes on
    // after the free space, and a tail shorter than a header is free space.
    // An object reaching past the collection, or a step shorter than a
    // header (a zero-size free space would stop the walk from advancing:
    // libhdf5 then loops forever), is refused.
    const size_t end = start + size_t(length);
    heaps.collection_size[start] = length;
    size_t p = start + kHeader;
    while (p + kObjectHeader <= end) {
      const uint64_t index = u16(p), object = u64(p + 8);
      const uint64_t room = end - p;
      const uint64_t step = index == 0 ? object : (object > room ? room + 1 : kObjectHeader + (object + 7) / 8 * 8);
      if (step > room)
        Fail("HDF5 file '{}': global heap object {} at offset {} claims {} bytes, beyond its collection "
             "(the strings of this file are damaged)",
             path, index, p, object);
      if (step < kObjectHeader)
        Fail("HDF5 file '{}': global heap free space at offset {} of {} bytes, shorter than its own header "
             "(the strings of this file are damaged)",
             path, p, object);
      if (index != 0)
        heaps.objects[{start, uint32_t(index)}].assign(reinterpret_cast<const char*>(bytes + p + kObjectHeader),
                                                       size_t(object));
      p += size_t(step);
    }
    at = start + 1;
  }
  return heaps;
}

std::string ReadStringAttribute(hid_t obj, const std::string& name, const std::string& path,
                                const GlobalHeaps& heaps) {
  Handle attr = OpenAttribute(obj, name, path);
  auto v = ReadStrings(attr.get(), name, path, heaps);
  if (v.size() != 1) Fail("data set file '{}': attribute '{}' is not a single string", path, name);
  return v[0];
}

std::vector<std::string> ReadStringArrayAttribute(hid_t obj, const std::string& name, const std::string& path,
                                                  const GlobalHeaps& heaps) {
  Handle attr = OpenAttribute(obj, name, path);
  return ReadStrings(attr.get(), name, path, heaps);
}

uint64_t ReadU64Attribute(hid_t obj, const std::string& name, const std::string& path) {
  Handle attr = OpenAttribute(obj, name, path);
  Handle space = Check(H5Aget_space(attr.get()), H5Sclose, "read attribute space", path);
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    Fail("data set file '{}': attribute '{}' is not a single number", path, name);
  uint64_t v = 0;
  CheckStatus(H5Aread(attr.get(), H5T_NATIVE_UINT64, &v), "read attribute '" + name + "'", path);
  return v;
}

}  // namespace grasptune::h5
