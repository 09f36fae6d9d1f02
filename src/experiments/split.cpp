#include "experiments/split.h"

#include <algorithm>
#include <cstdio>
#include <random>

#include "bank/seeds.h"
#include "util/error.h"
#include "util/random_bits.h"

namespace grasptune {

bool SplitOptions::IsValid(std::string* error) const {
  if (train < 1 || validation < 1 || test < 1) {
    if (error) *error = "every part of the split needs at least one action, got " + ToString();
    return false;
  }
  return true;
}

std::string SplitOptions::ToString() const {
  return std::to_string(train) + "/" + std::to_string(validation) + "/" + std::to_string(test);
}

SplitOptions ParseSplit(const std::string& text, const std::string& option) {
  SplitOptions s;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d/%d/%d%c", &s.train, &s.validation, &s.test, &extra) != 3)
    Fail("{}: expected TRAIN/VAL/TEST action counts such as 5/5/10, got '{}'", option, text);
  std::string why;
  if (!s.IsValid(&why)) Fail("{}: {}", option, why);
  return s;
}

const char* SplitPartToString(SplitPart p) {
  switch (p) {
    case SplitPart::kTrain: return "train";
    case SplitPart::kValidation: return "validation";
    case SplitPart::kTest: return "test";
    case SplitPart::kUnused: return "unused";
  }
  return "?";
}

namespace {
bool Contains(const std::map<std::string, std::vector<int>>& m, const std::string& c, int a) {
  auto it = m.find(c);
  return it != m.end() && std::binary_search(it->second.begin(), it->second.end(), a);
}
}  // namespace

SplitPart ActionSplit::PartOf(const std::string& grasp_class, int action) const {
  if (Contains(train, grasp_class, action)) return SplitPart::kTrain;
  if (Contains(validation, grasp_class, action)) return SplitPart::kValidation;
  if (Contains(test, grasp_class, action)) return SplitPart::kTest;
  return SplitPart::kUnused;
}

nlohmann::json ActionSplit::ToJson() const {
  return {{"split", options.ToString()}, {"seed", seed}, {"train", train},
          {"validation", validation}, {"test", test}};
}

ActionSplit ActionSplit::FromJson(const nlohmann::json& j, const std::string& source) {
  try {
    ActionSplit s;
    s.options = ParseSplit(j.at("split").get<std::string>(), source + ": split");
    s.seed = j.at("seed").get<uint64_t>();
    s.train = j.at("train").get<std::map<std::string, std::vector<int>>>();
    s.validation = j.at("validation").get<std::map<std::string, std::vector<int>>>();
    s.test = j.at("test").get<std::map<std::string, std::vector<int>>>();
    return s;
  } catch (const nlohmann::json::exception& e) {
    Fail("{}: malformed action split ({})", source, e.what());
  }
}

ActionSplit MakeSplit(const std::map<std::string, int>& actions_per_class, const SplitOptions& options,
                      uint64_t seed) {
  std::string why;
  if (!options.IsValid(&why)) Fail("split: {}", why);
  ActionSplit s;
  s.options = options;
  s.seed = seed;
  for (const auto& [name, count] : actions_per_class) {
    if (count < options.total())
      Fail("split {}: class {} has only {} actions, the split needs {}", options.ToString(), name, count,
           options.total());
    std::vector<int> order(count);
    for (int i = 0; i < count; ++i) order[i] = i;
    // Portable Fisher-Yates (util/random_bits.h): the split must be the same
    // everywhere for one seed.
    std::mt19937_64 rng(DeriveSeed(seed, "split:" + name));
    FisherYatesShuffle(order, [&rng](uint64_t k) { return rng() % k; });
    auto take = [&](int from, int n) {
      std::vector<int> v(order.begin() + from, order.begin() + from + n);
      std::sort(v.begin(), v.end());
      return v;
    };
    s.train[name] = take(0, options.train);
    s.validation[name] = take(options.train, options.validation);
    s.test[name] = take(options.train + options.validation, options.test);
  }
  return s;
}

}  // namespace grasptune
