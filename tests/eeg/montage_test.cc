#include "eeg/montage.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>

namespace mindstep::eeg {
namespace {

Eigen::Vector3d pos(const std::string& label) {
  const auto p = position_10_10(label);
  EXPECT_TRUE(p.has_value()) << label;
  return p.value_or(Eigen::Vector3d::Zero());
}

TEST(Montage, PositionsAreUnitVectors) {
  for (const std::string& label : known_10_10_labels()) {
    EXPECT_NEAR(pos(label).norm(), 1.0, 1e-12) << label;
  }
}

TEST(Montage, LandmarksAndHemispheres) {
  EXPECT_TRUE(pos("Cz").isApprox(Eigen::Vector3d(0, 0, 1), 1e-12));
  EXPECT_LT(pos("C3").x(), -0.3);
  EXPECT_GT(pos("C4").x(), 0.3);
  EXPECT_GT(pos("Fpz").y(), 0.9);          // front
  EXPECT_LT(pos("Oz").y(), -0.9);          // back
  EXPECT_GT(pos("T8").x(), 0.9);           // right ear side
  EXPECT_NEAR(pos("T9").z(), 0.0, 1e-12);  // equator
  EXPECT_NEAR(pos("Iz").z(), 0.0, 1e-12);
  // The 10 % rule on the midline and the coronal arc: 18 deg steps from Cz.
  const double step = std::numbers::pi / 10;
  EXPECT_NEAR(std::acos(pos("C3").dot(pos("Cz"))), 2 * step, 1e-12);
  EXPECT_NEAR(std::acos(pos("T7").dot(pos("Cz"))), 4 * step, 1e-12);
  EXPECT_NEAR(std::acos(pos("Fz").dot(pos("Cz"))), 2 * step, 1e-12);
  EXPECT_NEAR(std::acos(pos("Pz").dot(pos("Cz"))), 2 * step, 1e-12);
  // F3 lies between Fz and F7, nearer the middle of the row than either end.
  const double a_f3_fz = std::acos(pos("F3").dot(pos("Fz")));
  const double a_f3_f7 = std::acos(pos("F3").dot(pos("F7")));
  EXPECT_NEAR(a_f3_fz, a_f3_f7, 1e-9);
}

TEST(Montage, MidlineElectrodesHaveZeroX) {
  for (const char* label :
       {"Nz", "Fpz", "AFz", "Fz", "FCz", "Cz", "CPz", "Pz", "POz", "Oz", "Iz"}) {
    EXPECT_NEAR(pos(label).x(), 0.0, 1e-12) << label;
  }
}

TEST(Montage, SymmetricPairsMirrorInX) {
  // Left electrodes have odd numbers, their right mirror image the next even number.
  int pairs = 0;
  for (const std::string& label : known_10_10_labels()) {
    std::size_t d = label.find_first_of("0123456789");
    if (d == std::string::npos) continue;
    const int n = std::stoi(label.substr(d));
    if (n % 2 == 0) continue;
    const std::string mirror = label.substr(0, d) + std::to_string(n + 1);
    const auto p = position_10_10(label);
    const auto q = position_10_10(mirror);
    ASSERT_TRUE(q.has_value()) << mirror;
    EXPECT_LT(p->x(), 0) << label;
    EXPECT_NEAR(p->x(), -q->x(), 1e-12) << label << "/" << mirror;
    EXPECT_NEAR(p->y(), q->y(), 1e-12) << label << "/" << mirror;
    EXPECT_NEAR(p->z(), q->z(), 1e-12) << label << "/" << mirror;
    ++pairs;
  }
  EXPECT_GE(pairs, 40);
}

TEST(Montage, CoversPhysioNetAndBioSemiSets) {
  EXPECT_EQ(physionet64_labels().size(), 64u);
  EXPECT_EQ(std::set<std::string>(physionet64_labels().begin(), physionet64_labels().end()).size(),
            64u);
  for (const std::string& l : physionet64_labels()) EXPECT_TRUE(position_10_10(l)) << l;
  const char* biosemi64[] = {
      "Fp1", "AF7", "AF3", "F1",  "F3",  "F5",  "F7",  "FT7", "FC5", "FC3", "FC1", "C1",  "C3",
      "C5",  "T7",  "TP7", "CP5", "CP3", "CP1", "P1",  "P3",  "P5",  "P7",  "P9",  "PO7", "PO3",
      "O1",  "Iz",  "Oz",  "POz", "Pz",  "CPz", "Fpz", "Fp2", "AF8", "AF4", "AFz", "Fz",  "F2",
      "F4",  "F6",  "F8",  "FT8", "FC6", "FC4", "FC2", "FCz", "Cz",  "C2",  "C4",  "C6",  "T8",
      "TP8", "CP6", "CP4", "CP2", "P2",  "P4",  "P6",  "P8",  "P10", "PO8", "PO4", "O2"};
  for (const char* l : biosemi64) EXPECT_TRUE(position_10_10(l)) << l;
  for (const char* l :
       {"T9",  "T10",  "A1",  "A2",   "M1",  "M2",   "Nz",  "F9",  "F10", "FT9", "FT10",
        "TP9", "TP10", "PO9", "PO10", "AF9", "AF10", "AF1", "AF2", "PO5", "PO6"}) {
    EXPECT_TRUE(position_10_10(l)) << l;
  }
  EXPECT_FALSE(position_10_10("XYZ"));
  EXPECT_FALSE(position_10_10("C7"));  // that spot is T7
  // Mastoids and earlobes sit below the equator.
  EXPECT_LT(pos("M1").z(), 0);
  EXPECT_LT(pos("A2").z(), 0);
}

TEST(Montage, Canonicalization) {
  EXPECT_EQ(canonical_label("C3.."), "C3");
  EXPECT_EQ(canonical_label("Fc5."), "FC5");
  EXPECT_EQ(canonical_label("Fcz."), "FCz");
  EXPECT_EQ(canonical_label("Fp1."), "Fp1");
  EXPECT_EQ(canonical_label("Afz."), "AFz");
  EXPECT_EQ(canonical_label(" t9 "), "T9");
  EXPECT_EQ(canonical_label("T10."), "T10");
  EXPECT_EQ(canonical_label("FPZ"), "Fpz");
  EXPECT_EQ(canonical_label("poz"), "POz");
  EXPECT_EQ(canonical_label("T3"), "T7");
  EXPECT_EQ(canonical_label("T4"), "T8");
  EXPECT_EQ(canonical_label("T5"), "P7");
  EXPECT_EQ(canonical_label("t6"), "P8");
  EXPECT_EQ(canonical_label("EEG Cz-REF"), "Cz");
  EXPECT_EQ(canonical_label("NZ"), "Nz");
  EXPECT_EQ(canonical_label("Status"), "Status");  // not an electrode: left alone
  EXPECT_EQ(canonical_label("EXG1  "), "EXG1");
}

TEST(Montage, PhysioNetFileLabelsResolve) {
  // The labels exactly as written in the eegmmidb EDF headers.
  const char* raw[] = {
      "Fc5.", "Fc3.", "Fc1.", "Fcz.", "Fc2.", "Fc4.", "Fc6.", "C5..", "C3..", "C1..", "Cz..",
      "C2..", "C4..", "C6..", "Cp5.", "Cp3.", "Cp1.", "Cpz.", "Cp2.", "Cp4.", "Cp6.", "Fp1.",
      "Fpz.", "Fp2.", "Af7.", "Af3.", "Afz.", "Af4.", "Af8.", "F7..", "F5..", "F3..", "F1..",
      "Fz..", "F2..", "F4..", "F6..", "F8..", "Ft7.", "Ft8.", "T7..", "T8..", "T9..", "T10.",
      "Tp7.", "Tp8.", "P7..", "P5..", "P3..", "P1..", "Pz..", "P2..", "P4..", "P6..", "P8..",
      "Po7.", "Po3.", "Poz.", "Po4.", "Po8.", "O1..", "Oz..", "O2..", "Iz.."};
  ASSERT_EQ(std::size(raw), physionet64_labels().size());
  std::vector<std::string> raw_labels(std::begin(raw), std::end(raw));
  for (std::size_t i = 0; i < raw_labels.size(); ++i) {
    EXPECT_EQ(canonical_label(raw_labels[i]), physionet64_labels()[i]);
  }
  const Montage m(raw_labels);
  EXPECT_EQ(m.size(), 64u);
  EXPECT_EQ(m.label(3), "FCz");
  EXPECT_EQ(m.index_of("c3.."), 8u);
  EXPECT_EQ(m.index_of("C3"), 8u);
  EXPECT_FALSE(m.index_of("A1").has_value());
}

TEST(Montage, RejectsUnknownDuplicateOrEmpty) {
  try {
    Montage m({"C3", "Cz", "Foo"});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'Foo'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Montage({"C3", "c3.."}), std::invalid_argument);
  EXPECT_THROW(Montage(std::vector<std::string>{}), std::invalid_argument);
  const Montage m({"C3"});
  EXPECT_THROW((void)m.label(1), std::out_of_range);
  EXPECT_THROW((void)m.neighbours(0), std::invalid_argument);
}

TEST(Montage, NeighboursOfC3AreTheLaplacianRing) {
  const Montage m(physionet64_labels());
  const auto nb = m.neighbours(4, 0.6);
  ASSERT_EQ(nb.size(), 64u);
  const std::size_t c3 = *m.index_of("C3");
  std::set<std::string> got;
  for (std::size_t j : nb[c3]) got.insert(m.label(j));
  EXPECT_EQ(got, (std::set<std::string>{"FC3", "CP3", "C1", "C5"}));
  const std::size_t cz = *m.index_of("Cz");
  got.clear();
  for (std::size_t j : nb[cz]) got.insert(m.label(j));
  EXPECT_EQ(got, (std::set<std::string>{"FCz", "CPz", "C1", "C2"}));
  // Nearest first, none farther than the limit, never itself.
  for (std::size_t i = 0; i < m.size(); ++i) {
    EXPECT_FALSE(std::count(nb[i].begin(), nb[i].end(), i)) << m.label(i);
    for (std::size_t n = 0; n < nb[i].size(); ++n) {
      EXPECT_LE(m.angle(i, nb[i][n]), 0.6);
      if (n > 0) {
        EXPECT_LE(m.angle(i, nb[i][n - 1]), m.angle(i, nb[i][n]));
      }
    }
  }
  // A tight angular limit leaves an isolated electrode without neighbours.
  const Montage sparse({"Cz", "Oz"});
  EXPECT_TRUE(sparse.neighbours(4, 0.6)[0].empty());
}

}  // namespace
}  // namespace mindstep::eeg
