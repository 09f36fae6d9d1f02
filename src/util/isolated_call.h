#pragma once
// Runs a call that may crash the process in a forked child first. Some
// third-party readers (libhdf5 1.10 above all) trust what a damaged file says
// and overrun their buffers deep inside their own code; fuzzing kept finding
// new ways. A crash in a child costs nothing but the child, so a reader can
// try a file there and, only if the child came through, read it for real.
#include <functional>
#include <string>

namespace grasptune {

// Runs `call` in a child process (one thread there: OpenMP is set to a single
// thread before `call` runs). Returns when the child finished normally. If
// `call` threw grasptune::Error in the child, throws Error with the same
// message here. If the child died (signal, abort, sanitizer report) throws
// Error "<what>: <crash_message> (<how it died>)". If fork itself fails, or
// GRASPTUNE_NO_ISOLATION=1 is set in the environment (for debuggers and
// fuzzers that want the crash in their own process), runs nothing and
// returns: the caller's own read then runs unprotected.
void RunIsolated(const std::function<void()>& call, const std::string& what, const std::string& crash_message);

}  // namespace grasptune
