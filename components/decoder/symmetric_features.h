#pragma once
// Symmetric half-vectorization: the n(n+1)/2 free entries of a symmetric matrix, off-diagonal
// entries scaled by sqrt(2) so that <svec(A), svec(B)> = tr(A^T B) and |svec(A)| = |A|_F. The
// trainer works on these vectors (half the memory and flops of full matrices).

#include <Eigen/Core>
#include <cstddef>

namespace mindstep::decoder {

constexpr std::size_t svec_size(std::size_t n) { return n * (n + 1) / 2; }

/// svec of the lower triangle of a (the upper is ignored), column by column, into out.
void svec_lower(const Eigen::MatrixXd& a, double* out);

/// The symmetric matrix whose svec is v (size n(n+1)/2). Throws std::invalid_argument otherwise.
Eigen::MatrixXd from_svec(const Eigen::Ref<const Eigen::VectorXd>& v, std::size_t n);

/// svec of a symmetric matrix (lower triangle used).
Eigen::VectorXd svec(const Eigen::MatrixXd& a);

}  // namespace mindstep::decoder
