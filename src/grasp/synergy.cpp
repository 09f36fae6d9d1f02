#include "grasp/synergy.h"

#include <cmath>

#include <fmt/format.h>

#include "grasp/digit_angles.h"
#include "grasp/sampling.h"
#include "util/error.h"

namespace grasptune {
namespace {

// The weight of the second and third synergies against the first: Mason,
// Gomez & Ebner 2001 (J Neurophysiol 86:2896) found the first eigenposture of
// reach-to-grasp to hold 97.3% of the variance and the second 1.9%.
constexpr double kMinorWeight = 1.9 / 97.3;

constexpr int kFingerMcp[4] = {kIndexMcp, kMiddleMcp, kRingMcp, kPinkyMcp};

// MCP flexion up, PIP (and the thumb's IP) down: the finger tip stays near
// where it was (Cole & Abbs 1986).
Synergy Reciprocal() {
  Synergy s{"mcp-pip", JointAngles::Zero(), kMinorWeight};
  s.loading[kThumbMcp] = 1;
  s.loading[kThumbIp] = -1;
  for (int m : kFingerMcp) {
    s.loading[m] = 1;
    s.loading[m + 1] = -1;
  }
  return s;
}

// Fingers spread apart (index towards the thumb, ring and pinky away from
// the middle finger: positive abduction of each, by the angle convention)
// with the thumb abducted; the middle finger moves least.
Synergy Spread() {
  Synergy s{"spread", JointAngles::Zero(), kMinorWeight};
  s.loading[kThumbCmcAbd] = 1;
  s.loading[kIndexAbd] = 1;
  s.loading[kMiddleAbd] = 0.5;
  s.loading[kRingAbd] = 1;
  s.loading[kPinkyAbd] = 1;
  return s;
}

}  // namespace

std::string ScatterModelToString(ScatterModel m) {
  return m == ScatterModel::kSynergy ? "synergy" : "independent";
}

ScatterModel StringToScatterModel(const std::string& s) {
  if (s == "synergy") return ScatterModel::kSynergy;
  if (s == "independent") return ScatterModel::kIndependent;
  Fail("unknown scatter model '{}' (known: synergy, independent)", s);
}

// `s` with its loadings kept on the digits that touch the object (contact)
// or on the others.
Synergy OnDigits(Synergy s, const GraspClass& grasp, bool contact, const std::string& name, double weight) {
  for (int d = 0; d < kNumDigits; ++d)
    if (grasp.MakesContact(Digit(d)) != contact)
      for (int i : DigitAngleIndices(Digit(d))) s.loading[i] = 0;
  s.name = name;
  s.weight = weight;
  return s;
}

std::vector<Synergy> FinalPostureSynergies(const GraspClass& grasp) {
  Synergy closing{"closing", grasp.closed - grasp.open, 1};
  const double peak = closing.loading.cwiseAbs().maxCoeff();
  if (peak > 0) closing.loading /= peak;
  const Synergy reciprocal = Reciprocal();
  return {OnDigits(closing, grasp, false, "closing", 1),
          OnDigits(reciprocal, grasp, true, "contact-mcp-pip", 1),
          OnDigits(closing, grasp, true, "contact-closing", kMinorWeight),
          OnDigits(reciprocal, grasp, false, "mcp-pip", kMinorWeight),
          Spread()};
}

std::vector<Synergy> RestingSynergies() {
  Synergy curl{"curl", JointAngles::Zero(), 1}, thumb{"thumb-flexion", JointAngles::Zero(), 1};
  for (int m : kFingerMcp) curl.loading[m] = curl.loading[m + 1] = 1;
  thumb.loading[kThumbCmcFlex] = thumb.loading[kThumbMcp] = thumb.loading[kThumbIp] = 1;
  return {curl, thumb, Reciprocal(), Spread()};
}

Eigen::Matrix<double, kNumAngles, Eigen::Dynamic> SynergyDirections(const std::vector<Synergy>& synergies,
                                                                    const JointAngles& sd, double residual_sd) {
  GT_CHECK(residual_sd >= 0);
  Eigen::Matrix<double, kNumAngles, Eigen::Dynamic> dir(kNumAngles, Eigen::Index(synergies.size()));
  for (size_t k = 0; k < synergies.size(); ++k) dir.col(Eigen::Index(k)) = std::sqrt(synergies[k].weight) * synergies[k].loading;
  for (int i = 0; i < kNumAngles; ++i) {
    GT_CHECK(sd[i] >= residual_sd);
    const double norm = dir.row(i).norm();
    // An angle no synergy loads on (a user's class whose closing leaves it
    // still) scatters on its own with its whole SD (DrawSynergyDeviation).
    if (norm > 0) dir.row(i) *= std::sqrt(sd[i] * sd[i] - residual_sd * residual_sd) / norm;
  }
  return dir;
}

JointAngles DrawSynergyDeviation(const std::vector<Synergy>& synergies, const JointAngles& sd, double residual_sd,
                                 std::mt19937_64& rng) {
  const auto dir = SynergyDirections(synergies, sd, residual_sd);
  // Draw order: one value per synergy, then one per angle.
  Eigen::VectorXd z(dir.cols());
  for (Eigen::Index k = 0; k < z.size(); ++k) z[k] = Normal(rng, 1);
  JointAngles delta = dir * z;
  for (int i = 0; i < kNumAngles; ++i) {
    const bool loaded = dir.row(i).squaredNorm() > 0;
    delta[i] += Normal(rng, loaded ? residual_sd : sd[i]);
  }
  return delta;
}

}  // namespace grasptune
