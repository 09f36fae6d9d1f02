#pragma once
// Which int16 projection kernel runs (features/projection_kernel.h). Every
// kernel gives the same integer sums, hence the same features to the byte;
// they differ only in speed. The process uses the best one its CPU has,
// chosen at run time, or the one GRASPTUNE_KERNEL names:
//   reference   portable C++
//   avx2        vpmaddwd on ymm (every x86-64-v3 CPU)
//   avx512bw    vpmaddwd on zmm
//   avx512vnni  vpdpwssd on zmm
//   avxvnni     vpdpwssd on ymm (AVX-VNNI without AVX-512)
// No Eigen and no other heavy header here: for the CLI and the benchmarks.
namespace grasptune {

enum class Int16Kernel { kReference, kAvx2, kAvx512Bw, kAvx512Vnni, kAvxVnni };
inline constexpr Int16Kernel kAllInt16Kernels[] = {Int16Kernel::kReference, Int16Kernel::kAvx2,
                                                   Int16Kernel::kAvx512Bw, Int16Kernel::kAvx512Vnni,
                                                   Int16Kernel::kAvxVnni};

// "reference", "avx2", "avx512bw", "avx512vnni", "avxvnni".
const char* Int16KernelName(Int16Kernel k);
// Whether this build has the kernel and this CPU (and its OS) can run it.
bool Int16KernelSupported(Int16Kernel k);
// The kernel for a value of GRASPTUNE_KERNEL: null or empty picks the fastest
// the CPU supports. Throws Error, naming the choices, for an unknown name or
// a kernel this CPU lacks.
Int16Kernel SelectInt16Kernel(const char* forced);
// This process's kernel: SelectInt16Kernel(getenv("GRASPTUNE_KERNEL")),
// decided on the first call (which throws where SelectInt16Kernel does).
Int16Kernel ActiveInt16Kernel();
// Int16KernelName(ActiveInt16Kernel()): the kernel in use, for output files
// and benchmark reports.
const char* ProjectionKernelName();

}  // namespace grasptune
