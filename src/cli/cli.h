#pragma once
// The `grasptune` command line. Each subcommand lives in its own file and
// registers itself on the top-level CLI11 app through an Add*Command function.
//
// CLI11's header is included by the command files, not here: the CLI's tests
// include this header for the parsers below and need none of CLI11.
#include <string>
#include <utility>
#include <vector>

#include "cli/run_cli.h"

namespace CLI {
class App;
}  // namespace CLI

namespace grasptune {

// Each Add*Command adds a subcommand; its callback runs the command and throws
// grasptune::Error on bad input (RunCli prints it and returns 1).
void AddGenerateCommand(CLI::App& app);
void AddPreviewCommand(CLI::App& app);
void AddStatsCommand(CLI::App& app);
void AddTrainCommand(CLI::App& app);
void AddEvalCommand(CLI::App& app);
void AddEstimateCommand(CLI::App& app);
void AddInfoCommand(CLI::App& app);
void AddReproduceCommand(CLI::App& app);

// Parses "start:step:stop" (inclusive) or "a,b,c" into values; throws Error
// naming `option` when empty or malformed.
std::vector<double> ParseRange(const std::string& text, const std::string& option);
// Parses "WxH" into width and height.
std::pair<int, int> ParseSize(const std::string& text, const std::string& option);
std::vector<std::string> SplitList(const std::string& text);
// --features help: every registered feature extractor with its description.
std::string FeatureHelp();

}  // namespace grasptune
