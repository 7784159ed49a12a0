#include "eeg/montage.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace mindstep::eeg {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// theta: polar angle from the vertex (Cz), phi: azimuth from +x (right) towards +y (nasion), deg.
Eigen::Vector3d spherical(double theta_deg, double phi_deg) {
  const double t = theta_deg * kDeg;
  const double p = phi_deg * kDeg;
  return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// Points dividing the arc of the sphere's circle through a, b, c (from a via b to c) into
// `steps` equal parts; returns steps + 1 points including a and c.
std::vector<Eigen::Vector3d> arc_points(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                        const Eigen::Vector3d& c, int steps) {
  Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  const Eigen::Vector3d center = n.dot(a) * n;
  const Eigen::Vector3d u = (a - center).normalized();
  Eigen::Vector3d v = n.cross(u);
  const double radius = (a - center).norm();
  auto angle_of = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - center;
    double ang = std::atan2(d.dot(v), d.dot(u));
    return ang < 0 ? ang + 2 * std::numbers::pi : ang;
  };
  double ang_b = angle_of(b);
  double ang_c = angle_of(c);
  if (ang_b > ang_c) {  // b lies on the other way round: walk the circle in the opposite sense
    v = -v;
    ang_c = angle_of(c);
  }
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i <= steps; ++i) {
    const double ang = ang_c * i / steps;
    out.push_back((center + radius * (std::cos(ang) * u + std::sin(ang) * v)).normalized());
  }
  return out;
}

struct PositionTable {
  std::vector<std::string> order;
  std::unordered_map<std::string, Eigen::Vector3d> position;  // canonical -> position
  std::unordered_map<std::string, std::string> canonical_of;  // upper-case -> canonical

  void add(const std::string& label, const Eigen::Vector3d& p) {
    order.push_back(label);
    position.emplace(label, p.normalized());
    canonical_of.emplace(upper(label), label);
  }
  // A right-hemisphere electrode at azimuth phi and its left mirror image (azimuth 180 - phi).
  void add_pair(const std::string& left, const std::string& right, double theta, double phi) {
    add(left, spherical(theta, 180.0 - phi));
    add(right, spherical(theta, phi));
  }
};

PositionTable build_table() {
  PositionTable t;
  // Midline, nasion (front) to inion (back), 10 % = 18 deg steps.
  t.add("Nz", spherical(90, 90));
  t.add("Fpz", spherical(72, 90));
  t.add("AFz", spherical(54, 90));
  t.add("Fz", spherical(36, 90));
  t.add("FCz", spherical(18, 90));
  t.add("Cz", Eigen::Vector3d(0, 0, 1));
  t.add("CPz", spherical(18, -90));
  t.add("Pz", spherical(36, -90));
  t.add("POz", spherical(54, -90));
  t.add("Oz", spherical(72, -90));
  t.add("Iz", spherical(90, -90));
  // The ring 10 % above the equator (through Fpz, T7, T8, Oz) and the equator ring (through Nz,
  // T9, T10, Iz), azimuths of the right-hand electrodes.
  const std::pair<const char*, const char*> ring72[] = {
      {"Fp1", "Fp2"}, {"AF7", "AF8"}, {"F7", "F8"},   {"FT7", "FT8"}, {"T7", "T8"},
      {"TP7", "TP8"}, {"P7", "P8"},   {"PO7", "PO8"}, {"O1", "O2"}};
  const std::pair<const char*, const char*> ring90[] = {
      {"N1", "N2"},    {"AF9", "AF10"}, {"F9", "F10"},   {"FT9", "FT10"}, {"T9", "T10"},
      {"TP9", "TP10"}, {"P9", "P10"},   {"PO9", "PO10"}, {"I1", "I2"}};
  for (int i = 0; i < 9; ++i) {
    const double phi = 72.0 - 18.0 * i;
    t.add_pair(ring72[i].first, ring72[i].second, 72, phi);
    t.add_pair(ring90[i].first, ring90[i].second, 90, phi);
  }
  // Rows between: electrodes 5, 3, 1 (left) and 2, 4, 6 (right) divide the arc X7 - Xz - X8 into
  // eight equal parts.
  struct Row {
    const char* prefix;
    const char* left_end;
    const char* mid;
    const char* right_end;
  };
  const Row rows[] = {{"AF", "AF7", "AFz", "AF8"}, {"F", "F7", "Fz", "F8"},
                      {"FC", "FT7", "FCz", "FT8"}, {"C", "T7", "Cz", "T8"},
                      {"CP", "TP7", "CPz", "TP8"}, {"P", "P7", "Pz", "P8"},
                      {"PO", "PO7", "POz", "PO8"}};
  const int left_number[] = {5, 3, 1};
  const int right_number[] = {2, 4, 6};
  for (const Row& r : rows) {
    const auto pts =
        arc_points(t.position.at(r.left_end), t.position.at(r.mid), t.position.at(r.right_end), 8);
    for (int i = 0; i < 3; ++i) {
      t.add(std::string(r.prefix) + std::to_string(left_number[i]), pts[1 + i]);
      t.add(std::string(r.prefix) + std::to_string(right_number[i]), pts[5 + i]);
    }
  }
  // Earlobes and mastoids, 10 % below the equator at the ears (mastoids slightly posterior).
  t.add_pair("A1", "A2", 108, 0);
  t.add_pair("M1", "M2", 108, -18);
  return t;
}

const PositionTable& table() {
  static const PositionTable t = build_table();
  return t;
}

bool is_padding(char c) { return c == '.' || std::isspace(static_cast<unsigned char>(c)) != 0; }

}  // namespace

