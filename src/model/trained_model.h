#pragma once
// A trained model as the command line, the Python module and the C++ API all
// hold it: the module bank, its typed metadata and where it came from; the
// frames it reads (any PNG or gray image fitted or normalised as `grasptune
// estimate` does) and the one estimation path behind every caller.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bank/module_bank.h"
#include "bank/sequence_decoding.h"
#include "bank/uncertainty.h"
#include "features/frame_normalization.h"
#include "model/model_info.h"
#include "util/image.h"

namespace grasptune {

// The classes of a bank's modules in module order, and their distinct
// azimuths, ascending.
std::vector<std::string> BankClasses(const ModuleBank& bank);
std::vector<double> BankViews(const ModuleBank& bank);

struct TrainedModel {
  ModuleBank bank;
  ModelInfo info;
  std::string source;  // the file it was read from, or "<trained>"

  int width() const { return info.image_width; }
  int height() const { return info.image_height; }
  std::vector<std::string> ModuleLabels() const;  // "PG@-20", ...
  std::vector<std::string> Classes() const { return BankClasses(bank); }
  std::vector<double> Views() const { return BankViews(bank); }
};

// Reads a model file; Error naming the file when it or its metadata is bad.
TrainedModel LoadTrainedModel(const std::filesystem::path& path);
// A bank just trained (or read): its metadata checked against its extractor.
TrainedModel WrapTrainedModel(ModuleBank bank, const std::string& source);

// Frames as the model reads them: width() x height() each, normalised when
// the model normalises.
struct ModelFrames {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;
  std::vector<std::string> names;
  std::vector<std::optional<Framing>> framing;  // where the model normalises: the hand's box in the frame as given
  size_t size() const { return names.size(); }
};
ModelFrames NoFrames(const TrainedModel& model);
// One frame as given: a model with normalisation finds the hand in it
// whatever its size (Error naming `name` when there is none, or two);
// otherwise it is fitted to the model's size keeping its aspect ratio,
// padded with the renderer's black.
void AddFrame(const TrainedModel& model, const GrayImage& frame, std::string name, ModelFrames* frames);

struct ModelEstimateRequest {
  std::optional<double> soft;                // softmax(-err / T) combination of every module (T > 0)
  std::optional<double> sequence_view_cost;  // decode the frames as one action, this cost per view step
  MdnReadout readout = MdnReadout::kLargestPrior;  // kHighestPeak: Bishop's eq. 48 (not with a sequence)
  int threads = 0;                           // 0: every core
  bool uncertainty = true;                   // each angle's SD from the mixture
  bool mixture = false;                      // and the selected module's whole mixture
};

struct ModelEstimate {
  Estimates estimates;
  EstimateUncertainty uncertainty;  // empty unless requested
  std::optional<SequenceDecoding> sequence;
};

// Estimates frames made by AddFrame. Error when the request is not valid
// (`caller` names it: "estimate").
ModelEstimate EstimateFrames(const TrainedModel& model, const ModelFrames& frames, const ModelEstimateRequest& request,
                             const std::string& caller = "estimate");

}  // namespace grasptune
