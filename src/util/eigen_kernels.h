#pragma once
// Eigen's matrix product kernels for double and float (the GEMM micro-kernel,
// its operand packing, GEMV), declared here as instantiated elsewhere: they
// are compiled once, at the libraries' optimisation, in eigen_kernels.cpp.
// Every unit that includes this header calls that one copy instead of
// compiling its own. Without it, a static link keeps whichever copy comes
// first, which for a test program is its own, compiled at the test code's
// lower optimisation. The precompiled headers include it; without them each
// unit compiles its own copies, as Eigen does by default.
#include <Eigen/Core>

namespace Eigen::internal {

#define GT_EIGEN_KERNELS(EXTERN, S)                                                                              \
  EXTERN template struct gebp_kernel<S, S, Index, blas_data_mapper<S, Index, ColMajor, Unaligned, 1>,            \
                                     gebp_traits<S, S>::mr, gebp_traits<S, S>::nr, false, false>;                \
  EXTERN template struct gemm_pack_lhs<S, Index, const_blas_data_mapper<S, Index, ColMajor>, gebp_traits<S, S>::mr, \
                                       gebp_traits<S, S>::LhsProgress, gebp_traits<S, S>::LhsPacket4Packing,    \
                                       ColMajor, false, false>;                                                  \
  EXTERN template struct gemm_pack_lhs<S, Index, const_blas_data_mapper<S, Index, RowMajor>, gebp_traits<S, S>::mr, \
                                       gebp_traits<S, S>::LhsProgress, gebp_traits<S, S>::LhsPacket4Packing,    \
                                       RowMajor, false, false>;                                                  \
  EXTERN template struct gemm_pack_rhs<S, Index, const_blas_data_mapper<S, Index, ColMajor>, gebp_traits<S, S>::nr, \
                                       ColMajor, false, false>;                                                  \
  EXTERN template struct gemm_pack_rhs<S, Index, const_blas_data_mapper<S, Index, RowMajor>, gebp_traits<S, S>::nr, \
                                       RowMajor, false, false>;                                                  \
  EXTERN template struct general_matrix_vector_product<Index, S, const_blas_data_mapper<S, Index, ColMajor>, ColMajor, \
                                                       false, S, const_blas_data_mapper<S, Index, RowMajor>, false, 0>; \
  EXTERN template struct general_matrix_vector_product<Index, S, const_blas_data_mapper<S, Index, ColMajor>, ColMajor, \
                                                       false, S, const_blas_data_mapper<S, Index, ColMajor>, false, 0>; \
  EXTERN template struct general_matrix_vector_product<Index, S, const_blas_data_mapper<S, Index, RowMajor>, RowMajor, \
                                                       false, S, const_blas_data_mapper<S, Index, ColMajor>, false, 0>;

GT_EIGEN_KERNELS(extern, double)
GT_EIGEN_KERNELS(extern, float)

}  // namespace Eigen::internal
