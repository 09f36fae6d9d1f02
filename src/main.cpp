#include "cli/run_cli.h"

int main(int argc, char** argv) { return grasptune::RunCli(argc, argv); }
