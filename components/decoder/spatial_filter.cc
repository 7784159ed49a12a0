#include "decoder/spatial_filter.h"

#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "eeg/montage.h"

namespace mindstep::decoder {

std::vector<std::size_t> match_channels(const std::vector<std::string>& required,
                                        const std::vector<std::string>& stream_labels) {
  std::unordered_map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < stream_labels.size(); ++i) {
    const std::string canon = eeg::canonical_label(stream_labels[i]);
    if (!column.emplace(canon, i).second) {
      throw std::invalid_argument("stream channel labels: '" + canon + "' appears twice (columns " +
                                  std::to_string(column[canon]) + " and " + std::to_string(i) +
                                  ")");
    }
  }
  std::vector<std::size_t> index;
  std::vector<std::string> missing;
  for (const std::string& r : required) {
    const auto it = column.find(eeg::canonical_label(r));
    if (it == column.end()) {
      missing.push_back(r);
    } else {
      index.push_back(it->second);
    }
  }
  if (!missing.empty()) {
    std::ostringstream err;
    err << "stream lacks " << missing.size() << " of the " << required.size()
        << " required channels:";
    for (const auto& m : missing) err << ' ' << m;
    err << " (stream has " << stream_labels.size() << ':';
    for (const auto& s : stream_labels) err << ' ' << s;
    err << ')';
    throw std::invalid_argument(err.str());
  }
  return index;
}

Eigen::MatrixXd spatial_filter_matrix(const SpatialFilterConfig& config,
                                      const std::vector<std::string>& labels) {
  const eeg::Montage montage(labels);
  const auto n = static_cast<Eigen::Index>(montage.size());
  Eigen::MatrixXd lap = Eigen::MatrixXd::Identity(n, n);
  if (config.laplacian) {
    const auto nb = montage.neighbours(config.neighbours, config.max_angle_rad);
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto& list = nb[static_cast<std::size_t>(i)];
      for (const std::size_t j : list) {
        lap(i, static_cast<Eigen::Index>(j)) -= 1.0 / static_cast<double>(list.size());
      }
    }
  }
  if (!config.common_average) return lap;
  const Eigen::MatrixXd car = Eigen::MatrixXd::Identity(n, n) -
                              Eigen::MatrixXd::Constant(n, n, 1.0 / static_cast<double>(n));
  return car * lap;
}

SpatialFilter::SpatialFilter(const SpatialFilterConfig& config,
                             const std::vector<std::string>& labels)
    : matrix_(spatial_filter_matrix(config, labels)) {}

void SpatialFilter::apply(const double* x, double* y) const {
  const auto n = matrix_.rows();
  Eigen::Map<const Eigen::VectorXd> xv(x, n);
  Eigen::Map<Eigen::VectorXd> yv(y, n);
  yv.noalias() = matrix_ * xv;
}

}  // namespace mindstep::decoder
