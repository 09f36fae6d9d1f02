// Reproduce as a library call: options checked before any output, progress
// reported, a cancelled run resumed from the cache, results.json equal to the
// summary's results.
#include "reproduce/reproduce.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "../common/test_support.h"
#include "util/json_text.h"

namespace grasptune {
namespace {

namespace fs = std::filesystem;

ReproduceOptions Tiny(const fs::path& dir) {
  ReproduceOptions o;
  o.out = (dir / "out").string();
  o.cache = (dir / "cache").string();
  o.datasets = {"paper"};
  o.methods = {"mean-pose", "action-tuned"};
  o.presets = {"best"};
  o.experiments = {"DA-TEST"};
  o.actions = 6;
  o.frames = 3;
  o.views = {0};
  o.split_train = 2, o.split_validation = 1, o.split_test = 3;
  o.components = 4;
  o.quick = true;
  o.repeats = 2;
  return o;
}

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Reproduce, BadOptionsFailBeforeAnyOutput) {
  const fs::path dir = test_support::TestTempDir() / "reproduce-bad";
  fs::remove_all(dir);
  auto fails = [&](auto change) {
    ReproduceOptions o = Tiny(dir);
    change(o);
    EXPECT_THROW(Reproduce(o), Error);
  };
  fails([](ReproduceOptions& o) { o.repeats = 0; });
  fails([](ReproduceOptions& o) { o.methods = {"svm"}; });
  fails([](ReproduceOptions& o) { o.presets = {"fancy"}; });
  fails([](ReproduceOptions& o) { o.presets = {}; });
  fails([](ReproduceOptions& o) { o.datasets = {"nope"}; });
  fails([](ReproduceOptions& o) { o.experiments = {"DX-TEST"}; });
  fails([](ReproduceOptions& o) { o.split_train = 0; });
  fails([](ReproduceOptions& o) { o.scatter = "wobbly"; });
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_FALSE(fs::exists(dir / "cache"));
}

TEST(Reproduce, CancelledRunResumesAndWritesWhatItReturns) {
  const fs::path dir = test_support::TestTempDir() / "reproduce-library";
  fs::remove_all(dir);
  const ReproduceOptions o = Tiny(dir);
  // Cancelled when the first repeat is done: its runs are cached, no results.json.
  int repeats_done = 0;
  std::vector<ReproduceEvent::Kind> kinds;
  auto progress = [&](const ReproduceEvent& e) {
    kinds.push_back(e.kind);
    if (e.kind == ReproduceEvent::Kind::kRepeatDone) {
      ++repeats_done;
      EXPECT_EQ(e.done, repeats_done);
      EXPECT_EQ(e.total, 2);
    }
  };
  EXPECT_THROW(Reproduce(o, progress, [&] { return repeats_done == 1; }), ReproduceCancelled);
  EXPECT_EQ(repeats_done, 1);
  EXPECT_FALSE(fs::exists(fs::path(o.out) / "results.json"));
  EXPECT_NE(std::find(kinds.begin(), kinds.end(), ReproduceEvent::Kind::kGenerating), kinds.end());
  EXPECT_NE(std::find(kinds.begin(), kinds.end(), ReproduceEvent::Kind::kDataset), kinds.end());

  repeats_done = 0;
  const ReproduceSummary s = Reproduce(o, progress);
  EXPECT_EQ(repeats_done, 2);
  EXPECT_EQ(s.runs_reused, 2);  // both methods of repeat 1
  EXPECT_EQ(s.runs_computed, 2);
  EXPECT_EQ(s.predictions_files, 4u);
  EXPECT_EQ(s.tables.size(), 1u);
  EXPECT_NE(std::find(s.written.begin(), s.written.end(), "report.md"), s.written.end());
  EXPECT_EQ(Read(fs::path(o.out) / "results.json"), DumpJson(s.results, 1) + "\n");
  EXPECT_EQ(s.results["experiments"].size(), 2u);
  EXPECT_TRUE(fs::exists(fs::path(o.out) / "paper/DA-TEST/mean-pose-best/repeat-1.csv"));
  // results.md (docs/results.md's source): per method the mean over the test
  // sets of results.json's per-set means, with the smallest and largest.
  const std::string page = Read(fs::path(o.out) / "results.md");
  EXPECT_NE(std::find(s.written.begin(), s.written.end(), "results.md"), s.written.end());
  for (const auto& e : s.results["experiments"]) {
    std::vector<double> rms;
    for (const auto& row : e["summary"]) rms.push_back(row["rms_mean"].get<double>());
    ASSERT_EQ(rms.size(), 2u);
    const std::string label = e["method"].get<std::string>();
    const std::string want = fmt::format("| {} | {:.3f} ({:.3f}-{:.3f}) |", label, (rms[0] + rms[1]) / 2,
                                         std::min(rms[0], rms[1]), std::max(rms[0], rms[1]));
    EXPECT_NE(page.find(want), std::string::npos) << want << "\n" << page;
  }
  EXPECT_EQ(page.find(" s."), std::string::npos) << "no timings: the page is the same for the same run";

  // The same options again: everything from the cache, the same results but the timings.
  const ReproduceSummary again = Reproduce(o);
  EXPECT_EQ(again.runs_computed, 0);
  auto untimed = [](nlohmann::json j) {
    j.erase("seconds");
    for (auto& e : j["experiments"])
      for (auto& r : e["runs"]) r.erase("seconds");
    return j;
  };
  EXPECT_EQ(untimed(s.results), untimed(again.results));
}

}  // namespace
}  // namespace grasptune
