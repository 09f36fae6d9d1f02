#include "experiments/results_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "util/error.h"
#include "util/atomic_file.h"
#include "util/json_text.h"
#include "../common/test_support.h"

namespace grasptune {
namespace {

std::vector<Prediction> RandomPredictions() {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0, 20);
  std::vector<Prediction> out;
  for (double view : {-20.0, 0.0, 20.0})
    for (int i = 0; i < 30; ++i) {
      Prediction p;
      p.action = i / 10;
      p.frame = i % 10;
      p.true_class = "PG";
      p.true_view = view;
      p.selected_class = i % 7 == 0 ? "WH" : "PG";
      p.selected_view = i % 5 == 0 ? 0 : view;
      for (int j = 0; j < kNumAngles; ++j) {
        p.truth[j] = float(g(rng));  // the data set stores float32 angles
        p.estimate[j] = float(p.truth[j] + 0.3 * g(rng));
      }
      out.push_back(p);
    }
  return out;
}

// What acceptance checks: metrics recomputed from predictions.csv agree with
// the figures we report (here the JSON rows made from the same predictions).
TEST(ResultsFiles, MetricsRecomputedFromCsvAgreeWithJson) {
  const auto preds = RandomPredictions();
  auto has_module = [](const std::string&, double v) { return v != 20.0; };
  const auto rows = ComputeMetrics(preds, has_module);
  const auto path = test_support::TestTempDir() / "predictions.csv";
  WritePredictionsCsv(path, preds);
  const auto back = ReadPredictionsCsv(path);
  std::filesystem::remove(path);
  ASSERT_EQ(back.size(), preds.size());
  const auto again = ComputeMetrics(back, has_module);
  ASSERT_EQ(again.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    nlohmann::json a = GroupToJson("DV-TEST-1", rows[i]), b = GroupToJson("DV-TEST-1", again[i]);
    EXPECT_EQ(DumpJson(a["frames"]), DumpJson(b["frames"]));
    EXPECT_NEAR(a["rms"].get<double>(), b["rms"].get<double>(), 1e-9);
    EXPECT_NEAR(a["enorm_mean"].get<double>(), b["enorm_mean"].get<double>(), 1e-7);
    EXPECT_NEAR(a["enorm_std"].get<double>(), b["enorm_std"].get<double>(), 1e-7);
    EXPECT_EQ(DumpJson(a["esel_pct"]), DumpJson(b["esel_pct"]));
    EXPECT_EQ(DumpJson(a["paper"]["rms"]), DumpJson(b["paper"]["rms"]));
  }
  EXPECT_TRUE(GroupToJson("DV-TEST-1", rows[2])["esel_pct"].is_null());  // view 20: no module
  EXPECT_NEAR(GroupToJson("DV-TEST-1", rows[1])["paper"]["rms"].get<double>(), 0.02, 1e-12);  // Table 5, 0 deg
}

TEST(ResultsFiles, TablesShowOursBesideThePaper) {
  const auto rows = ComputeMetrics(RandomPredictions(), [](const std::string&, double) { return true; });
  const std::string t = FormatComparisonTable("DV-TEST-1", rows);
  EXPECT_NE(t.find("Table 5"), std::string::npos);
  EXPECT_NE(t.find("9.1 +- 9"), std::string::npos);  // the paper's 0 deg E_NORM
  EXPECT_NE(FormatComparisonMarkdown("DV-TEST-1", rows).find("| PG 0 deg |"), std::string::npos);
}

TEST(ResultsFiles, MalformedCsvIsAnError) {
  const auto path = test_support::TestTempDir() / "bad_predictions.csv";
  WriteFileAtomic(path, "hello\n1,2\n");
  EXPECT_THROW(ReadPredictionsCsv(path), Error);
  std::filesystem::remove(path);
  EXPECT_THROW(ReadPredictionsCsv("/nonexistent/p.csv"), Error);
}

}  // namespace
}  // namespace grasptune
