#include "cli/cli.h"

#include <cmath>
#include <cstdio>

#include <CLI/CLI.hpp>

#include "features/feature_extractor.h"
#include "util/error.h"
#include "util/interrupt.h"
#include "util/version.h"

namespace grasptune {

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text) {
    if (c == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

std::string FeatureHelp() {
  std::string s = "Feature extractor:";
  for (const auto& [name, description] : FeatureExtractorNames()) s += fmt::format("\n  {}: {}", name, description);
  return s;
}

namespace {
double ParseNumber(const std::string& s, const std::string& option, const std::string& text) {
  try {
    size_t used = 0;
    double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    Fail("{}: '{}' is not a number (in '{}')", option, s, text);
  }
}
}  // namespace

std::vector<double> ParseRange(const std::string& text, const std::string& option) {
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    size_t start = 0, pos;
    while ((pos = text.find(':', start)) != std::string::npos) {
      parts.push_back(text.substr(start, pos - start));
      start = pos + 1;
    }
    parts.push_back(text.substr(start));
    if (parts.size() != 3) Fail("{}: expected start:step:stop, got '{}'", option, text);
    double a = ParseNumber(parts[0], option, text), step = ParseNumber(parts[1], option, text),
           b = ParseNumber(parts[2], option, text);
    if (step <= 0) Fail("{}: step must be positive in '{}'", option, text);
    for (int i = 0;; ++i) {
      double v = a + i * step;
      if (v > b + 1e-9) break;
      out.push_back(v);
      if (i > 100000) Fail("{}: range '{}' is too long", option, text);
    }
  } else {
    for (const auto& s : SplitList(text)) out.push_back(ParseNumber(s, option, text));
  }
  if (out.empty()) Fail("{}: '{}' gives no values (empty range)", option, text);
  return out;
}

std::pair<int, int> ParseSize(const std::string& text, const std::string& option) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
      w <= 0 || h <= 0 || w > 4096 || h > 4096)
    Fail("{}: expected WIDTHxHEIGHT such as 98x135, got '{}'", option, text);
  return {w, h};
}

int RunCli(int argc, char** argv) {
  CLI::App app{fmt::format(
      "grasptune {}: hand pose (16 finger joint angles) from one gray image of a grasping hand,\n"
      "with a synthetic grasping-action data engine and the action-tuned MDN module bank.",
      kVersion)};
  app.set_version_flag("--version", std::string(kVersion));
  app.require_subcommand(1);
  AddGenerateCommand(app);
  AddPreviewCommand(app);
  AddStatsCommand(app);
  AddTrainCommand(app);
  AddEvalCommand(app);
  AddEstimateCommand(app);
  AddInfoCommand(app);
  AddReproduceCommand(app);
  InstallInterruptHandlers();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error (unknown option, missing
    // or malformed argument) exits 1 like any other bad input, not with
    // CLI11's own codes (105-115).
    return app.exit(e) == 0 ? 0 : 1;
  } catch (const Error& e) {
    std::fprintf(stderr, "grasptune: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "grasptune: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace grasptune
