// RegularizationTask: it sets (not adds) H's diagonal, ε_a on nudot and ε_w on w, and leaves the
// rest of H alone.

#include "controller/tasks/regularization_task.h"

#include <gtest/gtest.h>

namespace mindstep::controller {
namespace {

TEST(RegularizationTask, SetsTheDiagonalOfTheLayoutOnly) {
  QpLayout layout;
  layout.n = 4;
  layout.nv = 10;
  layout.nc = 1;
  QpStorage qp(layout.nx() + 16, 6, 0);
  qp.H.setConstant(7.0);
  RegularizationTask(2e-4, 3e-3).set(layout, qp);
  for (int i = 0; i < qp.H.rows(); ++i) {
    for (int j = 0; j < qp.H.cols(); ++j) {
      const double expected = i != j || i >= layout.nx() ? 7.0 : (i < layout.nv ? 2e-4 : 3e-3);
      EXPECT_EQ(qp.H(i, j), expected) << i << ", " << j;
    }
  }
}

}  // namespace
}  // namespace mindstep::controller
