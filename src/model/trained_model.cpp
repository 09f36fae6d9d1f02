#include "model/trained_model.h"

#include <algorithm>
#include <cmath>

#include "util/error.h"

namespace grasptune {

std::vector<std::string> TrainedModel::ModuleLabels() const {
  std::vector<std::string> labels;
  for (const Module& m : bank.modules()) labels.push_back(m.key.Label());
  return labels;
}

std::vector<std::string> BankClasses(const ModuleBank& bank) {
  std::vector<std::string> out;
  for (const auto& m : bank.modules())
    if (std::find(out.begin(), out.end(), m.key.grasp_class) == out.end()) out.push_back(m.key.grasp_class);
  return out;
}

std::vector<double> BankViews(const ModuleBank& bank) {
  std::vector<double> out;
  for (const auto& m : bank.modules())
    if (std::none_of(out.begin(), out.end(), [&](double v) { return std::abs(v - m.key.azimuth_deg) < 1e-6; }))
      out.push_back(m.key.azimuth_deg);
  std::sort(out.begin(), out.end());
  return out;
}

TrainedModel WrapTrainedModel(ModuleBank bank, const std::string& source) {
  TrainedModel m{std::move(bank), {}, source};
  m.info = ModelInfo::FromJson(m.bank.info(), source);
  if (m.width() * m.height() != m.bank.pixels())
    Fail("model '{}' records {}x{} images but its extractor reads {} pixels", source, m.width(), m.height(),
         m.bank.pixels());
  return m;
}

TrainedModel LoadTrainedModel(const std::filesystem::path& path) {
  return WrapTrainedModel(ModuleBank::Load(path), path.string());
}

ModelFrames NoFrames(const TrainedModel& model) {
  ModelFrames f;
  f.width = model.width();
  f.height = model.height();
  return f;
}

void AddFrame(const TrainedModel& model, const GrayImage& frame, std::string name, ModelFrames* frames) {
  GT_CHECK(frames->width == model.width() && frames->height == model.height());
  const size_t at = frames->pixels.size();
  frames->pixels.resize(at + size_t(frames->width) * frames->height);
  if (model.bank.normalizer().enabled()) {
    frames->framing.push_back(
        model.bank.NormalizeFrame(frame.pixels.data(), frame.width, frame.height, frames->pixels.data() + at, name));
  } else {
    frames->framing.emplace_back();
    const GrayImage fitted = FitImage(frame, frames->width, frames->height, 0);
    std::copy(fitted.pixels.begin(), fitted.pixels.end(), frames->pixels.begin() + long(at));
  }
  frames->names.push_back(std::move(name));
}

ModelEstimate EstimateFrames(const TrainedModel& model, const ModelFrames& frames, const ModelEstimateRequest& request,
                             const std::string& caller) {
  GT_CHECK(frames.width == model.width() && frames.height == model.height());
  EstimateOptions options;
  options.threads = request.threads;
  options.frames_normalized = true;  // AddFrame applied the model's normalisation
  if (request.soft) {
    if (!(*request.soft > 0)) Fail("{}: soft must be a positive temperature, got {}", caller, *request.soft);
    options.soft_combination = true;
    options.temperature = *request.soft;
  }
  if (request.sequence_view_cost && request.soft)
    Fail("{}: sequence and soft: choose one way of combining the modules", caller);
  if (request.sequence_view_cost && request.readout != MdnReadout::kLargestPrior)
    Fail("{}: readout peak and sequence: the sequence decoding reads the kernel of largest prior", caller);
  options.readout = request.readout;
  std::string why;
  if (!options.IsValid(&why)) Fail("{}: {}", caller, why);
  ModelEstimate out;
  out.estimates = model.bank.Estimate(frames.pixels.data(), frames.size(), options);
  if (request.sequence_view_cost) {
    SequenceOptions so;
    so.error_scale = 0;  // from the sequence itself
    so.view_step_cost = *request.sequence_view_cost;
    out.sequence = DecodeEstimatesAsSequence(model.bank, so, &out.estimates);
  }
  if (request.uncertainty || request.mixture)
    out.uncertainty = ComputeUncertainty(model.bank, out.estimates, request.mixture);
  return out;
}

}  // namespace grasptune
