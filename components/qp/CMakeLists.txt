# Dense strictly convex QP solver (Goldfarb–Idnani dual active set) for the whole-body controller.
# Eigen only, free of DDS.
add_library(mindstep_qp
  qp_types.cc
  dense_qp_solver.cc
  dense_kernels.cc
)
mindstep_expose_headers(mindstep_qp qp)
target_link_libraries(mindstep_qp PUBLIC Eigen3::Eigen mindstep_options)
# dense_kernels.cc vectorises its reductions with `omp simd` (no OpenMP runtime involved).
set_source_files_properties(dense_kernels.cc PROPERTIES COMPILE_OPTIONS -fopenmp-simd)
