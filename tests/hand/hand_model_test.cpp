#include "hand/hand_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hand_test_util.h"

namespace grasptune {
namespace {

TEST(HandModel, DefaultMeshHasExpectedShape) {
  const HandModel& h = TestHand();
  EXPECT_EQ(h.bind_mesh().num_vertices(), 1360);
  EXPECT_EQ(h.bind_mesh().num_triangles(), 2314);
  EXPECT_EQ(h.joint_names().size(), 25u);
  // Wrist to middle fingertip skin is about 19 cm (metres in the file).
  const Eigen::Vector3f wrist = h.JointTransforms(JointAngles::Zero())[h.JointIndex("wrist")].translation();
  float reach = 0;
  for (int v : h.DigitTipVertices(Digit::kMiddle))
    reach = std::max(reach, (h.bind_mesh().positions.col(v) - wrist).norm());
  EXPECT_NEAR(reach, 0.190, 0.005);
}

TEST(HandModel, ParentsRebuiltFromNames) {
  const HandModel& h = TestHand();
  auto parent_name = [&](const std::string& n) {
    const int p = h.parent(h.JointIndex(n));
    return p < 0 ? std::string() : h.joint_names()[p];
  };
  EXPECT_EQ(parent_name("wrist"), "");
  EXPECT_EQ(parent_name("thumb-metacarpal"), "wrist");
  EXPECT_EQ(parent_name("thumb-phalanx-distal"), "thumb-phalanx-proximal");
  EXPECT_EQ(parent_name("index-finger-phalanx-distal"), "index-finger-phalanx-intermediate");
  EXPECT_EQ(parent_name("pinky-finger-tip"), "pinky-finger-phalanx-distal");
  EXPECT_EQ(h.JointIndex("no-such-joint"), -1);
}

TEST(HandModel, RestPoseReproducesBindMesh) {
  const HandModel& h = TestHand();
  const TriangleMesh m = h.Pose(JointAngles::Zero());
  // A plain loop: Eigen's vectorised maxCoeff trips a GCC 12 false
  // -Wmaybe-uninitialized with AVX-512.
  float dp = 0, dn = 0;
  for (int v = 0; v < m.num_vertices(); ++v) {
    dp = std::max(dp, (m.positions.col(v) - h.bind_mesh().positions.col(v)).norm());
    dn = std::max(dn, (m.normals.col(v) - h.bind_mesh().normals.col(v)).norm());
  }
  EXPECT_LT(dp, 1e-5f);
  EXPECT_LT(dn, 1e-4f);
  EXPECT_EQ(m.triangles, h.bind_mesh().triangles);
}

TEST(HandModel, PoseVerticesMatchesFullPose) {
  const HandModel& h = TestHand();
  JointAngles a = JointAngles::Zero();
  a << 20, 30, 15, 40, 50, 60, 5, 45, 70, -5, 40, 80, 5, 30, 90, 10;
  const TriangleMesh m = h.Pose(a);
  const std::vector<int>& ids = h.DigitVertices(Digit::kRing);
  Eigen::Matrix3Xf p;
  h.PoseVertices(a, ids, p);
  for (size_t i = 0; i < ids.size(); ++i)
    EXPECT_LT((p.col(i) - m.positions.col(ids[i])).norm(), 1e-6f);
  for (int v = 0; v < m.num_vertices(); ++v) ASSERT_NEAR(m.normals.col(v).norm(), 1.0f, 1e-5f);
}

TEST(HandModel, BoneLengthsArePreservedByPosing) {
  const HandModel& h = TestHand();
  JointAngles a = JointAngles::Zero();
  a << 30, 40, 20, 50, 60, 70, 10, 80, 90, -10, 45, 100, 10, 20, 30, 20;
  const auto rest = h.JointTransforms(JointAngles::Zero());
  const auto posed = h.JointTransforms(a);
  for (size_t j = 0; j < rest.size(); ++j) {
    const int p = h.parent(int(j));
    if (p < 0) continue;
    const float lr = (rest[j].translation() - rest[p].translation()).norm();
    const float lp = (posed[j].translation() - posed[p].translation()).norm();
    EXPECT_NEAR(lr, lp, 1e-6f) << h.joint_names()[j];
  }
}

// Signed height of the digit's tip skin above the palm plane (positive on the
// palm side).
float PalmSideHeight(const HandModel& h, Digit d, const JointAngles& a) {
  return (TipCentroid(h, d, a) - h.palm_center()).dot(h.palm_normal());
}

TEST(HandModel, FingerFlexionMovesTipTowardsPalmSide) {
  const HandModel& h = TestHand();
  const AngleIndex mcp[] = {kIndexMcp, kMiddleMcp, kRingMcp, kPinkyMcp};
  const Digit digit[] = {Digit::kIndex, Digit::kMiddle, Digit::kRing, Digit::kPinky};
  for (int f = 0; f < 4; ++f) {
    const float rest = PalmSideHeight(h, digit[f], JointAngles::Zero());
    JointAngles a = JointAngles::Zero();
    a[mcp[f]] = 60;
    const float mcp_flexed = PalmSideHeight(h, digit[f], a);
    EXPECT_GT(mcp_flexed - rest, 0.04f) << "MCP of finger " << f;
    a = JointAngles::Zero();
    a[mcp[f] + 1] = 60;  // PIP (and DIP through the coupling)
    const float pip_flexed = PalmSideHeight(h, digit[f], a);
    EXPECT_GT(pip_flexed - rest, 0.015f) << "PIP of finger " << f;
    // Flexing further keeps curling the tip towards the knuckle.
    const char* names[] = {"index", "middle", "ring", "pinky"};
    const Eigen::Vector3f knuckle =
        h.JointTransforms(JointAngles::Zero())[h.JointIndex(std::string(names[f]) + "-finger-phalanx-proximal")]
            .translation();
    float last = 1e9f;
    for (double pip : {0.0, 30.0, 60.0, 90.0, 110.0}) {
      a[mcp[f] + 1] = pip;
      const float d = (TipCentroid(h, digit[f], a) - knuckle).norm();
      EXPECT_LT(d, last) << "PIP " << pip << " of finger " << f;
      last = d;
    }
  }
}

TEST(HandModel, DipIsCoupledToTwoThirdsOfPip) {
  const HandModel& h = TestHand();
  JointAngles a = JointAngles::Zero();
  a[kIndexPip] = 60;
  const auto rest = h.JointTransforms(JointAngles::Zero());
  const auto g = h.JointTransforms(a);
  const int pip = h.JointIndex("index-finger-phalanx-intermediate");
  const int dip = h.JointIndex("index-finger-phalanx-distal");
  // Relative rotation of the distal bone w.r.t. the intermediate bone.
  const Eigen::Matrix3f rel_rest = rest[pip].linear().transpose() * rest[dip].linear();
  const Eigen::Matrix3f rel = g[pip].linear().transpose() * g[dip].linear();
  // Rotation angle from the trace (avoids Eigen's AngleAxis, whose stableNorm
  // trips a GCC 12 false warning with AVX-512).
  const Eigen::Matrix3f d = rel_rest.transpose() * rel;
  const float angle = std::acos(std::clamp((d.trace() - 1) / 2, -1.0f, 1.0f)) * 180 / float(M_PI);
  EXPECT_NEAR(angle, 40.0f, 1e-3f);
}

TEST(HandModel, ThumbFlexionSweepsThumbAcrossPalm) {
  const HandModel& h = TestHand();
  const auto rest = h.JointTransforms(JointAngles::Zero());
  const Eigen::Vector3f pinky_base = rest[h.JointIndex("pinky-finger-phalanx-proximal")].translation();
  auto dist = [&](const JointAngles& a) { return (TipCentroid(h, Digit::kThumb, a) - pinky_base).norm(); };
  const float d0 = dist(JointAngles::Zero());
  for (AngleIndex i : {kThumbCmcFlex, kThumbMcp, kThumbIp}) {
    JointAngles a = JointAngles::Zero();
    a[i] = 40;
    EXPECT_LT(dist(a), d0 - 0.005f) << AngleNames()[i];
  }
  // Palmar abduction lifts the thumb out of the palm plane to the palm side.
  JointAngles a = JointAngles::Zero();
  a[kThumbCmcAbd] = 40;
  EXPECT_GT(PalmSideHeight(h, Digit::kThumb, a) - PalmSideHeight(h, Digit::kThumb, JointAngles::Zero()),
            0.01f);
}

TEST(HandModel, IndexAbductionMovesTipTowardsThumbSide) {
  const HandModel& h = TestHand();
  const auto rest = h.JointTransforms(JointAngles::Zero());
  const Eigen::Vector3f thumb_side = (rest[h.JointIndex("index-finger-phalanx-proximal")].translation() -
                                      rest[h.JointIndex("pinky-finger-phalanx-proximal")].translation())
                                         .normalized();
  JointAngles a = JointAngles::Zero();
  a[kIndexAbd] = 15;
  const float moved = (TipCentroid(h, Digit::kIndex, a) - TipCentroid(h, Digit::kIndex, JointAngles::Zero()))
                          .dot(thumb_side);
  EXPECT_GT(moved, 0.015f);
  a[kIndexAbd] = -15;
  EXPECT_LT((TipCentroid(h, Digit::kIndex, a) - TipCentroid(h, Digit::kIndex, JointAngles::Zero())).dot(thumb_side),
            -0.015f);
  // Pinky abduction spreads away from the thumb.
  a = JointAngles::Zero();
  a[kPinkyAbd] = 15;
  EXPECT_LT((TipCentroid(h, Digit::kPinky, a) - TipCentroid(h, Digit::kPinky, JointAngles::Zero())).dot(thumb_side),
            -0.01f);
}

TEST(HandModel, RegionsAndPalmFrameAreSane) {
  const HandModel& h = TestHand();
  for (int d = 0; d < kNumDigits; ++d) {
    EXPECT_GT(h.DigitTipVertices(Digit(d)).size(), 20u);
    EXPECT_GT(h.DigitVertices(Digit(d)).size(), h.DigitTipVertices(Digit(d)).size());
  }
  // glTF axes of the default hand: palm faces -X, fingers point -Y.
  EXPECT_LT(h.palm_normal().x(), -0.95f);
  EXPECT_LT(h.finger_axis().y(), -0.95f);
  EXPECT_NEAR(h.palm_normal().norm(), 1.0f, 1e-6f);
  // Pads lie on the palm side of their finger's distal joint.
  const auto rest = h.JointTransforms(JointAngles::Zero());
  const Eigen::Vector3f pad = h.bind_mesh().positions.col(h.PadVertex(Digit::kIndex));
  const Eigen::Vector3f dip = rest[h.JointIndex("index-finger-phalanx-distal")].translation();
  EXPECT_GT((pad - dip).dot(h.palm_normal()), 0.004f);
}

TEST(HandModel, DefaultPathHonoursEnvironment) {
  // CTest sets GRASPTUNE_HAND; the loaded file is the one it names.
  EXPECT_TRUE(std::filesystem::exists(HandModel::DefaultPath()));
}

}  // namespace
}  // namespace grasptune
