// HDF5 layout of a Dataset (see dataset.h). Images are chunked (64 frames) and
// deflated at level 1: mostly-black hand images shrink about tenfold at a cost
// that the parallel chunk compression keeps far below the generation time.
#include <cmath>
#include <filesystem>

#include "dataset/dataset.h"
#include "dataset/hdf5_file.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/isolated_call.h"

namespace grasptune {
namespace fs = std::filesystem;

namespace {
constexpr hsize_t kChunkImages = 64;
constexpr int kGzipLevel = 1;
constexpr hsize_t kLabelChunk = 4096;

// Labels are tiny; chunk them only when long enough for deflate to help.
std::vector<hsize_t> LabelChunk(hsize_t n, hsize_t columns = 0) {
  if (n < kLabelChunk) return {};
  if (columns) return {kLabelChunk, columns};
  return {kLabelChunk};
}
}  // namespace

void WriteDataset(const fs::path& path, const Dataset& data) {
  const std::string name = path.string();
  data.Validate(name);
  if (data.size() == 0) Fail("refusing to write '{}': the data set has no frames", name);
  CheckWritable(path, "data set file");
  h5::SilenceErrors();
  AtomicFile out(path);
  {
    const std::string tmp = out.temp_path().string();
    h5::Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
    h5::Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT), H5Fclose);
    if (!file.valid()) Fail("cannot create data set file '{}'", tmp);
    const hid_t f = file.get();
    const hsize_t n = data.size();
    h5::WriteImages(f, "images", data.images.data(), n, data.height, data.width, kChunkImages,
                    kGzipLevel, name);
    h5::WriteArray(f, "joints", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {n, hsize_t(kNumAngles)},
                   data.joints.data(), LabelChunk(n, kNumAngles), kGzipLevel, name);
    auto ints = [&](const char* key, const std::vector<int32_t>& v) {
      h5::WriteArray(f, key, H5T_STD_I32LE, H5T_NATIVE_INT32, {n}, v.data(), LabelChunk(n),
                     kGzipLevel, name);
    };
    auto floats = [&](const char* key, const std::vector<float>& v) {
      h5::WriteArray(f, key, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {n}, v.data(), LabelChunk(n),
                     kGzipLevel, name);
    };
    ints("grasp_class", data.grasp_class);
    floats("view_azimuth_deg", data.view_azimuth_deg);
    floats("view_elevation_deg", data.view_elevation_deg);
    ints("action", data.action);
    ints("frame", data.frame);
    if (!data.objects.empty()) {
      // Per action: the grasped object (see dataset.h).
      const hsize_t na = data.objects.size();
      std::vector<int32_t> cls(na), act(na), shape(na);
      std::vector<float> size(na), length(na), center(3 * na), axis(3 * na);
      for (hsize_t k = 0; k < na; ++k) {
        const ActionObject& o = data.objects[k];
        cls[k] = o.grasp_class, act[k] = o.action, shape[k] = o.shape;
        size[k] = o.size_mm, length[k] = o.length_mm;
        for (int j = 0; j < 3; ++j) center[3 * k + j] = o.center_mm[j], axis[3 * k + j] = o.axis[j];
      }
      auto per_action = [&](const char* key, hid_t ft, hid_t mt, hsize_t cols, const void* v) {
        std::vector<hsize_t> dims{na};
        if (cols) dims.push_back(cols);
        h5::WriteArray(f, key, ft, mt, dims, v, {}, 0, name);
      };
      per_action("object_grasp_class", H5T_STD_I32LE, H5T_NATIVE_INT32, 0, cls.data());
      per_action("object_action", H5T_STD_I32LE, H5T_NATIVE_INT32, 0, act.data());
      per_action("object_shape", H5T_STD_I32LE, H5T_NATIVE_INT32, 0, shape.data());
      per_action("object_size_mm", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, 0, size.data());
      per_action("object_length_mm", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, 0, length.data());
      per_action("object_center_mm", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, 3, center.data());
      per_action("object_axis", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, 3, axis.data());
      h5::WriteStringArrayAttribute(f, "object_shape_names", data.object_shape_names, name);
    }
    h5::WriteStringArrayAttribute(f, "joint_names", data.joint_names, name);
    h5::WriteStringArrayAttribute(f, "class_names", data.class_names, name);
    h5::WriteStringAttribute(f, "generator_options", data.generator_options_json, name);
    h5::WriteU64Attribute(f, "seed", data.seed, name);
    h5::WriteStringAttribute(f, "grasptune_version", data.version, name);
    h5::WriteI32Attribute(f, "width", data.width, name);
    h5::WriteI32Attribute(f, "height", data.height, name);
    if (H5Fflush(f, H5F_SCOPE_GLOBAL) < 0) Fail("cannot write data set file '{}'", tmp);
    file.Reset();
  }
  out.Commit();
}

