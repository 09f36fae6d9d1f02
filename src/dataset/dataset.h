#pragma once
// A data set of rendered grasping-action frames with exact joint angles, and
// its HDF5 file (readable by h5py and MATLAB without grasptune):
//   images uint8 [N,H,W]; joints float32 [N,16] (degrees); grasp_class int32 [N];
//   view_azimuth_deg, view_elevation_deg float32 [N]; action int32 [N] (index
//   within its class); frame int32 [N]. Per action (A rows, when stored):
//   object_grasp_class, object_action, object_shape int32 [A]; object_size_mm,
//   object_length_mm float32 [A]; object_center_mm, object_axis float32 [A,3].
//   Root attributes: joint_names, class_names, object_shape_names,
//   generator_options (JSON), seed, grasptune_version.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "pose/angles.h"

namespace grasptune {

// The object grasped in one action, in the armature frame of the rest hand
// (the frame the joint angles pose the hand in), millimetres.
struct ActionObject {
  int32_t grasp_class = 0, action = 0;  // which action (as in the per-frame labels)
  int32_t shape = 0;                    // index into Dataset::object_shape_names
  float size_mm = 0;                    // sphere or cylinder diameter
  float length_mm = 0;                  // cylinder length; 0 for a sphere
  std::array<float, 3> center_mm{0, 0, 0};
  std::array<float, 3> axis{0, 0, 1};   // cylinder axis (unit); any unit vector for a sphere
  bool operator==(const ActionObject&) const = default;
};

struct Dataset {
  int width = 0, height = 0;
  std::vector<uint8_t> images;  // N * height * width
  std::vector<float> joints;    // N * 16
  std::vector<int32_t> grasp_class, action, frame;
  std::vector<float> view_azimuth_deg, view_elevation_deg;
  std::vector<std::string> class_names, joint_names;
  // One entry per action, class-major. Empty for files written before
  // grasptune stored objects (they still load).
  std::vector<ActionObject> objects;
  std::vector<std::string> object_shape_names;  // {"sphere", "cylinder"} when objects are stored
  // The object of (class, action), or null when the file has none for it.
  const ActionObject* FindObject(int32_t grasp_class, int32_t action) const;
  std::string generator_options_json = "{}";
  uint64_t seed = 0;
  std::string version;

  size_t size() const { return grasp_class.size(); }
  size_t pixels_per_image() const { return size_t(width) * height; }
  const uint8_t* image(size_t i) const { return images.data() + i * pixels_per_image(); }
  JointAngles angles(size_t i) const;
  void Reserve(size_t n);
  // Throws Error if the arrays disagree in length (names `source`).
  void Validate(const std::string& source) const;
};

// Atomic: written to a temporary name, renamed when complete.
void WriteDataset(const std::filesystem::path& path, const Dataset& data);
// Throws Error naming the file and the missing or malformed dataset. The
// file is first read by the helper program grasptune-isolated-read
// (util/isolated_call.h), so that a file that crashes libhdf5 is an error
// here; if the helper cannot be found or started, that is an error too
// (GRASPTUNE_NO_ISOLATION=1 reads in this process only).
Dataset ReadDataset(const std::filesystem::path& path);
// The read itself, in this process: what the helper program runs.
Dataset ReadDatasetInThisProcess(const std::filesystem::path& path);
// The helper program's name.
inline constexpr const char* kIsolatedReadProgram = "grasptune-isolated-read";

}  // namespace grasptune
