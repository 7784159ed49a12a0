#pragma once
// Small dense kernels on column-major storage for the QP solver's inner loop: matrix-vector
// products, the rank-1 update of a Householder reflection and a plane rotation of two columns.
// They are compiled twice (x86-64-v3 = AVX2/FMA, and the baseline) and the variant is chosen at
// load time by the CPU, which the project-wide baseline flags cannot do. Raw pointers keep Eigen
// out of the multi-versioned code (Eigen's own kernels are fixed at compile time).
// All functions: no allocation; sizes are element counts, lda the column stride (≥ rows).

namespace mindstep::qp::kernels {

/// y[j] = Σᵢ A(i, j) x[i] for j < cols (y = Aᵀx); y must not alias x or A.
void gemv_t(int rows, int cols, const double* A, int lda, const double* x, double* y);

/// y = A x (rows entries); y must not alias x or A.
void gemv_n(int rows, int cols, const double* A, int lda, const double* x, double* y);

/// A(:, j) −= v[j] w for j < cols (A −= w vᵀ).
void rank1_update(int rows, int cols, double* A, int lda, const double* w, const double* v);

/// (a, b) ← (c a + s b, −s a + c b), elementwise over rows entries.
void rotate(int rows, double* a, double* b, double c, double s);

}  // namespace mindstep::qp::kernels
