// Where each class's object sits relative to the hand, with the per-action
// scatter of a person who never places the hand exactly the same way.
#include <algorithm>
#include <cmath>
#include <limits>

#include "grasp/action.h"
#include "grasp/sampling.h"
#include "util/error.h"

namespace grasptune {
namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = M_PI / 180;

// Smallest signed distance of `ids` (posed at `a`) to `obj`.
double Clearance(const HandModel& hand, const JointAngles& a, const std::vector<int>& ids, const GraspObject& obj) {
  Eigen::Matrix3Xf p;
  hand.PoseVertices(a, ids, p);
  double d = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < p.cols(); ++i) d = std::min(d, obj.SignedDistance(p.col(i).cast<double>()));
  return d;
}

// Slides the object from its centre (inside the hand) along `dir` until the
// skin `ids` first clears it by `gap`: the object then rests against the
// hand, on the side `dir` points to.
void SlideToGap(const HandModel& hand, const JointAngles& a, const std::vector<int>& ids, const Eigen::Vector3d& dir,
                double gap, GraspObject& obj) {
  const Eigen::Vector3d c0 = obj.center;
  auto clear_at = [&](double t) {
    obj.center = c0 + t * dir;
    return Clearance(hand, a, ids, obj) >= gap;
  };
  constexpr double kStep = 1e-3, kMax = 0.25;  // metres; the hand is far smaller
  double lo = 0, hi = kStep;
  while (!clear_at(hi)) {
    lo = hi;
    hi += kStep;
    GT_CHECK(hi < kMax);
  }
  for (int k = 0; k < 30; ++k) {
    const double mid = 0.5 * (lo + hi);
    (clear_at(mid) ? hi : lo) = mid;
  }
  obj.center = c0 + hi * dir;
}

Eigen::Vector3d Rotated(const Eigen::Vector3d& v, const Eigen::Vector3d& about, double deg) {
  return Eigen::AngleAxisd(deg * kDeg, about.normalized()) * v;
}

// All vertices except those skinned mainly to the thumb, which backs off by
// itself if its preshape starts inside the object. (The web between thumb and
// index moves with both and must stay clear.)
std::vector<int> AllButThumb(const HandModel& hand) {
  const std::vector<int>& thumb = hand.DigitVertices(Digit::kThumb);
  std::vector<int> ids;
  for (int v = 0; v < hand.bind_mesh().num_vertices(); ++v)
    if (!std::binary_search(thumb.begin(), thumb.end(), v)) ids.push_back(v);
  return ids;
}

std::vector<int> AllVertices(const HandModel& hand) {
  std::vector<int> ids(hand.bind_mesh().num_vertices());
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = int(i);
  return ids;
}

}  // namespace

void HandAxes(const HandModel& hand, Eigen::Vector3d& normal, Eigen::Vector3d& fingers, Eigen::Vector3d& across) {
  const auto rest = hand.JointTransforms(JointAngles::Zero());
  normal = hand.palm_normal().cast<double>();
  fingers = hand.finger_axis().cast<double>();
  const Eigen::Vector3d radial = (rest[hand.JointIndex("index-finger-phalanx-proximal")].translation() -
                                  rest[hand.JointIndex("pinky-finger-phalanx-proximal")].translation())
                                     .cast<double>();
  across = normal.cross(fingers);
  if (across.dot(radial) < 0) across = -across;
}

GraspObject NominalObject(const HandModel& hand, const GraspClass& grasp) {
  if (grasp.min_size_mm != grasp.max_size_mm || grasp.placement == Placement::kIndexSide)
    Fail("grasp class {} has no nominal object (not a paper-protocol class)", grasp.name);
  Eigen::Vector3d n, f, across;
  HandAxes(hand, n, f, across);
  GraspObject obj;
  obj.shape = grasp.shape;
  obj.radius = 0.5 * grasp.min_size_mm * kMm;
  obj.half_length = 0.5 * grasp.cylinder_length_mm * kMm;
  obj.axis = (Eigen::AngleAxisd(grasp.object_axis_deg[0] * kDeg, n) *
              Eigen::AngleAxisd(grasp.object_axis_deg[1] * kDeg, f) * across)
                 .normalized();
  const double* o = grasp.object_offset_mm;
  obj.center = hand.palm_center().cast<double>() + kMm * (o[0] * n + o[1] * f + o[2] * across);
  return obj;
}

