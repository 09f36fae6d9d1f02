#pragma once
// The check that this CPU has the instruction set the program was built for
// (x86-64-v3: AVX2, FMA, BMI1/2, F16C, LZCNT, MOVBE and the SSE4 family),
// run before any other code of the program, so that an older CPU gets a
// message instead of SIGILL. cpu_baseline_check.cpp is built for plain
// x86-64 and uses only C functions: code of the rest of the program (built
// for the baseline) cannot run before the check.
#include <cstddef>

namespace grasptune {

// One bit a feature of the baseline, in the order of the message.
inline constexpr int kNumBaselineFeatures = 13;
// "AVX2", "FMA", ...
const char* BaselineFeatureName(int bit);
// The bits of the features this CPU (and OS) lacks; 0 where it has them all.
unsigned MissingBaselineFeatures();
// The message for a set of missing features: "grasptune was built for
// x86-64-v3 (AVX2, FMA); this CPU lacks AVX2, FMA. ..." in buf (always
// terminated); returns its length, 0 (and "") when nothing is missing.
size_t FormatBaselineMessage(unsigned missing, char* buf, size_t size);
// Whether the check runs at start-up in this build (not in GRASPTUNE_NATIVE
// builds, made for the machine they run on, nor off x86-64).
bool BaselineCheckAtStartup();
// What the start-up check found: nullptr when the CPU has the baseline (or
// the check does not run), else the message (without a final newline). The
// check runs as the first constructor of the binary it is linked into. In an
// executable (gt_cpu_check, built with GRASPTUNE_CPU_CHECK_EXITS) it prints
// the message and exits with status 1 before main; in a library (the shared
// libraries, the Python module) it only records it: a library never ends its
// host. Their entry points then refuse to run: the public API throws
// grasptune::api::Error, the Python module's import raises ImportError,
// each with this message.
const char* CpuBaselineFailure();

}  // namespace grasptune
