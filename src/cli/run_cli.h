#pragma once
// The entry of the `grasptune` command line (cli/cli.cpp), without CLI11's
// header: all that main.cpp needs.
namespace grasptune {

// Runs the command line and returns the exit status (1 on bad input, after
// printing the error).
int RunCli(int argc, char** argv);

}  // namespace grasptune
