#include "controller/tasks/regularization_task.h"

namespace mindstep::controller {

void RegularizationTask::set(const QpLayout& layout, QpStorage& qp) const {
  auto diagonal = qp.H.topLeftCorner(layout.nx(), layout.nx()).diagonal();
  diagonal.head(layout.nv).setConstant(acceleration_);
  diagonal.tail(layout.nw()).setConstant(force_);
}

}  // namespace mindstep::controller
