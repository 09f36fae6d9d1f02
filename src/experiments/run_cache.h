#pragma once
// Finished runs of `grasptune reproduce`, kept so that a rerun with the same
// options (after an interruption, or to write another report) reuses them.
// One run is one (data set, experiment, method, preset, repeat); its key is a
// hash of everything that determines its outputs: the data set's generator
// options, the experiment, the method and preset, the repeat, the protocol
// options that reach training (seed, split, quick, features, components) and
// the code that computes it (grasptune's version and hashes of the running
// executable and of every grasptune library it loaded). The thread count is not part of it: it does not change results.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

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

// The code that computes a run: the executable and every grasptune library
// this process loaded (libgrasptune*.so, the Python module), from
// util/loaded_objects.h; the executable first.
std::vector<std::filesystem::path> GrasptuneObjects();
// grasptune's version and, for each object, "<file name>:<FNV-1a hash of
// its bytes>" (":unreadable" where it cannot be read).
std::string CodeIdentityOf(const std::vector<std::filesystem::path>& objects);
// CodeIdentityOf(GrasptuneObjects()), computed once per process.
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
