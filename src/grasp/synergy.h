#pragma once
// Trial-to-trial scatter of repeated grasps along postural synergies.
//
// A person repeating one grasp does not vary each joint on its own: the
// deviations are coupled (Cole & Abbs 1986: MP and PIP shift reciprocally so
// that the contact point stays; Santello, Flanders & Soechting 1998: two
// components hold more than 80% of posture variance). A deviation is drawn
// here as
//   delta_i = c_i * sum_k sqrt(w_k) L_ki z_k + r * e_i,   z, e ~ N(0, I),
//   c_i = sqrt(sd_i^2 - r^2) / sqrt(sum_k w_k L_ki^2),
// so every angle keeps exactly its marginal SD sd_i and all but the
// independent residual r lies in the span of the K synergy directions
// c .* sqrt(w_k) L_k (SynergyDirections): the loadings L_k say which angles
// move together and with which sign, the weights w_k how the synergies
// share an angle.
#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "grasp/grasp_class.h"
#include "pose/angles.h"

namespace grasptune {

// How the per-action posture scatter is drawn: along synergies (the default)
// or independently per angle (the model before synergies; its data sets keep
// their bytes).
enum class ScatterModel { kSynergy, kIndependent };
std::string ScatterModelToString(ScatterModel m);  // "synergy", "independent"
// Throws Error naming the known models.
ScatterModel StringToScatterModel(const std::string& s);

struct Synergy {
  std::string name;
  JointAngles loading = JointAngles::Zero();  // relative pattern over the 16 angles
  double weight = 1;                          // relative variance (w_k)
};

// The synergies of a class's planned final posture, two major ones (weight 1)
// and three minor ones (weight 1.9 / 97.3: Mason et al. 2001 found the first
// two eigenpostures of reach-to-grasp to hold 97.3% and 1.9% of the
// variance). Major: the digits that do not touch the object close a little
// more or less together (the class's closing direction, closed - open, on
// their angles); the digits that touch it shift MCP against PIP (and the
// thumb MCP against its IP), which keeps the contact point (Cole & Abbs
// 1986; a closing of theirs would be stopped by the object). Minor: the
// closing of the contact digits, the MCP / PIP shift of the others, and the
// spread of the fingers with the thumb's abduction (the only synergy of the
// abduction angles, which the closing leaves nearly still).
std::vector<Synergy> FinalPostureSynergies(const GraspClass& grasp);
// The synergies of the resting posture before the reach, two major ones: the
// fingers' MCP and PIP flexion together (a more or less relaxed hand:
// neighbouring MCP and PIP flexion correlate strongly, Santello et al.
// 1998) and the thumb's flexion apart from them; two minor ones: the
// reciprocal MCP / PIP shift and the spread.
std::vector<Synergy> RestingSynergies();

// The K synergy directions (columns, degrees per unit draw) for these SDs.
Eigen::Matrix<double, kNumAngles, Eigen::Dynamic> SynergyDirections(const std::vector<Synergy>& synergies,
                                                                    const JointAngles& sd, double residual_sd);

// One deviation with marginal SD sd[i] per angle, as in the header comment.
// Requires 0 <= residual_sd <= sd[i] for every angle (GT_CHECK); an angle
// that loads on no synergy gets its whole SD independently.
JointAngles DrawSynergyDeviation(const std::vector<Synergy>& synergies, const JointAngles& sd, double residual_sd,
                                 std::mt19937_64& rng);

}  // namespace grasptune
