#pragma once
// The regularisation of the whole-body QP, ε_a |nudot|² + ε_w |w|² (formulation in
// whole_body_qp.h): with every variable regularised H is positive definite whatever tasks are
// active. It is the first term of the objective: it sets H's diagonal, the tasks add onto it.

#include "controller/whole_body_qp_problem.h"

namespace mindstep::controller {

class RegularizationTask {
 public:
  /// `acceleration`: ε_a on nudot; `force`: ε_w on w (both > 0).
  RegularizationTask(double acceleration, double force)
      : acceleration_(acceleration), force_(force) {}

  /// Sets the diagonal of qp.H (nx entries); the off-diagonal part is left to qp.reset().
  /// No allocation.
  void set(const QpLayout& layout, QpStorage& qp) const;

 private:
  double acceleration_;
  double force_;
};

}  // namespace mindstep::controller