GraspObject PlaceObjectPaper(const HandModel& hand, const GraspClass& grasp, const TrialScatter& scatter,
                             std::mt19937_64& rng) {
  GraspObject obj = NominalObject(hand, grasp);
  Eigen::Vector3d n, f, across;
  HandAxes(hand, n, f, across);
  // Fixed draw order: normal, fingers, across.
  const double dn = Normal(rng, scatter.placement_mm), df = Normal(rng, scatter.placement_mm),
               da = Normal(rng, scatter.placement_mm);
  obj.center += kMm * (dn * n + df * f + da * across);
  if (grasp.placement == Placement::kPalm) {
    // Held against the palm: from its offset (inside the hand, whatever
    // the normal draw) the object slides out along the palm normal until
    // it rests on the open hand.
    obj.center -= kMm * dn * n;
    SlideToGap(hand, grasp.open, AllVertices(hand), n, 0.5 * kMm, obj);
  }
  return obj;
}

std::vector<int> PalmSkinVertices(const HandModel& hand) {
  std::vector<char> digit(hand.bind_mesh().num_vertices(), 0);
  for (int d = 0; d < kNumDigits; ++d)
    for (int v : hand.DigitVertices(Digit(d))) digit[v] = 1;
  std::vector<int> ids;
  for (int v = 0; v < int(digit.size()); ++v)
    if (!digit[v]) ids.push_back(v);
  return ids;
}

double PalmGapMm(const HandModel& hand, const JointAngles& angles, const GraspObject& object) {
  return Clearance(hand, angles, PalmSkinVertices(hand), object) / kMm;
}

JointAngles ThumbTucked(const JointAngles& a) {
  JointAngles t = a;
  for (int i : {kThumbCmcFlex, kThumbCmcAbd, kThumbMcp, kThumbIp}) t[i] = AngleLimits()[i].lo;
  return t;
}

