#include "dataset/dataset.h"

#include <cmath>

#include "util/error.h"

namespace grasptune {

JointAngles Dataset::angles(size_t i) const {
  GT_CHECK(i < size());
  JointAngles a;
  for (int k = 0; k < kNumAngles; ++k) a[k] = joints[i * kNumAngles + k];
  return a;
}

void Dataset::Reserve(size_t n) {
  images.reserve(n * pixels_per_image());
  joints.reserve(n * kNumAngles);
  grasp_class.reserve(n);
  action.reserve(n);
  frame.reserve(n);
  view_azimuth_deg.reserve(n);
  view_elevation_deg.reserve(n);
}

const ActionObject* Dataset::FindObject(int32_t c, int32_t a) const {
  for (const ActionObject& o : objects)
    if (o.grasp_class == c && o.action == a) return &o;
  return nullptr;
}

void Dataset::Validate(const std::string& source) const {
  const size_t n = size();
  auto check_length = [&](const char* name, size_t have, size_t want) {
    if (have != want)
      Fail("data set '{}': '{}' has {} values, expected {} for {} frames", source, name, have,
           want, n);
  };
  if (width <= 0 || height <= 0)
    Fail("data set '{}': image size {}x{} is not positive", source, width, height);
  check_length("images", images.size(), n * pixels_per_image());
  check_length("joints", joints.size(), n * kNumAngles);
  check_length("action", action.size(), n);
  check_length("frame", frame.size(), n);
  check_length("view_azimuth_deg", view_azimuth_deg.size(), n);
  check_length("view_elevation_deg", view_elevation_deg.size(), n);
  if (joint_names.size() != size_t(kNumAngles))
    Fail("data set '{}': {} joint names, expected {}", source, joint_names.size(), kNumAngles);
  for (size_t i = 0; i < n; ++i) {
    if (grasp_class[i] < 0 || size_t(grasp_class[i]) >= class_names.size())
      Fail("data set '{}': frame {} has grasp_class {}, but there are {} class names", source, i,
           grasp_class[i], class_names.size());
    if (action[i] < 0 || frame[i] < 0)
      Fail("data set '{}': frame {} has a negative action or frame index", source, i);
  }
  for (size_t k = 0; k < objects.size(); ++k) {
    const ActionObject& o = objects[k];
    if (o.grasp_class < 0 || size_t(o.grasp_class) >= class_names.size() || o.action < 0)
      Fail("data set '{}': object {} names grasp_class {} action {}, which does not exist", source, k,
           o.grasp_class, o.action);
    if (o.shape < 0 || size_t(o.shape) >= object_shape_names.size())
      Fail("data set '{}': object {} has shape {}, but there are {} shape names", source, k, o.shape,
           object_shape_names.size());
    bool finite = std::isfinite(o.size_mm) && std::isfinite(o.length_mm) && o.size_mm > 0 && o.length_mm >= 0;
    for (int j = 0; j < 3; ++j) finite = finite && std::isfinite(o.center_mm[j]) && std::isfinite(o.axis[j]);
    if (!finite)
      Fail("data set '{}': object {} has a non-finite or non-positive size, length, centre or axis", source, k);
  }
  for (size_t i = 0; i < joints.size(); ++i)
    if (!std::isfinite(joints[i]))
      Fail("data set '{}': joint angle {} of frame {} is not finite", source, i % kNumAngles,
           i / kNumAngles);
}

}  // namespace grasptune
