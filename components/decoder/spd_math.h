#pragma once
// Matrix functions of symmetric positive-definite (SPD) matrices for the Riemannian decoders:
// powers and logarithms through the eigen-decomposition, the affine-invariant distance and mean,
// the tangent-space map at a reference point, and Oracle Approximating Shrinkage (OAS).

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace mindstep::decoder {

/// U diag(f(s)) U^T for the symmetric matrix m = U diag(s) U^T; f applied to each eigenvalue.
/// Eigenvalues are clamped to at least `floor` * max eigenvalue first (SPD inputs that are
/// numerically singular, e.g. after a common-average reference, keep finite logs); floor <= 0
/// applies f to the eigenvalues as they are (the exponential of a symmetric matrix).
Eigen::MatrixXd spd_apply(const Eigen::MatrixXd& m, double (*f)(double), double floor = 1e-12);

Eigen::MatrixXd spd_sqrt(const Eigen::MatrixXd& m);
Eigen::MatrixXd spd_inv_sqrt(const Eigen::MatrixXd& m);
Eigen::MatrixXd spd_log(const Eigen::MatrixXd& m);
Eigen::MatrixXd spd_exp(const Eigen::MatrixXd& m);

/// Affine-invariant Riemannian distance |log(A^{-1/2} B A^{-1/2})|_F.
double riemann_distance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

/// The same with A^{-1/2} given (the classifiers keep it per class mean).
double riemann_distance_from(const Eigen::MatrixXd& a_inv_sqrt, const Eigen::MatrixXd& b);

/// Affine-invariant (Karcher) mean by the fixed-point gradient iteration, started at the
/// arithmetic mean; stops when the tangent step's norm is below `tolerance`. Throws
/// std::invalid_argument when `covs` is empty.
Eigen::MatrixXd riemann_mean(const std::vector<Eigen::MatrixXd>& covs, double tolerance = 1e-8,
                             int max_iterations = 50);

/// Weighted arithmetic mean of matrices (weights all 1 when empty).
Eigen::MatrixXd euclid_mean(const std::vector<Eigen::MatrixXd>& covs);

/// Tangent vector at the reference point P (given P^{-1/2}): upper-triangular entries of
/// log(P^{-1/2} C P^{-1/2}), off-diagonal ones times sqrt(2) so the Euclidean norm equals the
/// Riemannian distance to P (the pyRiemann convention).
Eigen::VectorXd tangent_vector(const Eigen::MatrixXd& p_inv_sqrt, const Eigen::MatrixXd& c);

/// Oracle Approximating Shrinkage of a sample covariance s estimated from n_samples samples
/// (Chen et al. 2010): (1 - rho) s + rho tr(s)/p I with the closed-form rho in [0, 1].
Eigen::MatrixXd oas_shrinkage(const Eigen::MatrixXd& s, double n_samples);

}  // namespace mindstep::decoder
