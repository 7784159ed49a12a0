#pragma once
// Finite differences with an absolute step per parameter for Ceres cost functions, and a hinge
// mode that skips the differencing of inactive rows (posture_costs.h: the torque and collision
// hinges are inactive at most evaluations).

#include <ceres/ceres.h>

#include <algorithm>
#include <memory>
#include <vector>

namespace mindstep::planner::costs {

/// Finite differences with an absolute step per parameter (m, rad or unit weight). Ceres'
/// relative steps shrink to 1.5e-8 at parameters equal to 0 (most joints at half-sitting), far
/// below the accuracy of the GJK/EPA distances. With `hinges`, the residuals are hinges
/// max(0, .): rows at 0 get a zero Jacobian row without differencing (the one-sided derivative
/// of an inactive hinge), and when every row is 0 no functor call is made at all: the torque
/// and collision hinges are inactive at most evaluations.
/// `Functor`: bool operator()(double const* const* x, double* r) const, and a member
/// `const std::vector<char>* rows` it may read to evaluate only the rows set (hinge mode).
template <typename Functor>
class FiniteDiffCost : public ceres::CostFunction {
 public:
  FiniteDiffCost(std::unique_ptr<Functor> functor, int num_residuals, std::vector<int> blocks,
                 double step, bool central, bool hinges)
      : functor_(std::move(functor)),
        step_(step),
        central_(central),
        hinges_(hinges),
        plus_(static_cast<std::size_t>(num_residuals)),
        minus_(plus_.size()),
        active_(plus_.size(), 1) {
    set_num_residuals(num_residuals);
    *mutable_parameter_block_sizes() = std::move(blocks);
    int largest = 0;
    for (int b : parameter_block_sizes()) {
      largest = std::max(largest, b);
    }
    scratch_.resize(static_cast<std::size_t>(largest));
  }
  bool Evaluate(double const* const* x, double* r, double** jac) const override {
    if (!(*functor_)(x, r)) {
      return false;
    }
    if (jac == nullptr) {
      return true;
    }
    const auto& sizes = parameter_block_sizes();
    const int m = num_residuals();
    bool any = !hinges_;
    if (hinges_) {
      for (int i = 0; i < m; ++i) {
        active_[static_cast<std::size_t>(i)] = r[i] != 0.0 ? 1 : 0;
        any |= r[i] != 0.0;
      }
    }
    if (!any) {
      for (std::size_t b = 0; b < sizes.size(); ++b) {
        if (jac[b] != nullptr) {
          std::fill(jac[b], jac[b] + m * sizes[b], 0.0);
        }
      }
      return true;
    }
    if (hinges_) {
      functor_->rows = &active_;
    }
    std::vector<const double*>& params = params_;
    params.assign(x, x + sizes.size());
    bool ok = true;
    for (std::size_t b = 0; b < sizes.size() && ok; ++b) {
      if (jac[b] == nullptr) {
        continue;
      }
      std::copy(x[b], x[b] + sizes[b], scratch_.begin());
      params[b] = scratch_.data();
      for (int c = 0; c < sizes[b] && ok; ++c) {
        const double x0 = scratch_[static_cast<std::size_t>(c)];
        scratch_[static_cast<std::size_t>(c)] = x0 + step_;
        ok = (*functor_)(params.data(), plus_.data());
        if (ok && central_) {
          scratch_[static_cast<std::size_t>(c)] = x0 - step_;
          ok = (*functor_)(params.data(), minus_.data());
        }
        scratch_[static_cast<std::size_t>(c)] = x0;
        // Forward differences reuse the residuals at x: half the evaluations, O(step) error.
        const double* lower = central_ ? minus_.data() : r;
        const double span = central_ ? 2.0 * step_ : step_;
        for (int i = 0; i < m; ++i) {
          jac[b][i * sizes[b] + c] = active_[static_cast<std::size_t>(i)] != 0
                                         ? (plus_[static_cast<std::size_t>(i)] - lower[i]) / span
                                         : 0.0;
        }
      }
      params[b] = x[b];
    }
    functor_->rows = nullptr;
    return ok;
  }

 private:
  std::unique_ptr<Functor> functor_;
  double step_;
  bool central_;
  bool hinges_;
  mutable std::vector<double> plus_, minus_, scratch_;
  mutable std::vector<char> active_;
  mutable std::vector<const double*> params_;
};

}  // namespace mindstep::planner::costs
