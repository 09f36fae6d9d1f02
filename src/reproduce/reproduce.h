#pragma once
// The paper's experiments as one library call, behind `grasptune reproduce`
// and Python's grasptune.reproduce: the named data sets (generated once and
// cached by a hash of their options, the hand mesh and the code), DA-TEST,
// DV-TEST-1 and DV-TEST-2 (and the view experiments) on each, repeated over
// independent action splits, with the action-tuned bank and the baselines on
// the same splits, features and test frames. Writes into `out` one
// predictions CSV per run, results.json, report.md and its pictures; keeps
// every finished run in <cache>/runs, so that a rerun after an interruption
// or a cancellation computes only what was not finished.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/split.h"
#include "grasptune/reproduce_settings.h"
#include "util/error.h"

namespace grasptune {

// The options: api::ReproduceSettings (include/grasptune/reproduce_settings.h),
// declared once for the command line, Python and the C++ API.
using ReproduceOptions = api::ReproduceSettings;

// The checks that need no file; Reproduce also checks the data sets'
// options, the grasp table and the output folder before any output.
bool IsValid(const ReproduceOptions& options, std::string* error);
// The actions per class for training, validation and test.
SplitOptions SplitOf(const ReproduceOptions& options);

// What a run reports while it works. The command line prints kDataset,
// kRepeatDone and kWarning lines, draws a bar for kGenerating and shows
// kStatus lines unless --quiet.
struct ReproduceEvent {
  enum class Kind {
    kGenerating,  // a data set is being generated: `text` its name, `done` of `total` frames
    kDataset,     // a data set is ready (read from the cache or generated): `text` says which
    kStatus,      // one step of a repeat finished: `text`
    kRepeatDone,  // a repeat of an experiment finished (`done` of `total` repeats): `text`
    kWarning,     // a cached file was unusable and is made again: `text`
  };
  Kind kind = Kind::kStatus;
  std::string text;
  long done = 0, total = 0;
};
using ReproduceProgress = std::function<void(const ReproduceEvent&)>;

// Thrown when `cancelled` returned true: the runs finished so far are cached
// (a rerun reuses them) and no results.json is written.
class ReproduceCancelled : public Error {
 public:
  using Error::Error;
};

struct ReproduceSummary {
  double seconds = 0;            // the whole run
  int threads = 0;               // worker threads used
  long runs_reused = 0, runs_computed = 0;
  std::filesystem::path runs_dir;  // <cache>/runs
  size_t predictions_files = 0;
  std::vector<std::string> written;  // report.md, pictures, results.json: relative to out
  // Per (data set, experiment) in run order: RMS and E_SEL, mean +- sd over
  // repeats per method beside the paper's figures, as plain text.
  std::vector<std::string> tables;
  nlohmann::json results;  // what results.json holds (docs/data-format.md)
};

// Runs everything; throws Error naming the option or file at fault before
// any output when an option is bad, ReproduceCancelled when cancelled.
// `progress` and `cancelled` may be empty. They are never called
// concurrently: on the calling thread, except kGenerating, which comes from
// the generator's worker threads one at a time.
ReproduceSummary Reproduce(const ReproduceOptions& options, const ReproduceProgress& progress = nullptr,
                           const std::function<bool()>& cancelled = nullptr);

}  // namespace grasptune