std::string canonical_label(std::string_view raw) {
  while (!raw.empty() && is_padding(raw.front())) raw.remove_prefix(1);
  while (!raw.empty() && is_padding(raw.back())) raw.remove_suffix(1);
  std::string_view core = raw;
  if (core.size() > 4 && upper(core.substr(0, 4)) == "EEG ") core.remove_prefix(4);
  if (core.size() > 4 && upper(core.substr(core.size() - 4)) == "-REF") core.remove_suffix(4);
  while (!core.empty() && is_padding(core.front())) core.remove_prefix(1);
  while (!core.empty() && is_padding(core.back())) core.remove_suffix(1);

  std::string key = upper(core);
  // Old 10-20 names of the temporal/parietal electrodes.
  if (key == "T3") key = "T7";
  if (key == "T4") key = "T8";
  if (key == "T5") key = "P7";
  if (key == "T6") key = "P8";
  const auto& map = table().canonical_of;
  if (auto it = map.find(key); it != map.end()) return it->second;
  return std::string(raw);
}

std::optional<Eigen::Vector3d> position_10_10(std::string_view canonical) {
  const auto& pos = table().position;
  if (auto it = pos.find(std::string(canonical)); it != pos.end()) return it->second;
  if (auto it = pos.find(canonical_label(canonical)); it != pos.end()) return it->second;
  return std::nullopt;
}

const std::vector<std::string>& known_10_10_labels() { return table().order; }

const std::vector<std::string>& physionet64_labels() {
  static const std::vector<std::string> labels = {
      "FC5", "FC3", "FC1", "FCz", "FC2", "FC4", "FC6", "C5",  "C3",  "C1",  "Cz",  "C2",  "C4",
      "C6",  "CP5", "CP3", "CP1", "CPz", "CP2", "CP4", "CP6", "Fp1", "Fpz", "Fp2", "AF7", "AF3",
      "AFz", "AF4", "AF8", "F7",  "F5",  "F3",  "F1",  "Fz",  "F2",  "F4",  "F6",  "F8",  "FT7",
      "FT8", "T7",  "T8",  "T9",  "T10", "TP7", "TP8", "P7",  "P5",  "P3",  "P1",  "Pz",  "P2",
      "P4",  "P6",  "P8",  "PO7", "PO3", "POz", "PO4", "PO8", "O1",  "Oz",  "O2",  "Iz"};
  return labels;
}

Montage::Montage(std::vector<std::string> canonical_labels) {
  if (canonical_labels.empty()) {
    throw std::invalid_argument("Montage: empty label list (expected at least one electrode)");
  }
  labels_.reserve(canonical_labels.size());
  positions_.reserve(canonical_labels.size());
  for (std::size_t i = 0; i < canonical_labels.size(); ++i) {
    const std::string label = canonical_label(canonical_labels[i]);
    const auto p = position_10_10(label);
    if (!p) {
      throw std::invalid_argument("Montage: label " + std::to_string(i) + " '" +
                                  canonical_labels[i] +
                                  "' is not a known 10-10 electrode (expected e.g. 'C3', 'FCz')");
    }
    if (std::find(labels_.begin(), labels_.end(), label) != labels_.end()) {
      throw std::invalid_argument("Montage: label '" + label + "' appears twice (index " +
                                  std::to_string(i) + ")");
    }
    labels_.push_back(label);
    positions_.push_back(*p);
  }
}

const std::string& Montage::label(std::size_t i) const {
  if (i >= labels_.size()) {
    throw std::out_of_range("Montage::label: index " + std::to_string(i) + " >= size " +
                            std::to_string(labels_.size()));
  }
  return labels_[i];
}

const Eigen::Vector3d& Montage::position(std::size_t i) const {
  if (i >= positions_.size()) {
    throw std::out_of_range("Montage::position: index " + std::to_string(i) + " >= size " +
                            std::to_string(positions_.size()));
  }
  return positions_[i];
}

std::optional<std::size_t> Montage::index_of(std::string_view label) const {
  const std::string key = canonical_label(label);
  for (std::size_t i = 0; i < labels_.size(); ++i) {
    if (labels_[i] == key) return i;
  }
  return std::nullopt;
}

double Montage::angle(std::size_t i, std::size_t j) const {
  const Eigen::Vector3d& a = position(i);
  const Eigen::Vector3d& b = position(j);
  // atan2 of |a x b| and a.b stays accurate for nearly coincident electrodes, unlike acos.
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

std::vector<std::vector<std::size_t>> Montage::neighbours(std::size_t k,
                                                          double max_angle_rad) const {
  if (k == 0) throw std::invalid_argument("Montage::neighbours: k = 0 (expected k >= 1)");
  if (!(max_angle_rad > 0)) {
    throw std::invalid_argument("Montage::neighbours: max_angle_rad = " +
                                std::to_string(max_angle_rad) + " (expected > 0)");
  }
  std::vector<std::vector<std::size_t>> out(size());
  std::vector<std::pair<double, std::size_t>> candidates;
  for (std::size_t i = 0; i < size(); ++i) {
    candidates.clear();
    for (std::size_t j = 0; j < size(); ++j) {
      if (j == i) continue;
      const double a = angle(i, j);
      if (a <= max_angle_rad) candidates.emplace_back(a, j);
    }
    std::sort(candidates.begin(), candidates.end());
    for (std::size_t n = 0; n < candidates.size() && n < k; ++n) {
      out[i].push_back(candidates[n].second);
    }
  }
  return out;
}

}  // namespace mindstep::eeg
