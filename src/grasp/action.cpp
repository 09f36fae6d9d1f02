// Reach-to-grasp actions: relaxed start -> widest aperture at 60-75% of the
// movement -> contact posture, each phase a minimum-jerk profile, with the
// scatter of repeated recordings of one person.
#include "grasp/action.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "grasp/digit_angles.h"
#include "grasp/sampling.h"
#include "util/error.h"

namespace grasptune {
namespace {

// Minimum-jerk position profile (Flash & Hogan): zero velocity and
// acceleration at both ends.
double MinJerk(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10 - 15 * u + 6 * u * u);
}

// A relaxed hand resting before the reach: fingers lightly curled, thumb
// beside the index, so the grip aperture starts small.
// The resting posture the starts scatter about (RelaxedStart's and
// RestingStart's means): fingers lightly curled, thumb beside the index.
JointAngles NominalRest() {
  JointAngles a = JointAngles::Zero();
  a[kThumbCmcFlex] = 20;
  a[kThumbCmcAbd] = 8;
  a[kThumbMcp] = 10;
  a[kThumbIp] = 15;
  const double mcp[4] = {25, 30, 35, 40}, pip[4] = {30, 35, 40, 45};
  for (int f = 0; f < 4; ++f) {
    a[kIndexMcp + 3 * f] = mcp[f];
    a[kIndexPip + 3 * f] = pip[f];
  }
  return a;
}

// Marginal SDs of RelaxedStart's draws (thumb; fingers: a shared 6-degree
// curl and 3 degrees of their own), for the synergy model.
constexpr double kVariedResidualDeg = 1;

JointAngles RelaxedStartSynergy(std::mt19937_64& rng) {
  JointAngles sd;
  sd << 4, 3, 4, 5, 0, 0, 2, 0, 0, 2, 0, 0, 2, 0, 0, 2;
  for (int f = 0; f < 4; ++f) sd[kIndexMcp + 3 * f] = sd[kIndexPip + 3 * f] = std::hypot(6.0, 3.0);
  return ClampToLimits(NominalRest() + DrawSynergyDeviation(RestingSynergies(), sd, kVariedResidualDeg, rng));
}

JointAngles RelaxedStart(std::mt19937_64& rng) {
  JointAngles a;
  const double curl = Normal(rng, 6);
  a[kThumbCmcFlex] = 20 + Normal(rng, 4);
  a[kThumbCmcAbd] = 8 + Normal(rng, 3);
  a[kThumbMcp] = 10 + Normal(rng, 4);
  a[kThumbIp] = 15 + Normal(rng, 5);
  const double mcp[4] = {25, 30, 35, 40}, pip[4] = {30, 35, 40, 45};
  for (int f = 0; f < 4; ++f) {
    const int base = kIndexMcp + 3 * f;
    a[base] = mcp[f] + curl + Normal(rng, 3);
    a[base + 1] = pip[f] + curl + Normal(rng, 3);
    a[base + 2] = Normal(rng, 2);
  }
  return ClampToLimits(a);
}

// Posture on the line from `closed` through `open` (lambda 1 = `open`, more
// opens further) whose grip aperture is `target_mm`, if reachable.
JointAngles OpenToAperture(const HandModel& hand, const JointAngles& closed, const JointAngles& open,
                           double target_mm) {
  auto at = [&](double l) { return ClampToLimits(closed + l * (open - closed)); };
  double lo = 0, hi = 1;
  while (GripApertureMm(hand, at(hi)) < target_mm && hi < 2) hi += 0.25;
  if (GripApertureMm(hand, at(hi)) < target_mm) return at(hi);
  for (int k = 0; k < 30; ++k) {
    const double mid = 0.5 * (lo + hi);
    (GripApertureMm(hand, at(mid)) < target_mm ? lo : hi) = mid;
  }
  return at(hi);
}

}  // namespace

