#pragma once
// L2-regularised logistic regression (the scikit-learn LogisticRegression objective the MOABB
// pipelines use): min_w,b 1/2 |w|^2 + C sum_i ln(1 + exp(-y_i (x_i.w + b))), b unpenalised.
// Calibration sets hold tens of trials but thousands of features (a tangent vector of 64 channels
// has 2080), so the solver works in the span of the training rows (w = X^T alpha, the
// representer theorem) by Newton's method on m + 1 unknowns.

#include <Eigen/Core>

namespace mindstep::decoder {

struct LinearScore {
  Eigen::VectorXd w;
  double b = 0.0;
  double operator()(const Eigen::Ref<const Eigen::VectorXd>& x) const { return x.dot(w) + b; }
};

/// rows of x: samples; labels +1 / -1; c > 0 the inverse regularisation strength. Throws
/// std::invalid_argument on size mismatch, c <= 0 or a single class.
LinearScore fit_l2_logistic(const Eigen::MatrixXd& x, const Eigen::VectorXd& labels, double c,
                            int max_iterations = 50);

}  // namespace mindstep::decoder
