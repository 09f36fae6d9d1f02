// See cpu_baseline_check.h. Built with -march=x86-64 (CMakeLists.txt) and
// linked as an object into every executable and library, so its constructor
// is always there. Only C library calls: an inline C++ function used here could be the
// copy the linker keeps from a file built for x86-64-v3.
#include "cpu_baseline_check.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#if defined(__x86_64__)
#include <cpuid.h>
#endif

#if defined(__x86_64__) && defined(__AVX2__)
#error "cpu_baseline_check.cpp must be built for plain x86-64 (see CMakeLists.txt)"
#endif

namespace grasptune {
namespace {

struct Feature {
  const char* name;
  bool (*present)();
};

#if defined(__x86_64__)
// Bit `bit` of register `reg` (0 EAX, 1 EBX, 2 ECX, 3 EDX) of CPUID leaf
// `leaf`: for the features whose names clang 14's __builtin_cpu_supports
// does not know (F16C, LZCNT, MOVBE).
bool CpuidBit(unsigned leaf, int reg, int bit) {
  unsigned r[4] = {0, 0, 0, 0};
  if (!__get_cpuid(leaf, &r[0], &r[1], &r[2], &r[3])) return false;
  return (r[reg] >> bit) & 1u;
}

// __builtin_cpu_supports takes only string literals, hence one function each.
// For AVX, AVX2 and FMA it also asks the OS (XGETBV) whether it saves ymm.
#define GT_FEATURE(label, cpuid_name) {label, [] { return bool(__builtin_cpu_supports(cpuid_name)); }}
const Feature kFeatures[kNumBaselineFeatures] = {
    GT_FEATURE("AVX2", "avx2"),     GT_FEATURE("FMA", "fma"),         GT_FEATURE("AVX", "avx"),
    GT_FEATURE("BMI1", "bmi"),      GT_FEATURE("BMI2", "bmi2"),       {"F16C", [] { return CpuidBit(1, 2, 29); }},
    {"LZCNT", [] { return CpuidBit(0x80000001u, 2, 5); }},  {"MOVBE", [] { return CpuidBit(1, 2, 22); }},
    GT_FEATURE("SSE3", "sse3"),
    GT_FEATURE("SSSE3", "ssse3"),   GT_FEATURE("SSE4.1", "sse4.1"),   GT_FEATURE("SSE4.2", "sse4.2"),
    GT_FEATURE("POPCNT", "popcnt"),
};
#undef GT_FEATURE
#endif

void Append(char* buf, size_t size, size_t* len, const char* s) {
  const size_t n = strlen(s);
  const size_t room = *len + 1 < size ? size - 1 - *len : 0;
  const size_t k = n < room ? n : room;
  memcpy(buf + *len, s, k);
  *len += k;
  buf[*len] = '\0';
}

}  // namespace

const char* BaselineFeatureName(int bit) {
#if defined(__x86_64__)
  return bit >= 0 && bit < kNumBaselineFeatures ? kFeatures[bit].name : "?";
#else
  (void)bit;
  return "?";
#endif
}

unsigned MissingBaselineFeatures() {
  unsigned missing = 0;
#if defined(__x86_64__)
  // Needed before constructors have run: libgcc's own, which fills in what
  // __builtin_cpu_supports reads, may come after this one.
  __builtin_cpu_init();
  for (int i = 0; i < kNumBaselineFeatures; ++i)
    if (!kFeatures[i].present()) missing |= 1u << i;
#endif
  return missing;
}

size_t FormatBaselineMessage(unsigned missing, char* buf, size_t size) {
  if (size == 0) return 0;
  buf[0] = '\0';
  size_t len = 0;
  if (missing == 0) return 0;
  Append(buf, size, &len, "grasptune was built for x86-64-v3 (AVX2, FMA); this CPU lacks ");
  bool first = true;
  for (int i = 0; i < kNumBaselineFeatures; ++i) {
    if (!(missing & (1u << i))) continue;
    if (!first) Append(buf, size, &len, ", ");
    Append(buf, size, &len, BaselineFeatureName(i));
    first = false;
  }
  Append(buf, size, &len,
         ".\nBuild it on this machine with 'cmake -DGRASPTUNE_NATIVE=ON' (see docs/development.md), or run it on an "
         "x86-64-v3 CPU (Intel Haswell, AMD Zen or later).\n");
  return len;
}

#if defined(__x86_64__) && !defined(GRASPTUNE_NATIVE_BUILD)
bool BaselineCheckAtStartup() { return true; }
#else
bool BaselineCheckAtStartup() { return false; }
#endif

namespace {

// The message, written by the constructor below (zero-initialised: no
// constructor of its own that could run after the check).
char g_failure[512];

// Priority 101, the first one open to programs: before the C++ objects of
// every file (their constructors have the default priority) and so before
// main. GRASPTUNE_NATIVE builds are made for the machine they run on and
// skip it. GRASPTUNE_TEST_CPU_LACKS=1 pretends that AVX2 and FMA are
// missing, for the tests of this very path.
#if defined(__x86_64__) && !defined(GRASPTUNE_NATIVE_BUILD)
[[gnu::constructor(101)]] void CheckCpuBaseline() {
  unsigned missing = MissingBaselineFeatures();
  const char* pretend = getenv("GRASPTUNE_TEST_CPU_LACKS");
  if (pretend != nullptr && strcmp(pretend, "1") == 0) missing |= 3u;
  if (missing == 0) return;
  size_t len = FormatBaselineMessage(missing, g_failure, sizeof g_failure);
#if defined(GRASPTUNE_CPU_CHECK_EXITS)
  fputs(g_failure, stderr);
  fflush(stderr);
  _Exit(1);
#endif
  if (len > 0 && g_failure[len - 1] == '\n') g_failure[len - 1] = '\0';
}
#endif

}  // namespace

const char* CpuBaselineFailure() { return g_failure[0] != '\0' ? g_failure : nullptr; }

}  // namespace grasptune