bool ActionOptions::IsValid(std::string* error) const {
  std::string e;
  if (frames < 3) e = "frames must be at least 3, got " + std::to_string(frames);
  else if (!(sensor_noise_deg >= 0 && sensor_noise_deg <= 30))
    e = "sensor_noise_deg must be in [0, 30], got " + std::to_string(sensor_noise_deg);
  else if (protocol == GraspProtocol::kPaper) scatter.IsValid(&e);
  if (e.empty() && scatter_model == ScatterModel::kSynergy && protocol == GraspProtocol::kPaper) {
    const double least = std::min({scatter.start_flex_deg / 2, scatter.final_contact_deg, scatter.final_other_deg});
    if (scatter.residual_deg > least)
      e = fmt::format("scatter residual_deg {} must not exceed the smallest per-angle SD it is part of ({}: half of "
                      "start_flex_deg, final_contact_deg, final_other_deg)",
                      scatter.residual_deg, least);
  }
  if (error) *error = e;
  return e.empty();
}

namespace {

// Paper protocol: the resting posture before the reach, the same nominal
// posture as RelaxedStart, with `sd` per flexion angle. Half of the finger
// flexion variance is one factor shared by all fingers (neighbouring MCP and
// PIP flexion are strongly correlated, Santello et al. 1998); abduction
// angles get sd / 2.
JointAngles RestingStart(double sd, std::mt19937_64& rng) {
  JointAngles a;
  const double curl = Normal(rng, sd / std::sqrt(2.0)), own = sd / std::sqrt(2.0);
  a[kThumbCmcFlex] = 20 + Normal(rng, sd);
  a[kThumbCmcAbd] = 8 + Normal(rng, sd / 2);
  a[kThumbMcp] = 10 + Normal(rng, sd);
  a[kThumbIp] = 15 + Normal(rng, sd);
  const double mcp[4] = {25, 30, 35, 40}, pip[4] = {30, 35, 40, 45};
  for (int f = 0; f < 4; ++f) {
    const int base = kIndexMcp + 3 * f;
    a[base] = mcp[f] + curl + Normal(rng, own);
    a[base + 1] = pip[f] + curl + Normal(rng, own);
    a[base + 2] = Normal(rng, sd / 2);
  }
  return ClampToLimits(a);
}

// RestingStart's marginal SDs (sd per flexion angle, sd / 2 per abduction)
// drawn along the resting synergies.
JointAngles RestingStartSynergy(double sd, double residual, std::mt19937_64& rng) {
  JointAngles s = JointAngles::Constant(sd);
  for (int i : {int(kThumbCmcAbd), int(kIndexAbd), int(kMiddleAbd), int(kRingAbd), int(kPinkyAbd)}) s[i] = sd / 2;
  return ClampToLimits(NominalRest() + DrawSynergyDeviation(RestingSynergies(), s, residual, rng));
}

// From the start posture through the widest posture (grip aperture
// `peak_mm`, reached at `peak_t` of the movement) to act.final_posture;
// fills act.frames and the aperture figures. Draws the digit timing jitter
// and the sensor noise from rng, in that order.
void FillTrajectory(const HandModel& hand, const JointAngles& open, JointAngles start, double peak_mm, double peak_t,
                    const ActionOptions& options, std::mt19937_64& rng, GraspAction& act) {
  const JointAngles widest = OpenToAperture(hand, act.final_posture, open, peak_mm);
  // Where the preshape cannot open that far (the LP index stays curled), the
  // start moves towards the contact posture so the aperture still rises first.
  const double widest_mm = GripApertureMm(hand, widest);
  const JointAngles relaxed = start;
  for (double mu = 0.9; mu > 0 && GripApertureMm(hand, start) > widest_mm - 10; mu -= 0.1)
    start = act.final_posture + mu * (relaxed - act.final_posture);
  act.planned_peak_aperture_mm = widest_mm;
  act.planned_peak_fraction = peak_t;
  double digit_t[kNumDigits];
  for (int d = 0; d < kNumDigits; ++d) {
    // Thumb and index set the aperture and move closely together; the other
    // fingers are looser in time.
    const double jitter = d <= 1 ? std::clamp(Normal(rng, 0.008), -0.015, 0.015)
                                 : std::clamp(Normal(rng, 0.03), -0.06, 0.06);
    digit_t[d] = peak_t + jitter;
  }

  const int nf = options.frames;
  act.frames.resize(nf);
  std::vector<double> aperture(nf);
  for (int k = 0; k < nf; ++k) {
    const double t = double(k) / (nf - 1);
    JointAngles a;
    for (int d = 0; d < kNumDigits; ++d) {
      const double tp = digit_t[d];
      for (int i : DigitAngleIndices(Digit(d))) {
        a[i] = t <= tp ? start[i] + (widest[i] - start[i]) * MinJerk(t / tp)
                       : widest[i] + (act.final_posture[i] - widest[i]) * MinJerk((t - tp) / (1 - tp));
      }
    }
    // Glove sensor noise, saturating at the calibrated range like a real glove.
    for (int i = 0; i < kNumAngles; ++i) a[i] += Normal(rng, options.sensor_noise_deg);
    act.frames[k] = ClampToLimits(a);
    aperture[k] = GripApertureMm(hand, act.frames[k]);
  }
  act.peak_aperture_fraction =
      double(std::max_element(aperture.begin(), aperture.end()) - aperture.begin()) / (nf - 1);
}

bool IsFlexion(int i) { return i < kIndexMcp ? i != kThumbCmcAbd : (i - kIndexMcp) % 3 != 2; }

// The paper's protocol: one object, one intended grasp, repeated; every
// difference between two actions is a draw of options.scatter.
GraspAction GeneratePaperAction(const HandModel& hand, const GraspClass& grasp, const ActionOptions& options,
                                std::mt19937_64& rng) {
  if (grasp.min_size_mm != grasp.max_size_mm)
    Fail("grasp class {} is not a paper-protocol class (it draws its object size)", grasp.name);
  const TrialScatter& sc = options.scatter;
  GraspAction act;
  const double size_mm = grasp.min_size_mm;
  // Each digit's whole closing path is offset by this trial's error: the
  // contact digits then stop where they touch, the others end at the
  // offset resting posture. Non-contact flexion shares one factor (half the
  // variance), as in RestingStart.
  JointAngles open = grasp.open, target = grasp.closed;
  if (options.scatter_model == ScatterModel::kSynergy) {
    // The same marginal SDs, along the class's synergies (synergy.h).
    JointAngles sd;
    for (int d = 0; d < kNumDigits; ++d)
      for (int i : DigitAngleIndices(Digit(d)))
        sd[i] = grasp.MakesContact(Digit(d)) ? sc.final_contact_deg : sc.final_other_deg;
    const JointAngles e = DrawSynergyDeviation(FinalPostureSynergies(grasp), sd, sc.residual_deg, rng);
    open += e;
    target += e;
  } else {
    const double curl = Normal(rng, sc.final_other_deg / std::sqrt(2.0));
    for (int d = 0; d < kNumDigits; ++d) {
      const bool contact = grasp.MakesContact(Digit(d));
      for (int i : DigitAngleIndices(Digit(d))) {
        const double e = contact ? Normal(rng, sc.final_contact_deg)
                                 : IsFlexion(i) ? curl + Normal(rng, sc.final_other_deg / std::sqrt(2.0))
                                                : Normal(rng, sc.final_other_deg);
        open[i] += e;
        target[i] += e;
      }
    }
  }
  open = ClampToLimits(open);
  target = ClampToLimits(target);
  act.object = PlaceObjectPaper(hand, grasp, sc, rng);
  act.final_posture = CloseOnObject(hand, grasp, act.object, open, target);

  const JointAngles start = options.scatter_model == ScatterModel::kSynergy
                                ? RestingStartSynergy(sc.start_flex_deg, sc.residual_deg, rng)
                                : RestingStart(sc.start_flex_deg, rng);
  // Peak aperture: 0.8 mm per mm of object size plus a margin, as in the
  // varied generator, with this trial's scatter; always wider than where
  // the hand starts and ends.
  const double peak_mm =
      std::max({0.8 * size_mm + 40 + Normal(rng, sc.peak_aperture_mm), GripApertureMm(hand, start) + 12,
                GripApertureMm(hand, act.final_posture) + 12});
  // Time of peak aperture about two thirds of the movement (Jeannerod 1984),
  // kept within 0.5-0.85 (more than 4 SD at the default scatter).
  const double peak_t = std::clamp(2.0 / 3 + Normal(rng, sc.peak_time), 0.5, 0.85);
  FillTrajectory(hand, open, start, peak_mm, peak_t, options, rng, act);
  return act;
}

}  // namespace

