#include "qp/dense_kernels.h"

#include <cstddef>

// Reductions are vectorised through `omp simd` (enabled by -fopenmp-simd, no OpenMP runtime).
// Multi-versioning needs GCC's target_clones (ifunc) on x86-64; elsewhere one baseline build.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define MINDSTEP_QP_MULTIVERSION __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define MINDSTEP_QP_MULTIVERSION
#endif

namespace mindstep::qp::kernels {

MINDSTEP_QP_MULTIVERSION
void gemv_t(int rows, int cols, const double* A, int lda, const double* x, double* y) {
  for (int j = 0; j < cols; ++j) {
    const double* a = A + static_cast<std::ptrdiff_t>(j) * lda;
    double s = 0.0;
#pragma omp simd reduction(+ : s)
    for (int i = 0; i < rows; ++i) s += a[i] * x[i];
    y[j] = s;
  }
}

MINDSTEP_QP_MULTIVERSION
void gemv_n(int rows, int cols, const double* A, int lda, const double* x, double* y) {
  for (int i = 0; i < rows; ++i) y[i] = 0.0;
  // Two columns per pass halve the traffic on y.
  int j = 0;
  for (; j + 1 < cols; j += 2) {
    const double* a0 = A + static_cast<std::ptrdiff_t>(j) * lda;
    const double* a1 = a0 + lda;
    const double x0 = x[j];
    const double x1 = x[j + 1];
#pragma omp simd
    for (int i = 0; i < rows; ++i) y[i] += a0[i] * x0 + a1[i] * x1;
  }
  if (j < cols) {
    const double* a0 = A + static_cast<std::ptrdiff_t>(j) * lda;
    const double x0 = x[j];
#pragma omp simd
    for (int i = 0; i < rows; ++i) y[i] += a0[i] * x0;
  }
}

MINDSTEP_QP_MULTIVERSION
void rank1_update(int rows, int cols, double* A, int lda, const double* w, const double* v) {
  for (int j = 0; j < cols; ++j) {
    double* a = A + static_cast<std::ptrdiff_t>(j) * lda;
    const double vj = v[j];
#pragma omp simd
    for (int i = 0; i < rows; ++i) a[i] -= vj * w[i];
  }
}

MINDSTEP_QP_MULTIVERSION
void rotate(int rows, double* a, double* b, double c, double s) {
#pragma omp simd
  for (int i = 0; i < rows; ++i) {
    const double xa = a[i];
    const double xb = b[i];
    a[i] = c * xa + s * xb;
    b[i] = -s * xa + c * xb;
  }
}

}  // namespace mindstep::qp::kernels
