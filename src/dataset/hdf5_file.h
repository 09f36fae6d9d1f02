#pragma once
// Thin RAII wrappers over the HDF5 C API, private to the data set reader and
// writer. Every failure throws Error naming the file (and dataset), because the
// HDF5 error stack is silenced: its own printout would not name our input.
#include <hdf5.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace grasptune::h5 {

// Owns one hid_t and closes it with the matching H5*close function.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  ~Handle() { Reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      Reset();
      id_ = o.id_;
      close_ = o.close_;
      o.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void Reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = H5I_INVALID_HID;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

// Turns HDF5's automatic stderr printing off once per process.
void SilenceErrors();

// ---- writing ----
// Creates a dataset of `dims` with `mem_type` data; `chunk` (same rank) enables
// chunking + deflate at `gzip_level` when non-empty. Timestamps are off so that
// identical data give identical bytes.
void WriteArray(hid_t file, const std::string& name, hid_t file_type, hid_t mem_type,
                const std::vector<hsize_t>& dims, const void* data,
                const std::vector<hsize_t>& chunk, int gzip_level, const std::string& path);
// Writes chunk-compressed uint8 images [n, h, w] in chunks of `chunk_images`,
// compressing the chunks on several threads (deflate is the slow part of
// writing) and handing HDF5 the finished chunks.
void WriteImages(hid_t file, const std::string& name, const uint8_t* data, hsize_t n, hsize_t h,
                 hsize_t w, hsize_t chunk_images, int gzip_level, const std::string& path);
void WriteStringAttribute(hid_t obj, const std::string& name, const std::string& value,
                          const std::string& path);
void WriteStringArrayAttribute(hid_t obj, const std::string& name,
                               const std::vector<std::string>& values, const std::string& path);
void WriteU64Attribute(hid_t obj, const std::string& name, uint64_t value, const std::string& path);
void WriteI32Attribute(hid_t obj, const std::string& name, int32_t value, const std::string& path);

// ---- reading ----
bool Exists(hid_t file, const std::string& name);
// Dimensions of dataset `name`; throws naming path and dataset if absent.
std::vector<hsize_t> Dims(hid_t file, const std::string& name, const std::string& path);
// Reads the whole dataset converted to `mem_type` into `out` (sized by caller).
void ReadArray(hid_t file, const std::string& name, hid_t mem_type, void* out,
               const std::string& path);
// What ReadArray reads with, for an open dataset `ds` of the file at `path`:
// never H5Dread, whose trust in the sizes a file states fuzzing broke. libhdf5
// parses the metadata and hands back the stored bytes (contiguous: read from
// the file at the dataset's offset; chunked: H5Dread_chunk), which are
// inflated, unshuffled and placed here against sizes computed here. Plain
// integers and IEEE floats only; deflate and shuffle the only filters;
// compact storage is refused. Errors name the file and the dataset.
void ReadElements(hid_t ds, hid_t mem_type, void* out, const std::string& name, const std::string& path);
// Reads uint8 images [n, h, w] into `out` (n*h*w bytes). Chunks stored with
// deflate alone are inflated on several threads; any other layout goes
// through HDF5's own (single-threaded) pipeline.
void ReadImages(hid_t file, const std::string& name, uint8_t* out, const std::string& path);
bool HasAttribute(hid_t obj, const std::string& name);
// Variable-length strings live in the file's global heap collections, and
// libhdf5 1.10 trusts what the file says of them: a crafted object size
// overruns its buffers, a zero-size free space hangs its walk of the
// collection, and a reference to an object that is not there is read anyway
// (all inside H5Aread). So libhdf5 never follows a string reference here:
// CheckGlobalHeaps walks every collection of the file at `path` (found by its
// "GCOL" signature) as libhdf5 would, refuses one that leaves its own bounds
// or the file's, and returns a copy of every object's bytes; the string
// readers read an attribute's references raw and take each string from that
// table. Errors name the file.
struct GlobalHeaps {
  std::map<uint64_t, uint64_t> collection_size;                  // file offset -> bytes
  std::map<std::pair<uint64_t, uint32_t>, std::string> objects;  // (offset, index) -> the object's bytes
};
GlobalHeaps CheckGlobalHeaps(const std::string& path);
std::string ReadStringAttribute(hid_t obj, const std::string& name, const std::string& path,
                                const GlobalHeaps& heaps);
std::vector<std::string> ReadStringArrayAttribute(hid_t obj, const std::string& name, const std::string& path,
                                                  const GlobalHeaps& heaps);
uint64_t ReadU64Attribute(hid_t obj, const std::string& name, const std::string& path);

}  // namespace grasptune::h5
