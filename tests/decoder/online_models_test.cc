// The online form of the selectable decoders: CSP + LDA models run by the online decoder compute
// the same function of C_t (eq. 6) as the offline model, whitened eq. 3 models export to W', and
// both kinds survive the model file.
#include <gtest/gtest.h>

#include <random>

#include "decoder/csp_lda.h"
#include "decoder/decoder_model.h"
#include "decoder/filtered_log_variance.h"
#include "decoder/online_decoder.h"
#include "eeg/montage.h"

namespace mindstep::decoder {
namespace {

DecoderModel csp_model(std::uint32_t seed) {
  DecoderModel m;
  m.kind = ModelKind::kCspLda;
  m.method = "csp-lda";
  m.channels = {"FC3", "FCz", "FC4", "C3", "Cz", "C4", "CP3", "CPz", "CP4"};
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  m.csp_filters.resize(4, 9);
  for (int i = 0; i < m.csp_filters.size(); ++i) m.csp_filters.data()[i] = g(rng);
  m.lda_weights = Eigen::Vector4d(0.8, -0.6, 0.3, -0.2);
  m.b = 0.25;
  m.covariance_window = 32;
  m.preprocessing.spatial.laplacian = false;
  m.preprocessing.spatial.common_average = false;
  m.calibration_cv_auc = 0.75;
  return m;
}

TEST(OnlineModels, FilteredLogVarianceIsTheModelLogitOfTheRecursion) {
  const DecoderModel m = csp_model(1);
  FilteredLogVariance f(m.csp_filters, m.lda_weights, m.b, m.covariance_window);
  CovarianceRecursion c(9, m.covariance_window);
  std::mt19937 rng(2);
  std::normal_distribution<double> g(0, 5);
  Eigen::VectorXd x(9);
  for (int t = 0; t < 300; ++t) {
    for (int i = 0; i < 9; ++i) x(i) = g(rng);
    c.update(x.data());
    const double a = f.update(x.data());
    if (t % 50 == 49) EXPECT_NEAR(a, m.logit(c.covariance()), 1e-9 * (1 + std::abs(a)));
  }
}

TEST(OnlineModels, OnlineDecoderRunsCspLdaModelsAsOffline) {
  const DecoderModel m = csp_model(3);
  const auto& labels = eeg::physionet64_labels();
  OnlineDecoder dec(m, labels, 160.0);
  std::mt19937 rng(4);
  std::normal_distribution<double> g(0, 10);
  Eigen::MatrixXd chunk(160, 64);
  double last = 0;
  for (int k = 0; k < 5; ++k) {
    for (int i = 0; i < chunk.size(); ++i) chunk.data()[i] = g(rng);
    const auto r = dec.process(chunk, k);
    ASSERT_EQ(r.status, ChunkStatus::kOk);
    ASSERT_FALSE(r.outputs.empty());
    last = r.outputs.back().logit;
  }
  EXPECT_NEAR(last, m.logit(dec.covariance().covariance()), 1e-9 * (1 + std::abs(last)));
}

TEST(OnlineModels, CspLdaModelFileRoundTrips) {
  const DecoderModel m = csp_model(5);
  const DecoderModel back = model_from_yaml(to_yaml(m));
  EXPECT_EQ(back.kind, ModelKind::kCspLda);
  EXPECT_EQ(back.method, "csp-lda");
  EXPECT_EQ(back.csp_filters, m.csp_filters);
  EXPECT_EQ(back.lda_weights, m.lda_weights);
  EXPECT_EQ(back.b, m.b);
  EXPECT_EQ(back.calibration_cv_auc, 0.75);
  std::string bad = to_yaml(m);
  bad.replace(bad.find("kind: csp-lda"), 13, "kind: svm");
  EXPECT_THROW(model_from_yaml(bad), std::runtime_error);
}

TEST(OnlineModels, ModelFilesWithoutKindStillLoadAsCovarianceLogit) {
  DecoderModel m;
  m.channels = {"C3", "C4"};
  m.w = Eigen::Matrix2d::Identity();
  std::string text = to_yaml(m);
  for (const char* key :
       {"kind: covariance-logit\n", "method: paper\n", "calibration_cv_auc: 0\n"}) {
    const auto at = text.find(key);
    ASSERT_NE(at, std::string::npos) << key;
    text.erase(at, std::string(key).size());
  }
  const DecoderModel back = model_from_yaml(text);
  EXPECT_EQ(back.kind, ModelKind::kCovarianceLogit);
  EXPECT_EQ(back.w, m.w);
}

}  // namespace
}  // namespace mindstep::decoder
