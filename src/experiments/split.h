#pragma once
// The paper's protocol splits by action, not by frame: per grasp class a seeded
// choice of training, validation and test actions, the same actions for every
// viewpoint (so a test action is never seen from another angle in training).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace grasptune {

struct SplitOptions {
  int train = 5, validation = 5, test = 10;  // actions per class
  int total() const { return train + validation + test; }
  bool IsValid(std::string* error) const;
  std::string ToString() const;  // "5/5/10"
};

// Parses "TRAIN/VAL/TEST" such as "5/5/10"; throws Error naming `option`.
SplitOptions ParseSplit(const std::string& text, const std::string& option);

enum class SplitPart { kTrain, kValidation, kTest, kUnused };
const char* SplitPartToString(SplitPart p);

struct ActionSplit {
  SplitOptions options;
  uint64_t seed = 0;
  // Class name -> sorted action indices of each part.
  std::map<std::string, std::vector<int>> train, validation, test;

  SplitPart PartOf(const std::string& grasp_class, int action) const;
  nlohmann::json ToJson() const;
  // Throws Error naming `source` when the JSON is not a split.
  static ActionSplit FromJson(const nlohmann::json& j, const std::string& source);
};

// `actions_per_class`: class name -> number of actions available. Each class is
// shuffled by its own generator seeded from (seed, class name), so adding a
// class does not change the split of the others. Throws Error when a class has
// fewer actions than the split needs.
ActionSplit MakeSplit(const std::map<std::string, int>& actions_per_class, const SplitOptions& options,
                      uint64_t seed);

}  // namespace grasptune
