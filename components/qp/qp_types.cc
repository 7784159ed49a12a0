#include "qp/qp_types.h"

#include <cstdarg>
#include <cstdio>

namespace mindstep::qp {

const Eigen::MatrixXd& no_matrix() {
  static const Eigen::MatrixXd empty;
  return empty;
}

const Eigen::VectorXd& no_vector() {
  static const Eigen::VectorXd empty;
  return empty;
}

std::string_view to_string(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal:
      return "optimal";
    case QpStatus::kInfeasible:
      return "infeasible";
    case QpStatus::kMaxIterations:
      return "max-iterations";
    case QpStatus::kNotPositiveDefinite:
      return "not-positive-definite";
    case QpStatus::kInvalidInput:
      return "invalid-input";
  }
  return "unknown";
}

void QpMessage::format(const char* fmt, ...) {
  std::va_list args;
  va_start(args, fmt);
  // vsnprintf writes into the fixed buffer and never allocates for plain %d/%g/%s conversions.
  std::vsnprintf(text_.data(), text_.size(), fmt, args);
  va_end(args);
}

}  // namespace mindstep::qp
