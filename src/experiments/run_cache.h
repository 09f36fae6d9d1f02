#pragma once
// Finished runs of `grasptune reproduce`, kept so that a rerun with the same
// options (after an interruption, or to write another report) reuses them.
// One run is one (data set, experiment, method, preset, repeat); its key is a
// hash of everything that determines its outputs: the data set's generator
// options, the experiment, the method and preset, the repeat, the protocol
// options that reach training (seed, split, quick, features, components) and
// the code that computes it (grasptune's version and a hash of the running
// executable). The thread count is not part of it: it does not change results.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "experiments/experiment.h"
#include "experiments/protocol.h"

namespace grasptune {

struct RunKey {
  std::string dataset;               // "paper"
  std::string dataset_options_json;  // the generator options the data set is keyed by
  ExperimentSpec experiment;
  MethodSpec method;
  int repeat = 0;
  std::string code;  // CodeIdentity() in the command; tests pass their own
};

// The canonical JSON the hash is taken of, and the hash itself.
std::string RunKeyJson(const RunKey& key, const ProtocolOptions& options);
uint64_t RunKeyHash(const RunKey& key, const ProtocolOptions& options);
// "<data set>-<experiment>-<method>-<preset>-r<repeat>-<hash>.run"
std::string RunCacheFileName(const RunKey& key, const ProtocolOptions& options);

// grasptune's version and an FNV-1a hash of /proc/self/exe (the version alone
// where the executable cannot be read).
const std::string& CodeIdentity();

// Every field of a MethodRun, exactly (doubles as their bytes): a run read
// back gives the same results.json, report and predictions files.
std::string SerializeRun(const MethodRun& run);
// Throws Error naming `source` when the bytes are not a whole run.
MethodRun DeserializeRun(const std::string& bytes, const std::string& source);

// The cached run at `path`, or nothing when there is none or it is unusable
// (then `why` says why, when given).
std::optional<MethodRun> LoadCachedRun(const std::filesystem::path& path, std::string* why = nullptr);
void SaveCachedRun(const std::filesystem::path& path, const MethodRun& run);  // atomic

}  // namespace grasptune
