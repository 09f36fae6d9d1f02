// Final grasp postures: every digit closes along a straight path in angle
// space (its joints move together, as MCP and PIP flexion do in people) and
// stops where its skin first touches the object.
#include <algorithm>
#include <limits>

#include "grasp/action.h"
#include "grasp/digit_angles.h"

namespace grasptune {
namespace {

constexpr int kScanSteps = 64;   // coarse steps along a path: < 2 deg per step
constexpr int kBisections = 14;  // then the touching point to 1/2^14 of a step

// Posture at parameter s of the path from `from` to `to` over `idx`; other
// angles are taken from `base`.
JointAngles Along(const JointAngles& base, const JointAngles& from, const JointAngles& to,
                  const std::vector<int>& idx, double s) {
  JointAngles a = base;
  for (int i : idx) a[i] = from[i] + s * (to[i] - from[i]);
  return ClampToLimits(a);
}

class PathSearch {
 public:
  PathSearch(const HandModel& hand, const GraspObject& object, const std::vector<int>& vertices)
      : hand_(hand), object_(object), vertices_(vertices) {}

  // Smallest signed distance (metres) of the vertices to the object surface.
  double Clearance(const JointAngles& a) {
    hand_.PoseVertices(a, vertices_, buf_);
    double d = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < buf_.cols(); ++i) d = std::min(d, object_.SignedDistance(buf_.col(i).cast<double>()));
    return d;
  }

  // Moves along the path until first touch. Returns the last collision-free
  // parameter in [s_min, 1] (1 when the path never touches; `touched` tells).
  double FirstTouch(const JointAngles& base, const JointAngles& from, const JointAngles& to,
                    const std::vector<int>& idx, bool& touched) {
    auto free_at = [&](double s) { return Clearance(Along(base, from, to, idx, s)) >= 0; };
    // A start posture already inside the object (e.g. a thumb abducted into a
    // large ball) first backs off along the reversed path.
    double lo = 0;
    while (!free_at(lo) && lo > -1) lo -= 1.0 / 8;
    if (!free_at(lo)) return lo;  // the caller tries its escape path
    touched = false;
    const double step = 1.0 / kScanSteps;
    for (double s = lo + step; s <= 1 + 1e-12; s += step) {
      if (free_at(s)) {
        lo = s;
        continue;
      }
      double hi = s;
      for (int k = 0; k < kBisections; ++k) {
        const double mid = 0.5 * (lo + hi);
        (free_at(mid) ? lo : hi) = mid;
      }
      touched = true;
      return lo;
    }
    return std::min(lo, 1.0);
  }

 private:
  const HandModel& hand_;
  const GraspObject& object_;
  const std::vector<int>& vertices_;
  Eigen::Matrix3Xf buf_;
};

}  // namespace

JointAngles CloseOnObject(const HandModel& hand, const GraspClass& grasp, const GraspObject& object,
                          const JointAngles& preshape, const JointAngles& target) {
  JointAngles a = ClampToLimits(preshape);
  // Fingers before the thumb: the thumb closes last, onto the fingers' final
  // posture, as in a pinch the thumb comes to meet the index.
  for (Digit d : {Digit::kIndex, Digit::kMiddle, Digit::kRing, Digit::kPinky, Digit::kThumb}) {
    PathSearch search(hand, object, hand.DigitVertices(d));
    const std::vector<int> idx = DigitAngleIndices(d);
    bool touched = false;
    JointAngles from = a;
    if (search.Clearance(from) < 0) {
      // Reversing the path cannot always get out (an abducted thumb under a
      // bar lying across the palm): the thumb then starts from the tucked
      // posture that objects are placed against, fingers from the most open.
      const JointAngles out = d == Digit::kThumb ? ThumbTucked(from) : [&] {
        JointAngles o = from;
        for (int i : idx) o[i] = std::min(o[i], 0.0);
        return o;
      }();
      double s = 0;
      while (s < 1 && search.Clearance(Along(from, from, out, idx, s)) < 0) s += 1.0 / 16;
      from = Along(from, from, out, idx, std::min(s, 1.0));
    }
    if (grasp.proximal_first && d != Digit::kThumb) {
      // Joint by joint from the base: each stage moves its joints towards
      // the target until the digit touches, then the next joint takes over,
      // so the proximal phalanx rests on the object and the distal ones
      // curl round it.
      // First MCP and abduction with the PIP at half their rate, then the
      // PIP alone.
      JointAngles first = target;
      first[idx[1]] = from[idx[1]] + 0.5 * (target[idx[1]] - from[idx[1]]);
      a = Along(from, from, first, idx, search.FirstTouch(from, from, first, idx, touched));
      const JointAngles start = a;
      a = Along(start, start, target, {idx[1]}, search.FirstTouch(start, start, target, {idx[1]}, touched));
      continue;
    }
    a = Along(from, from, target, idx, search.FirstTouch(from, from, target, idx, touched));
    if (grasp.wrap && touched) {
      // Wrap: the distal joint alone continues to its limit or the next touch.
      const int j = DistalFlexIndex(d);
      JointAngles end = a;
      end[j] = AngleLimits()[j].hi;
      const JointAngles start = a;
      bool again = false;
      a = Along(a, start, end, {j}, search.FirstTouch(a, start, end, {j}, again));
    }
  }
  return a;
}

JointAngles CloseOnObject(const HandModel& hand, const GraspClass& grasp, const GraspObject& object,
                          const JointAngles& preshape) {
  return CloseOnObject(hand, grasp, object, preshape, grasp.closed);
}

}  // namespace grasptune
