#include "decoder/evaluation.h"

#include <gtest/gtest.h>

#include <random>

namespace mindstep::decoder {
namespace {

TEST(Evaluation, AucEqualsPairwiseCount) {
  std::mt19937 rng(8);
  std::normal_distribution<double> g;
  std::vector<double> s;
  std::vector<int> l;
  for (int i = 0; i < 101; ++i) {
    l.push_back(i % 3 == 0 ? 1 : -1);
    s.push_back(std::round(4 * (g(rng) + 0.5 * l.back())) / 4);  // rounded: ties occur
  }
  double pairs = 0, wins = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = 0; j < s.size(); ++j) {
      if (l[i] > 0 && l[j] < 0) {
        pairs += 1;
        wins += s[i] > s[j] ? 1.0 : (s[i] == s[j] ? 0.5 : 0.0);
      }
    }
  }
  EXPECT_NEAR(roc_auc(s, l), wins / pairs, 1e-12);
  EXPECT_DOUBLE_EQ(roc_auc({1, 2, 3, 4}, {-1, -1, 1, 1}), 1.0);
  EXPECT_DOUBLE_EQ(roc_auc({1, 2, 3, 4}, {1, 1, -1, -1}), 0.0);
  EXPECT_DOUBLE_EQ(roc_auc({5, 5, 5, 5}, {1, -1, 1, -1}), 0.5);
  EXPECT_THROW(roc_auc({1, 2}, {1, 1}), std::invalid_argument);
  EXPECT_THROW(roc_auc({1, 2}, {1}), std::invalid_argument);
}

TEST(Evaluation, FoldsAreStratifiedAndSeeded) {
  std::vector<int> labels;
  for (int i = 0; i < 45; ++i) labels.push_back(i < 22 ? 1 : -1);
  const auto f1 = stratified_folds(labels, 5, 42);
  EXPECT_EQ(f1, stratified_folds(labels, 5, 42));
  EXPECT_NE(f1, stratified_folds(labels, 5, 43));
  for (std::size_t k = 0; k < 5; ++k) {
    int plus = 0, minus = 0;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if (f1[i] == k) (labels[i] > 0 ? plus : minus) += 1;
    }
    EXPECT_GE(plus, 4);
    EXPECT_LE(plus, 5);
    EXPECT_GE(minus, 4);
    EXPECT_LE(minus, 5);
    EXPECT_GE(plus + minus, 9);
  }
  EXPECT_THROW(stratified_folds({1, 1, -1}, 2, 1), std::invalid_argument);
  EXPECT_THROW(stratified_folds(labels, 1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace mindstep::decoder