bool TrialScatter::IsValid(std::string* error) const {
  std::string e;
  auto check = [&](const char* name, double v, double hi) {
    if (e.empty() && !(v >= 0 && v <= hi)) e = fmt::format("scatter {} must be in [0, {}], got {}", name, hi, v);
  };
  check("placement_mm", placement_mm, 20);
  check("peak_aperture_mm", peak_aperture_mm, 20);
  check("peak_time", peak_time, 0.1);
  check("start_flex_deg", start_flex_deg, 20);
  check("final_contact_deg", final_contact_deg, 20);
  check("final_other_deg", final_other_deg, 20);
  check("residual_deg", residual_deg, 20);
  if (error) *error = e;
  return e.empty();
}

GraspAction GenerateAction(const HandModel& hand, const GraspClass& grasp, const ActionOptions& options,
                           std::mt19937_64& rng) {
  std::string why;
  if (!options.IsValid(&why)) Fail("action options: {}", why);
  if (options.protocol == GraspProtocol::kPaper) return GeneratePaperAction(hand, grasp, options, rng);
  GraspAction act;

  // Object and the hand's intent for this trial. Draw order is fixed: the
  // same seed always gives the same action.
  const double size_mm = Uniform(rng, grasp.min_size_mm, grasp.max_size_mm);
  const bool synergy = options.scatter_model == ScatterModel::kSynergy;
  JointAngles open = grasp.open;
  if (synergy) {
    // The same marginal SDs as the independent draws below, along the
    // synergies of a hand's free posture (fingers together, the thumb apart:
    // synergy.h); the contact synergies belong to the final posture.
    const double open_residual = std::min(kVariedResidualDeg, grasp.open_sd_deg);
    open += DrawSynergyDeviation(RestingSynergies(), JointAngles::Constant(grasp.open_sd_deg), open_residual, rng);
  } else {
    for (int i = 0; i < kNumAngles; ++i) open[i] += Normal(rng, grasp.open_sd_deg);
  }
  open = ClampToLimits(open);
  JointAngles target = grasp.closed;
  if (synergy) {
    JointAngles sd;
    for (int i = 0; i < kNumAngles; ++i)
      sd[i] = IsFlexion(i) ? std::hypot(grasp.curl_sd_deg, grasp.rest_sd_deg) : grasp.rest_sd_deg / 2;
    const double rest_residual = std::min(kVariedResidualDeg, sd.minCoeff());
    const JointAngles e = DrawSynergyDeviation(FinalPostureSynergies(grasp), sd, rest_residual, rng);
    for (int d = 0; d < kNumDigits; ++d)
      if (!grasp.MakesContact(Digit(d)))
        for (int i : DigitAngleIndices(Digit(d))) target[i] += e[i];
  } else {
    const double curl = Normal(rng, grasp.curl_sd_deg);
    for (int d = 0; d < kNumDigits; ++d) {
      const std::vector<int> idx = DigitAngleIndices(Digit(d));
      if (grasp.MakesContact(Digit(d))) continue;
      for (int i : idx) {
        const bool flex = d == 0 ? i != kThumbCmcAbd : (i - kIndexMcp) % 3 != 2;
        target[i] += (flex ? curl : 0) + Normal(rng, flex ? grasp.rest_sd_deg : grasp.rest_sd_deg / 2);
      }
    }
  }
  // Joints without a closing path (the LP index) hold their perturbed preshape.
  for (int i = 0; i < kNumAngles; ++i)
    if (grasp.closed[i] == grasp.open[i]) target[i] = open[i];
  target = ClampToLimits(target);
  act.object = PlaceObject(hand, grasp, open, size_mm * 1e-3, rng);
  act.final_posture = CloseOnObject(hand, grasp, act.object, open, target);

  // Trajectory: start, widest posture, contact.
  JointAngles start = synergy ? RelaxedStartSynergy(rng) : RelaxedStart(rng);
  // Peak aperture grows with object size (about 0.8 mm per mm, Jeannerod).
  // The hand always opens wider than where it starts and ends.
  const double peak_mm = std::max({0.8 * size_mm + 40 + Normal(rng, 4), GripApertureMm(hand, start) + 12,
                                   GripApertureMm(hand, act.final_posture) + 12});
  const double peak_t = Uniform(rng, 0.63, 0.71);
  FillTrajectory(hand, open, start, peak_mm, peak_t, options, rng, act);
  return act;
}

}  // namespace grasptune
