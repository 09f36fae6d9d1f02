// The commands end to end, in process.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli/cli.h"
#include "dataset/dataset.h"
#include "util/atomic_file.h"
#include "util/image.h"
#include "util/json_text.h"
#include "pose/angles.h"
#include "../common/test_support.h"

namespace grasptune {
namespace {
namespace fs = std::filesystem;

int RunArgs(std::vector<std::string> args) {
  args.insert(args.begin(), "grasptune");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return RunCli(int(argv.size()), argv.data());
}

fs::path Dir() {
  return test_support::TestTempDir();
}

const std::vector<std::string> kSmall = {"--classes", "PG,WH", "--views=-40,40", "--actions", "2",
                                         "--frames", "8", "--size", "24x33", "--supersample", "1",
                                         "-q"};

std::vector<std::string> Generate(const fs::path& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> args{"generate", "-o", out.string()};
  args.insert(args.end(), kSmall.begin(), kSmall.end());
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// Generates one small set shared by the tests that only read it.
const fs::path& SharedSet() {
  static const fs::path path = [] {
    fs::path p = Dir() / "shared.h5";
    EXPECT_EQ(RunArgs(Generate(p)), 0);
    return p;
  }();
  return path;
}

TEST(GenerateCommand, WritesTheRequestedSet) {
  const Dataset d = ReadDataset(SharedSet());
  EXPECT_EQ(d.size(), 2u * 2 * 2 * 8);
  EXPECT_EQ(d.width, 24);
  EXPECT_EQ(d.height, 33);
  EXPECT_EQ(d.class_names, (std::vector<std::string>{"PG", "WH"}));
  EXPECT_EQ(ParseJson(d.generator_options_json)["frames"].get<int>(), 8);
}

TEST(GenerateCommand, DatasetPicksTheProtocolAndOptionsOverrideIt) {
  // Default: the paper protocol, one pen cup and one tennis ball.
  const Dataset paper = ReadDataset(SharedSet());
  EXPECT_EQ(ParseJson(paper.generator_options_json)["dataset"].get<std::string>(), "paper");
  ASSERT_EQ(paper.objects.size(), 4u);
  for (const ActionObject& o : paper.objects) EXPECT_EQ(o.size_mm, o.grasp_class == 0 ? 80.f : 67.f);
  const fs::path varied = Dir() / "varied.h5";
  ASSERT_EQ(RunArgs(Generate(varied, {"--dataset", "varied", "--noise-deg", "2"})), 0);
  const Dataset v = ReadDataset(varied);
  const auto j = ParseJson(v.generator_options_json);
  EXPECT_EQ(j["dataset"].get<std::string>(), "varied");
  EXPECT_EQ(j["sensor_noise_deg"].get<int>(), 2);
  EXPECT_EQ(j["actions"].get<int>(), 2);
  EXPECT_NE(v.FindObject(0, 0)->size_mm, v.FindObject(0, 1)->size_mm);
  fs::remove(varied);
  EXPECT_EQ(RunArgs(Generate(Dir() / "bad.h5", {"--dataset", "nope"})), 1);
  EXPECT_EQ(RunArgs(Generate(Dir() / "bad.h5", {"--classes", "LP"})), 1);  // paper holds PG and WH
  EXPECT_FALSE(fs::exists(Dir() / "bad.h5"));
}

TEST(GenerateCommand, ThreadCountDoesNotChangeTheFile) {
  fs::path a = Dir() / "t1.h5", b = Dir() / "t2.h5";
  ASSERT_EQ(RunArgs(Generate(a, {"--threads", "1"})), 0);
  ASSERT_EQ(RunArgs(Generate(b, {"--threads", "2"})), 0);
  EXPECT_EQ(ReadFile(a, "a"), ReadFile(b, "b"));
}

TEST(GenerateCommand, BadInputFailsBeforeWorkAndLeavesNoFile) {
  const fs::path out = Dir() / "bad.h5";
  EXPECT_EQ(RunArgs(Generate(out, {"--classes", "PG,NOPE"})), 1);
  EXPECT_EQ(RunArgs(Generate(out, {"--views=10:5:0"})), 1);
  EXPECT_EQ(RunArgs(Generate(out, {"--views=a,b"})), 1);
  EXPECT_EQ(RunArgs(Generate(out, {"--size", "98by135"})), 1);
  EXPECT_EQ(RunArgs(Generate(out, {"--actions", "0"})), 1);
  EXPECT_EQ(RunArgs(Generate(out, {"--hand", "/nonexistent/hand.glb"})), 1);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(RunArgs(Generate("/nonexistent_dir/x.h5")), 1);
  EXPECT_FALSE(fs::exists("/nonexistent_dir"));
  for (const auto& e : fs::directory_iterator(Dir()))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(GenerateCommand, AugmentIsRecordedAndBadBoundsAreRefused) {
  const fs::path out = Dir() / "augmented.h5";
  ASSERT_EQ(RunArgs(Generate(out, {"--augment", "--augment-roll-deg", "3", "--augment-background", "0"})), 0);
  const auto j = ParseJson(ReadDataset(out).generator_options_json);
  ASSERT_TRUE(j.contains("augment"));
  EXPECT_EQ(j["augment"]["shift_px"].get<double>(), 6);  // --augment's own
  EXPECT_EQ(j["augment"]["roll_deg"].get<double>(), 3);  // given
  EXPECT_EQ(j["augment"]["background_max"].get<int>(), 0);
  EXPECT_FALSE(ParseJson(ReadDataset(SharedSet()).generator_options_json).contains("augment"));
  const fs::path bad = Dir() / "bad.h5";
  EXPECT_EQ(RunArgs(Generate(bad, {"--augment-roll-deg", "40"})), 1);
  EXPECT_EQ(RunArgs(Generate(bad, {"--augment", "--augment-shift-px", "-2"})), 1);
  EXPECT_EQ(RunArgs(Generate(bad, {"--augment-background", "300"})), 1);
  EXPECT_FALSE(fs::exists(bad));
}

TEST(PreviewCommand, WritesALabelledSheet) {
  const fs::path png = Dir() / "sheet.png";
  ASSERT_EQ(RunArgs({"preview", SharedSet().string(), "-o", png.string(), "--actions", "2",
                 "--frames", "3"}),
            0);
  const GrayImage sheet = ReadPngGray(png);
  // 2 classes x 2 actions rows of 33 px and 2 views x 3 frames of 24 px, plus labels.
  EXPECT_GT(sheet.width, 6 * 24);
  EXPECT_GT(sheet.height, 4 * 33);
  EXPECT_LT(sheet.height, 4 * 33 + 100);
}

TEST(PreviewCommand, BadInputIsAnError) {
  const fs::path png = Dir() / "none.png";
  EXPECT_EQ(RunArgs({"preview", "/nonexistent/x.h5", "-o", png.string()}), 1);
  EXPECT_EQ(RunArgs({"preview", SharedSet().string(), "-o", png.string(), "--frames", "0"}), 1);
  EXPECT_FALSE(fs::exists(png));
}

TEST(StatsCommand, WritesJson) {
  const fs::path json = Dir() / "stats.json";
  ASSERT_EQ(RunArgs({"stats", SharedSet().string(), "--json", json.string()}), 0);
  auto j = ParseJson(ReadFile(json, "stats"));
  EXPECT_EQ(j["overall"]["actions"].get<int>(), 4);
  EXPECT_EQ(j["classes"].size(), 2u);
  const double share = j["overall"]["pc12_share"];
  EXPECT_GT(share, 0);
  EXPECT_LE(share, 1 + 1e-12);
}

TEST(StatsCommand, BadInputIsAnError) {
  const fs::path junk = Dir() / "junk.h5";
  WriteFileAtomic(junk, "not hdf5");
  EXPECT_EQ(RunArgs({"stats", junk.string()}), 1);
  EXPECT_EQ(RunArgs({"stats", "/nonexistent/x.h5"}), 1);
}

// train -> estimate end to end on a tiny set: a right-sized PNG gives one CSV
// row per image, the same on a second run; a wrongly sized image is an error
// that names the input and leaves no CSV behind.
TEST(EstimateCommand, TrainEstimateAnyPngAndWrongDataSetSize) {
  const fs::path data = Dir() / "est.h5", model = Dir() / "est.gtm";
  ASSERT_EQ(RunArgs({"generate", "-o", data.string(), "--classes", "PG,WH", "--views=0",
                     "--actions", "3", "--frames", "8", "--size", "24x33", "--supersample", "1",
                     "-q"}),
            0);
  // Raw frames: a PNG of another size is fitted to the model's (with the
  // image normalisation of preset best it is measured instead; large_frame_test.py).
  ASSERT_EQ(RunArgs({"train", data.string(), "--classes", "PG,WH", "--views=0", "--split",
                     "1/1/1", "--components", "5", "--quick", "--preset", "no-frame-normalisation", "-q", "-o",
                     model.string()}),
            0);
  const Dataset d = ReadDataset(data);
  GrayImage frame(d.width, d.height);
  std::copy(d.image(5), d.image(5) + d.pixels_per_image(), frame.pixels.begin());
  const fs::path png = Dir() / "frame.png", csv1 = Dir() / "a.csv", csv2 = Dir() / "b.csv";
  WritePng(png, frame);
  ASSERT_EQ(RunArgs({"estimate", model.string(), png.string(), "--csv", csv1.string()}), 0);
  ASSERT_EQ(RunArgs({"estimate", model.string(), png.string(), "--csv", csv2.string()}), 0);
  const std::string rows = ReadFile(csv1, "csv");
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 2);  // header + one image
  EXPECT_EQ(rows, ReadFile(csv2, "csv"));

  // Another size and colour: the frame doubled (each pixel a 2x2 block) and
  // as RGB fits back to the same pixels, so to the same estimate.
  RgbImage doubled(2 * d.width, 2 * d.height);
  for (int y = 0; y < doubled.height; ++y)
    for (int x = 0; x < doubled.width; ++x) {
      uint8_t* p = doubled.at(x, y);
      p[0] = p[1] = p[2] = frame.at(x / 2, y / 2);
    }
  const fs::path big = Dir() / "big.png", csv3 = Dir() / "c.csv";
  WritePng(big, doubled);
  ASSERT_EQ(RunArgs({"estimate", model.string(), big.string(), "--csv", csv3.string()}), 0);
  std::string fitted = ReadFile(csv3, "csv");
  const size_t at = fitted.find(big.string());
  ASSERT_NE(at, std::string::npos);
  fitted.replace(at, big.string().size(), png.string());
  EXPECT_EQ(fitted, rows);

  // A data set of another size is still an error, and leaves no output.
  const fs::path other = Dir() / "other.h5", csv4 = Dir() / "d.csv";
  ASSERT_EQ(RunArgs({"generate", "-o", other.string(), "--classes", "PG", "--views=0", "--actions", "1",
                     "--frames", "3", "--size", "25x33", "--supersample", "1", "-q"}),
            0);
  EXPECT_EQ(RunArgs({"estimate", model.string(), other.string(), "--csv", csv4.string()}), 1);
  EXPECT_FALSE(fs::exists(csv4));
  EXPECT_EQ(RunArgs({"estimate", data.string(), png.string()}), 1);  // not a model file
  // eval --perturb: ROBUST's perturbation of the test frames changes the
  // metrics written; an unknown name is an error before any work.
  const fs::path plain_json = Dir() / "plain.json", blurred_json = Dir() / "blurred.json";
  ASSERT_EQ(RunArgs({"eval", model.string(), data.string(), "--json", plain_json.string()}), 0);
  ASSERT_EQ(RunArgs({"eval", model.string(), data.string(), "--perturb", "shift-x-6", "--json",
                     blurred_json.string()}),
            0);
  EXPECT_NE(ReadFile(plain_json, "plain"), ReadFile(blurred_json, "perturbed"));
  EXPECT_EQ(RunArgs({"eval", model.string(), data.string(), "--perturb", "sideways"}), 1);
}

// estimate --json gives each angle's SD; --mixture the selected module's
// kernels, whose most probable one has that SD and whose moments give
// mixture_sd. info describes the same model's modules and split.
TEST(EstimateCommand, JsonUncertaintyAndInfo) {
  const fs::path data = Dir() / "sd.h5", model = Dir() / "sd.gtm", json = Dir() / "sd.json",
                 info = Dir() / "info.json";
  ASSERT_EQ(RunArgs({"generate", "-o", data.string(), "--classes", "PG,WH", "--views=0", "--actions", "3",
                     "--frames", "8", "--size", "24x33", "--supersample", "1", "-q"}),
            0);
  ASSERT_EQ(RunArgs({"train", data.string(), "--classes", "PG,WH", "--views=0", "--split", "1/1/1",
                     "--components", "5", "--quick", "-q", "-o", model.string()}),
            0);
  EXPECT_EQ(RunArgs({"estimate", model.string(), data.string(), "--mixture"}), 1);  // needs --json
  ASSERT_EQ(RunArgs({"estimate", model.string(), data.string(), "--json", json.string(), "--mixture"}), 0);
  const auto rows = ParseJson(ReadFile(json, "json"))["estimates"];
  ASSERT_EQ(rows.size(), 48u);
  for (const auto& row : rows) {
    const auto& kernels = row["mixture"];
    ASSERT_EQ(kernels.size(), 4u);  // the quick grid's K
    size_t best = 0;
    for (size_t k = 1; k < kernels.size(); ++k)
      if (kernels[k]["prior"].get<double>() > kernels[best]["prior"].get<double>()) best = k;
    for (int j = 0; j < 16; ++j) {
      const std::string name(AngleNames()[j]);
      EXPECT_EQ(row["angle_sd"][name].get<float>(), kernels[best]["sd"][j].get<float>());
      EXPECT_NEAR(row["angles"][name].get<double>(), kernels[best]["mean"][j].get<double>(), 1e-2);
      double mean = 0, var = 0;
      for (const auto& k : kernels) mean += k["prior"].get<double>() * k["mean"][j].get<double>();
      for (const auto& k : kernels) {
        const double s = k["sd"][j].get<double>(), d = k["mean"][j].get<double>() - mean;
        var += k["prior"].get<double>() * (s * s + d * d);
      }
      EXPECT_NEAR(row["mixture_sd"][name].get<double>(), std::sqrt(var), 1e-4 * std::sqrt(var) + 1e-6);
      EXPECT_GT(row["angle_sd"][name].get<double>(), 0);
    }
  }
  ASSERT_EQ(RunArgs({"info", model.string(), "--json", info.string()}), 0);
  const auto d = ParseJson(ReadFile(info, "json"));
  ASSERT_EQ(d["modules"].size(), 2u);
  EXPECT_EQ(d["modules"][0]["label"].get<std::string>(), "PG@0");
  EXPECT_EQ(d["modules"][1]["mdn"]["kernels"].get<int>(), 4);
  EXPECT_EQ(d["modules"][1]["mdn"]["grid"].size(), 1u);
  EXPECT_EQ(d["features"]["components"].get<int>(), 5);
  EXPECT_EQ(d["info"]["split"]["split"].get<std::string>(), "1/1/1");
  EXPECT_EQ(d["info"]["dataset"]["generator_options"]["frames"].get<int>(), 8);
  EXPECT_EQ(RunArgs({"info", data.string()}), 1);  // not a model file
  EXPECT_EQ(RunArgs({"info", (Dir() / "missing.gtm").string()}), 1);
}

TEST(ReproduceCommand, BadOptionsFailBeforeWorkAndLeaveNoOutput) {
  const fs::path out = Dir() / "reproduce-bad", cache = Dir() / "reproduce-cache";
  auto run = [&](std::vector<std::string> extra) {
    std::vector<std::string> args{"reproduce", "--out", out.string(), "--cache", cache.string(), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    return RunArgs(args);
  };
  EXPECT_EQ(run({"--repeats", "0"}), 1);
  EXPECT_EQ(run({"--methods", "action-tuned,svm"}), 1);
  EXPECT_EQ(run({"--preset", "fancy"}), 1);
  EXPECT_EQ(run({"--datasets", "paper,nope"}), 1);
  EXPECT_EQ(run({"--split", "5/5"}), 1);
  EXPECT_EQ(run({"--views", "a,b"}), 1);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(cache));
}

TEST(TrainCommand, UnknownPresetIsAnError) {
  const fs::path data = Dir() / "preset.h5", model = Dir() / "preset.gtm";
  ASSERT_EQ(RunArgs(Generate(data)), 0);
  EXPECT_EQ(RunArgs({"train", data.string(), "-o", model.string(), "--preset", "fancy", "-q"}), 1);
  EXPECT_FALSE(fs::exists(model));
  EXPECT_EQ(RunArgs({"train", data.string(), "-o", model.string(), "--mdn-skip", "pooled", "-q"}), 1);
  EXPECT_FALSE(fs::exists(model));
}

TEST(Cli, UsageErrorsExitOneAndHelpExitsZero) {
  const fs::path out = Dir() / "usage.h5";
  EXPECT_EQ(RunArgs({"generate", "-o", out.string(), "--no-such-option"}), 1);
  EXPECT_EQ(RunArgs({"generate", "--classes", "PG"}), 1);  // -o missing
  EXPECT_EQ(RunArgs({"generate", "-o", out.string(), "--actions", "many"}), 1);
  EXPECT_EQ(RunArgs({"no-such-command"}), 1);
  EXPECT_EQ(RunArgs({}), 1);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(RunArgs({"generate", "--help"}), 0);
  EXPECT_EQ(RunArgs({"--version"}), 0);
}

// Removes the scratch directory when all tests are done.
class CleanUp : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(Dir(), ec);
  }
};
const auto* const kCleanUp = ::testing::AddGlobalTestEnvironment(new CleanUp);

}  // namespace
}  // namespace grasptune
