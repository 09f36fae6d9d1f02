#pragma once
// Runs a step that may crash the process in a helper process first. Some
// third-party readers (libhdf5 1.10 above all) trust what a damaged file says
// and overrun their buffers deep inside their own code; fuzzing kept finding
// new ways. A crash in a helper costs nothing but the helper, so a reader can
// try a file there and, only if the helper came through, read it for real.
//
// The helper is a program of its own, started with posix_spawn: a fresh
// process that inherits no lock of this one. (A fork of a threaded process
// could not read with libhdf5 while another thread held libhdf5's global
// lock: the fork's copy of that lock is never released.)
#include <filesystem>
#include <string>
#include <vector>

namespace grasptune {

struct IsolatedRun {
  std::filesystem::path program;  // the helper program (FindHelperProgram)
  std::vector<std::string> args;  // its arguments after argv[0]
  std::string what;               // the input, for messages: "data set file 'x.h5'"
  std::string crash_message;      // what a crash means: "the HDF5 library crashed reading it"
  double timeout_s = 60;          // the helper is killed after this long

  bool IsValid(std::string* error) const;
};

// Runs `run.program` with `run.args` and waits for it (at most
// run.timeout_s). The helper reports on file descriptor 3: "ok" (returns),
// "error:<message>" (throws Error with that message), anything else or no
// report is a crash: throws Error "<what>: <crash_message> (<how it died>)".
// Also throws Error when the helper cannot be started, or ran past the
// timeout (it is then killed). Its standard input and output are /dev/null,
// its standard error is this process's; LD_PRELOAD is not passed on (a
// sanitizer runtime preloaded into python3 is not the helper's).
void RunIsolated(const IsolatedRun& run);

// Whether GRASPTUNE_NO_ISOLATION=1 is set: debuggers and fuzzers that want a
// crash in their own process read without a helper.
bool IsolationSwitchedOff();

// The helper program `name`: $GRASPTUNE_HELPER_DIR/<name> if that variable
// is set, else the first that exists of <name> in the folder of the
// executable or library holding this code, its parent (the Python module's
// build/python), ../libexec/grasptune (installed lib/ or bin/) and
// ../../../libexec/grasptune (an installed Python module in
// lib/python3/dist-packages). Throws Error naming the places searched.
std::filesystem::path FindHelperProgram(const std::string& name);

// The reports a helper writes on file descriptor 3 (for helper programs).
void ReportIsolatedSuccess();
void ReportIsolatedError(const std::string& message);
void ReportIsolatedUnexpected(const std::string& message);  // not a grasptune::Error: a bug

}  // namespace grasptune