GraspObject PlaceObject(const HandModel& hand, const GraspClass& grasp, const JointAngles& open, double diameter_m,
                        std::mt19937_64& rng) {
  GraspObject obj;
  obj.shape = grasp.shape;
  obj.radius = 0.5 * diameter_m;
  obj.half_length = 0.5 * grasp.cylinder_length_mm * kMm;
  const auto rest = hand.JointTransforms(JointAngles::Zero());
  const Eigen::Vector3d n = hand.palm_normal().cast<double>();
  const Eigen::Vector3d fingers = hand.finger_axis().cast<double>();
  Eigen::Vector3d knuckles = Eigen::Vector3d::Zero();
  for (const char* f : {"index", "middle", "ring", "pinky"})
    knuckles += 0.25 * rest[hand.JointIndex(std::string(f) + "-finger-phalanx-proximal")].translation().cast<double>();
  // Towards the thumb, in the palm plane.
  const Eigen::Vector3d across = n.cross(fingers).dot(
                                     (rest[hand.JointIndex("index-finger-phalanx-proximal")].translation() -
                                      rest[hand.JointIndex("pinky-finger-phalanx-proximal")].translation())
                                         .cast<double>()) > 0
                                     ? n.cross(fingers)
                                     : Eigen::Vector3d(-n.cross(fingers));

  switch (grasp.placement) {
    case Placement::kPalm: {
      if (grasp.shape == ObjectShape::kSphere) {
        // A ball on the palm normal at knuckle level.
        // The draws are named so that their order is the code's, not the
        // compiler's: operands of + are unsequenced, and GCC drew these right
        // to left where clang draws them left to right (the placements, and
        // then the closing, differed between the two). The order kept is the
        // one GCC used, so data sets keep their bytes.
        const double d_across = Uniform(rng, -6, 6);
        const double d_fingers = Uniform(rng, -20, -5);
        obj.center = knuckles + d_fingers * kMm * fingers + d_across * kMm * across;
      } else {
        // A bar obliquely across the palm, along the main palm crease, which
        // runs from the index knuckle towards the heel of the little finger.
        const double u = Uniform(rng, 0.3, 0.55);
        obj.center = (1 - u) * hand.palm_center().cast<double>() + u * knuckles + Uniform(rng, -5, 5) * kMm * across;
        obj.axis = Rotated(across, n, Uniform(rng, 5, 20));
        obj.axis = Rotated(obj.axis, fingers, Uniform(rng, -5, 5)).normalized();
      }
      const Eigen::Vector3d dir = Rotated(n, across, Uniform(rng, -4, 4));
      // The object rests on the whole open hand, thenar included. A ball
      // also clears the abducted thumb, which then closes over it; a bar
      // reaches past the hand, so it rests on the hand with the thumb tucked
      // into the palm plane, and a thumb preshape inside it backs off to that.
      const JointAngles against = grasp.shape == ObjectShape::kSphere ? open : ThumbTucked(open);
      SlideToGap(hand, against, AllVertices(hand), dir, Uniform(rng, 0.5, 2.5) * kMm, obj);
      break;
    }
    case Placement::kPads: {
      // Where the pads meet on the class's nominal closing paths, which pass
      // through the measured pad-to-pad pinch at s = 1 / 1.4.
      const JointAngles ref = grasp.open + (grasp.closed - grasp.open) / 1.4;
      const TriangleMesh m = hand.Pose(ref);
      const int tv = hand.PadVertex(Digit::kThumb), iv = hand.PadVertex(Digit::kIndex);
      const Eigen::Vector3d pinch = 0.5 * (m.positions.col(tv) + m.positions.col(iv)).cast<double>();
      const Eigen::Vector3d u = (m.normals.col(tv) - m.normals.col(iv)).cast<double>().normalized();
      // A pen lies across the fingers, roughly along the knuckle line.
      Eigen::Vector3d axis = (across - across.dot(u) * u).normalized();
      axis = Rotated(axis, u, Uniform(rng, -12, 12));
      axis = Rotated(axis, u.cross(axis), Uniform(rng, -6, 6));
      obj.axis = axis.normalized();
      const Eigen::Vector3d side = u.cross(obj.axis);
      // Named draws in a fixed order (GCC's former right-to-left one; see the
      // palm placement above).
      const double d_axis = Uniform(rng, -6, 6);
      const double d_side = Uniform(rng, -3, 3);
      const double d_u = Uniform(rng, -2, 2);
      obj.center = pinch + d_u * kMm * u + d_side * kMm * side + d_axis * kMm * obj.axis;
      break;
    }
    case Placement::kIndexSide: {
      // Against the radial (thumb) side of the index middle phalanx, lying
      // across it from the nail side to the palm side.
      const auto g = hand.JointTransforms(open);
      const Eigen::Affine3d mid = g[hand.JointIndex("index-finger-phalanx-intermediate")].cast<double>();
      const Eigen::Vector3d j3 = g[hand.JointIndex("index-finger-phalanx-distal")].translation().cast<double>();
      const Eigen::Vector3d radial = -mid.linear().col(0);
      const double along = Uniform(rng, 0.35, 0.65);
      obj.axis = Rotated(mid.linear().col(1), radial, Uniform(rng, -12, 12)).normalized();
      obj.center = mid.translation() + along * (j3 - mid.translation()) + Uniform(rng, -5, 5) * kMm * obj.axis;
      SlideToGap(hand, open, AllButThumb(hand), radial, Uniform(rng, 0.2, 1.0) * kMm, obj);
      break;
    }
  }
  return obj;
}

}  // namespace grasptune
