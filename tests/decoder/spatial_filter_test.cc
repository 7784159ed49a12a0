#include "decoder/spatial_filter.h"

#include <gtest/gtest.h>

#include <random>

#include "eeg/montage.h"

namespace mindstep::decoder {
namespace {

TEST(SpatialFilter, ConstantFieldGivesZero) {
  const auto& labels = eeg::physionet64_labels();
  for (const bool car : {false, true}) {
    SpatialFilterConfig cfg;
    cfg.common_average = car;
    SpatialFilter f(cfg, labels);
    Eigen::VectorXd x = Eigen::VectorXd::Constant(64, 37.5), y(64);
    f.apply(x.data(), y.data());
    EXPECT_LT(y.cwiseAbs().maxCoeff(), 1e-12) << "car=" << car;
  }
  // CAR alone also removes a constant offset.
  SpatialFilterConfig cfg;
  cfg.laplacian = false;
  SpatialFilter f(cfg, labels);
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(64, 0, 63), y(64);
  f.apply(x.data(), y.data());
  EXPECT_NEAR(y.sum(), 0.0, 1e-9);
  EXPECT_NEAR(y(0), 0 - 31.5, 1e-12);
}

TEST(SpatialFilter, MatchesHandComputation) {
  const auto& labels = eeg::physionet64_labels();
  const eeg::Montage montage(labels);
  const auto nb = montage.neighbours(4, 0.6);
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0, 10);
  Eigen::VectorXd x(64);
  for (auto& v : x) v = g(rng);
  // Laplacian by hand.
  Eigen::VectorXd lap(64);
  for (int i = 0; i < 64; ++i) {
    double mean = 0;
    for (auto j : nb[i]) mean += x(static_cast<int>(j));
    lap(i) = nb[i].empty() ? x(i) : x(i) - mean / static_cast<double>(nb[i].size());
  }
  const Eigen::VectorXd expected = lap.array() - lap.mean();
  SpatialFilter f(SpatialFilterConfig{}, labels);
  Eigen::VectorXd y(64);
  f.apply(x.data(), y.data());
  EXPECT_LT((y - expected).cwiseAbs().maxCoeff(), 1e-12);
  // C3's row: neighbours are the ring around it, weights -1/4 before CAR.
  const auto c3 = *montage.index_of("C3");
  EXPECT_EQ(nb[c3].size(), 4u);
}

TEST(SpatialFilter, MatchesChannelsByCanonicalLabelInAnyOrder) {
  const std::vector<std::string> required = {"C3", "FCz", "Fp1", "AFz"};
  const std::vector<std::string> stream = {"Status", "Afz.", "c3..", "Fp1.", "Fcz."};
  const auto idx = match_channels(required, stream);
  EXPECT_EQ(idx, (std::vector<std::size_t>{2, 4, 3, 1}));
}

TEST(SpatialFilter, MissingChannelsAreListed) {
  const std::vector<std::string> required = {"C3", "C4", "Cz", "CP3"};
  const std::vector<std::string> stream = {"Cz", "C3"};
  try {
    match_channels(required, stream);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("C4"), std::string::npos) << msg;
    EXPECT_NE(msg.find("CP3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("2 of the 4"), std::string::npos) << msg;
  }
  EXPECT_THROW(match_channels({"C3"}, {"C3", "c3.."}), std::invalid_argument);
  EXPECT_THROW(spatial_filter_matrix({}, {"C3", "NotAnElectrode"}), std::invalid_argument);
}

}  // namespace
}  // namespace mindstep::decoder