Dataset ReadDatasetInThisProcess(const fs::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!fs::exists(path, ec)) Fail("data set file '{}' does not exist", name);
  if (fs::is_directory(path, ec)) Fail("data set file '{}' is a directory", name);
  h5::SilenceErrors();
  if (H5Fis_hdf5(name.c_str()) <= 0) Fail("data set file '{}' is not an HDF5 file", name);
  const h5::GlobalHeaps heaps = h5::CheckGlobalHeaps(name);  // before libhdf5 reads any string attribute
  h5::Handle file(H5Fopen(name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) Fail("cannot open data set file '{}' (damaged HDF5 file?)", name);
  const hid_t f = file.get();

  Dataset d;
  const auto image_dims = h5::Dims(f, "images", name);
  if (image_dims.size() != 3 || image_dims[1] == 0 || image_dims[2] == 0)
    Fail("data set file '{}': dataset 'images' must have shape [N,H,W]", name);
  const size_t n = image_dims[0];
  d.height = static_cast<int>(image_dims[1]);
  d.width = static_cast<int>(image_dims[2]);
  auto expect = [&](const char* key, std::vector<hsize_t> want) {
    auto have = h5::Dims(f, key, name);
    if (have != want) {
      std::string shape;
      for (auto v : have) {
        if (!shape.empty()) shape += ',';
        shape += std::to_string(v);
      }
      Fail("data set file '{}': dataset '{}' has shape [{}], expected [{}{}]", name, key, shape,
           n, want.size() == 2 ? ",16" : "");
    }
  };
  expect("joints", {n, hsize_t(kNumAngles)});
  for (const char* key :
       {"grasp_class", "view_azimuth_deg", "view_elevation_deg", "action", "frame"})
    expect(key, {n});

  // Every stored byte expands at most 1032-fold under deflate (and chunks
  // never written are refused), so a shape claiming more than that is damaged;
  // checked before the arrays are allocated.
  // (From the shape itself: an int of Dataset's width or height could wrap.)
  const double claimed = double(n) * (double(image_dims[1]) * double(image_dims[2]) + (kNumAngles + 5) * 4.0);
  const double file_bytes = double(fs::file_size(path, ec));
  if (claimed > 1100.0 * file_bytes + 65536.0)
    Fail("data set file '{}' claims {} frames of {}x{} pixels, more than a file of {} bytes can hold (damaged file?)",
         name, n, image_dims[2], image_dims[1], file_bytes);
  // A side beyond this is damage (and would not fit Dataset's int width and
  // height), even in a file of no frames.
  constexpr hsize_t kMaxSide = hsize_t(1) << 16;
  if (image_dims[1] > kMaxSide || image_dims[2] > kMaxSide)
    Fail("data set file '{}': dataset 'images' claims frames of {}x{} pixels, more than {} on a side (damaged file?)",
         name, image_dims[2], image_dims[1], kMaxSide);
  d.images.resize(n * d.pixels_per_image());
  d.joints.resize(n * kNumAngles);
  d.grasp_class.resize(n);
  d.action.resize(n);
  d.frame.resize(n);
  d.view_azimuth_deg.resize(n);
  d.view_elevation_deg.resize(n);
  h5::ReadImages(f, "images", d.images.data(), name);
  h5::ReadArray(f, "joints", H5T_NATIVE_FLOAT, d.joints.data(), name);
  h5::ReadArray(f, "grasp_class", H5T_NATIVE_INT32, d.grasp_class.data(), name);
  h5::ReadArray(f, "view_azimuth_deg", H5T_NATIVE_FLOAT, d.view_azimuth_deg.data(), name);
  h5::ReadArray(f, "view_elevation_deg", H5T_NATIVE_FLOAT, d.view_elevation_deg.data(), name);
  h5::ReadArray(f, "action", H5T_NATIVE_INT32, d.action.data(), name);
  h5::ReadArray(f, "frame", H5T_NATIVE_INT32, d.frame.data(), name);

  // Objects: all seven datasets or none (files from before grasptune stored
  // them load without objects).
  const char* object_keys[] = {"object_grasp_class", "object_action", "object_shape", "object_size_mm",
                               "object_length_mm", "object_center_mm", "object_axis"};
  int present = 0;
  for (const char* key : object_keys) present += h5::Exists(f, key) ? 1 : 0;
  if (present != 0 && present != 7)
    Fail("data set file '{}': has {} of the 7 object_* datasets; a file holds all of them or none", name,
         present);
  if (present == 7) {
    const auto od = h5::Dims(f, "object_grasp_class", name);
    if (od.size() != 1) Fail("data set file '{}': dataset 'object_grasp_class' must have shape [A]", name);
    const hsize_t na = od[0];
    for (const char* key : object_keys) {
      const bool vec = std::string(key) == "object_center_mm" || std::string(key) == "object_axis";
      const std::vector<hsize_t> want = vec ? std::vector<hsize_t>{na, 3} : std::vector<hsize_t>{na};
      if (h5::Dims(f, key, name) != want)
        Fail("data set file '{}': dataset '{}' must have shape [{}{}] like object_grasp_class", name, key, na,
             vec ? ",3" : "");
    }
    std::vector<int32_t> cls(na), act(na), shape(na);
    std::vector<float> size(na), length(na), center(3 * na), axis(3 * na);
    h5::ReadArray(f, "object_grasp_class", H5T_NATIVE_INT32, cls.data(), name);
    h5::ReadArray(f, "object_action", H5T_NATIVE_INT32, act.data(), name);
    h5::ReadArray(f, "object_shape", H5T_NATIVE_INT32, shape.data(), name);
    h5::ReadArray(f, "object_size_mm", H5T_NATIVE_FLOAT, size.data(), name);
    h5::ReadArray(f, "object_length_mm", H5T_NATIVE_FLOAT, length.data(), name);
    h5::ReadArray(f, "object_center_mm", H5T_NATIVE_FLOAT, center.data(), name);
    h5::ReadArray(f, "object_axis", H5T_NATIVE_FLOAT, axis.data(), name);
    d.objects.resize(na);
    for (hsize_t k = 0; k < na; ++k) {
      ActionObject& o = d.objects[k];
      o.grasp_class = cls[k], o.action = act[k], o.shape = shape[k];
      o.size_mm = size[k], o.length_mm = length[k];
      for (int j = 0; j < 3; ++j) o.center_mm[j] = center[3 * k + j], o.axis[j] = axis[3 * k + j];
    }
    if (!h5::HasAttribute(f, "object_shape_names"))
      Fail("data set file '{}': object datasets without the 'object_shape_names' attribute", name);
    d.object_shape_names = h5::ReadStringArrayAttribute(f, "object_shape_names", name, heaps);
  }
  d.joint_names = h5::ReadStringArrayAttribute(f, "joint_names", name, heaps);
  d.class_names = h5::ReadStringArrayAttribute(f, "class_names", name, heaps);
  if (h5::HasAttribute(f, "generator_options"))
    d.generator_options_json = h5::ReadStringAttribute(f, "generator_options", name, heaps);
  if (h5::HasAttribute(f, "seed")) d.seed = h5::ReadU64Attribute(f, "seed", name);
  if (h5::HasAttribute(f, "grasptune_version"))
    d.version = h5::ReadStringAttribute(f, "grasptune_version", name, heaps);
  d.Validate(name);
  return d;
}

Dataset ReadDataset(const fs::path& path) {
  // libhdf5 1.10 can crash on a damaged file (fuzzing found overruns in its
  // object header, heap and raw data code); the read is tried in a helper
  // process first, so such a file is an error here, not a crash.
  const std::string name = path.string();
  std::error_code ec;
  if (!fs::exists(path, ec)) Fail("data set file '{}' does not exist", name);
  if (!IsolationSwitchedOff()) {
    IsolatedRun run;
    run.what = "data set file '" + name + "'";
    run.program = FindHelperProgram(kIsolatedReadProgram);
    run.args = {"dataset", fs::absolute(path, ec).string()};
    run.crash_message = "the HDF5 library crashed reading it, the file is damaged";
    // A minute plus a second for every 4 MB of file: the helper inflates
    // every image (a file is about a tenth of its pixels), far faster than
    // that even on a busy core; only a hung or looping read takes so long.
    const double bytes = double(fs::file_size(path, ec));
    run.timeout_s = std::ceil(60.0 + (ec ? 0.0 : bytes / 4e6));
    RunIsolated(run);
  }
  return ReadDatasetInThisProcess(path);
}

}  // namespace grasptune
