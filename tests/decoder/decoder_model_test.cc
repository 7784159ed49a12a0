#include "decoder/decoder_model.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace mindstep::decoder {
namespace {

DecoderModel sample_model() {
  DecoderModel m;
  m.channels = {"C3", "Cz", "C4"};
  std::mt19937 rng(2);
  std::normal_distribution<double> g;
  Eigen::MatrixXd a(3, 3);
  for (int i = 0; i < 9; ++i) a.data()[i] = g(rng);
  m.w = a + a.transpose();
  m.b = -0.123456789012345678;
  m.feature_scale = 37.25;
  m.covariance_window = 96;
  m.preprocessing.band.low_hz = 8;
  m.preprocessing.spatial.common_average = false;
  m.training.date = "2026-01-01T00:00:00Z";
  m.training.source_files = {"S001R04.edf", "S001R08.edf"};
  m.training.lambda = 14;
  m.training.n_samples = 1234;
  m.training.n_plus_trials = 22;
  m.training.n_minus_trials = 23;
  m.training.training_accuracy = 0.875;
  m.training.iterations = 321;
  m.training.rank = 2;
  return m;
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return pos == std::string::npos ? s : s.replace(pos, from.size(), to);
}

void expect_error(const std::string& text, const std::string& needle) {
  try {
    model_from_yaml(text, "test.yaml");
    ADD_FAILURE() << "no error for: " << needle;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test.yaml"), std::string::npos) << e.what();
  }
}

TEST(DecoderModel, FileRoundTripIsExact) {
  const DecoderModel m = sample_model();
  const auto file = std::filesystem::temp_directory_path() /
                    ("mindstep_decoder_model_test_" + std::to_string(::getpid()) + ".yaml");
  save_model(m, file);
  const DecoderModel r = load_model(file);
  std::filesystem::remove(file);
  EXPECT_EQ(r.channels, m.channels);
  EXPECT_EQ(r.w, m.w);
  EXPECT_EQ(r.b, m.b);
  EXPECT_EQ(r.feature_scale, m.feature_scale);
  EXPECT_EQ(r.covariance_window, m.covariance_window);
  EXPECT_EQ(r.preprocessing.band.low_hz, 8);
  EXPECT_FALSE(r.preprocessing.spatial.common_average);
  EXPECT_EQ(r.training.source_files, m.training.source_files);
  EXPECT_EQ(r.training.n_samples, 1234u);
  EXPECT_EQ(r.training.training_accuracy, 0.875);
  Eigen::MatrixXd c = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_DOUBLE_EQ(r.logit(c), m.w.trace() / 37.25 + m.b);
}

TEST(DecoderModel, MalformedFilesGiveErrorsNamingTheField) {
  const std::string good = to_yaml(sample_model());
  expect_error(replace(good, "feature_scale:", "feature_scael:"), "feature_scael");
  expect_error(replace(good, "covariance_window: 96", "covariance_window: [1, 2]"),
               "covariance_window");
  expect_error(replace(good, "covariance_window: 96", "covariance_window: 0.5"),
               "covariance_window");
  expect_error(replace(good, "channels: [C3, Cz, C4]", "channels: [C3, Cz]"), "w");
  expect_error(replace(good, "order: 4", "order: 99"), "order");
  expect_error(replace(good, "mindstep-decoder-model-1", "something-else"), "format");
  expect_error("{ unbalanced: [", "not valid YAML");
  expect_error("b: 1\n", "missing");
  EXPECT_THROW(load_model("/nonexistent/dir/model.yaml"), std::runtime_error);
}

TEST(DecoderModel, ValidateCatchesShapeAndSymmetry) {
  DecoderModel m = sample_model();
  m.w(0, 1) += 1;
  EXPECT_THROW(m.validate(), std::invalid_argument);
  m = sample_model();
  m.w = Eigen::MatrixXd::Zero(2, 2);
  EXPECT_THROW(m.validate(), std::invalid_argument);
  m = sample_model();
  m.feature_scale = 0;
  EXPECT_THROW(m.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace mindstep::decoder
