#include "robot/urdf_validation.h"

#include <spdlog/spdlog.h>
#include <tinyxml2.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "robot/resource_path.h"
#include "robot/xml_line.h"

namespace mindstep::robot {
namespace {

using tinyxml2::XMLElement;

// Collects every problem of the file so that one error lists them all.
struct Problems {
  std::vector<std::string> list;
  bool repairable = false;  // an inertia defect that UrdfOptions::repair_inertia would clamp
  void add(const std::string& where, const std::string& what) {
    list.push_back(where + ": " + what);
  }
};

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

template <typename V>
std::string fmt_all(const V& values) {
  std::string out;
  for (const double v : values) {
    out += (out.empty() ? "" : ", ") + fmt(v);
  }
  return out;
}

// A whole-token number (urdfdom and tinyxml2 accept trailing garbage such as "0.1kg").
std::optional<double> parse_number(const std::string& token) {
  if (token.empty()) {
    return std::nullopt;
  }
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(token.c_str(), &end);
  if (end != token.c_str() + token.size() || errno == ERANGE) {
    return std::nullopt;
  }
  return v;
}

// Whitespace-separated numbers; nullopt unless there are exactly `n` of them, all parsable.
std::optional<std::vector<double>> parse_numbers(const char* text, std::size_t n) {
  std::istringstream in(text == nullptr ? "" : text);
  std::vector<double> out;
  std::string token;
  while (in >> token) {
    const auto v = parse_number(token);
    if (!v) {
      return std::nullopt;
    }
    out.push_back(*v);
  }
  if (out.size() != n) {
    return std::nullopt;
  }
  return out;
}

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// A required scalar attribute; a problem (and nullopt) when absent or not a number.
std::optional<double> number_attribute(const XMLElement* e, const char* attr,
                                       const std::string& where, Problems& problems) {
  const char* text = e->Attribute(attr);
  if (text == nullptr) {
    problems.add(where, "no '" + std::string(attr) + "' attribute");
    return std::nullopt;
  }
  const auto v = parse_number(text);
  if (!v) {
    problems.add(where, std::string(attr) + " '" + text + "' is not a number");
  }
  return v;
}

// An optional scalar attribute that must be finite and >= 0 (joint effort, damping, ...).
void check_non_negative(const XMLElement* e, const char* attr, const std::string& where,
                        Problems& problems) {
  if (e == nullptr || e->Attribute(attr) == nullptr) {
    return;
  }
  const auto v = number_attribute(e, attr, where, problems);
  if (v && !(std::isfinite(*v) && *v >= 0.0)) {
    problems.add(where, std::string(attr) + " " + fmt(*v) + " (expected a finite value >= 0)");
  }
}

void check_origin(const XMLElement* parent, const std::string& where, Problems& problems) {
  const XMLElement* origin = parent->FirstChildElement("origin");
  if (origin == nullptr) {
    return;
  }
  for (const char* attr : {"xyz", "rpy"}) {
    const char* text = origin->Attribute(attr);
    if (text == nullptr) {
      continue;
    }
    const auto v = parse_numbers(text, 3);
    if (!v || !all_finite(*v)) {
      problems.add(where + " <origin> (" + line_of(origin) + ")",
                   std::string(attr) + " '" + text + "' (expected three finite numbers)");
    }
  }
}

// ---- inertia -------------------------------------------------------------------------------

constexpr std::array<const char*, 6> kInertiaAttributes = {"ixx", "ixy", "ixz",
                                                           "iyy", "iyz", "izz"};

Eigen::Matrix3d inertia_matrix(const std::array<double, 6>& v) {
  Eigen::Matrix3d I;
  I << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
  return I;
}

// What is wrong with a finite inertia tensor of a valid mass ("" when it is physical); the
// tolerances are those the plant's Simbody builder applies.
std::string inertia_defect(double mass, const Eigen::Matrix3d& I) {
  const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  const double scale = p.cwiseAbs().maxCoeff();
  const std::string moments = "principal moments " + fmt_all(p) + " kg·m²";
  if (mass == 0.0) {
    return scale > 1e-12 ? "mass 0 kg with a non-zero inertia (" + moments + ")" : "";
  }
  if (!(p.minCoeff() > 0.0)) {
    return "inertia is not positive definite (" + moments + "; a mass of " + fmt(mass) +
           " kg needs all three > 0)";
  }
  if (p[2] > p[0] + p[1] + 1e-9 * scale) {
    return "inertia violates the triangle inequality (" + moments +
           ": the largest exceeds the sum of the other two)";
  }
  return "";
}

Eigen::Matrix3d repaired_inertia(double mass, const Eigen::Matrix3d& I) {
  if (mass == 0.0) {
    return Eigen::Matrix3d::Zero();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  Eigen::Vector3d p = eig.eigenvalues();  // ascending
  const double sphere = 0.4 * mass * 0.01 * 0.01;
  const double floor = std::max(1e-3 * std::max(p[2], 0.0), sphere);
  p = p.cwiseMax(floor);
  if (const double deficit = p[2] - p[0] - p[1]; deficit > 0.0) {
    p[0] += 0.5 * deficit;
    p[1] += 0.5 * deficit;
  }
  const Eigen::Matrix3d V = eig.eigenvectors();
  const Eigen::Matrix3d out = V * p.asDiagonal() * V.transpose();
  return 0.5 * (out + out.transpose());
}

void check_inertial(XMLElement* link, const std::string& link_where,
                    const std::filesystem::path& file, const UrdfOptions& options,
                    Problems& problems, bool& repaired) {
  XMLElement* inertial = link->FirstChildElement("inertial");
  if (inertial == nullptr) {
    return;  // a massless link: legal, the plant decides whether it can be simulated
  }
  const std::string where = link_where + " <inertial>";
  check_origin(inertial, where, problems);
  double mass = 0.0;
  bool mass_ok = false;
  if (const XMLElement* m = inertial->FirstChildElement("mass"); m == nullptr) {
    problems.add(where, "no <mass>");
  } else if (const auto v = number_attribute(m, "value", where + " <mass>", problems)) {
    mass = *v;
    mass_ok = std::isfinite(mass) && mass >= 0.0;
    if (!mass_ok) {
      problems.add(where, "mass " + fmt(mass) + " kg (expected a finite value >= 0)");
    }
  }
  XMLElement* inertia = inertial->FirstChildElement("inertia");
  if (inertia == nullptr) {
    problems.add(where, "no <inertia>");
    return;
  }
  std::array<double, 6> values{};
  bool complete = true;
  std::vector<std::string> non_finite;
  for (std::size_t k = 0; k < kInertiaAttributes.size(); ++k) {
    const auto v = number_attribute(inertia, kInertiaAttributes[k], where + " <inertia>", problems);
    if (!v) {
      complete = false;
    } else if (!std::isfinite(*v)) {
      non_finite.push_back(std::string(kInertiaAttributes[k]) + " " + fmt(*v));
      complete = false;
    } else {
      values[k] = *v;
    }
  }
  if (!non_finite.empty()) {
    std::string list;
    for (const std::string& s : non_finite) {
      list += (list.empty() ? "" : ", ") + s;
    }
    problems.add(where, "inertia " + list + " (expected finite values, kg·m²)");
  }
  if (!mass_ok || !complete) {
    return;
  }
  const Eigen::Matrix3d I = inertia_matrix(values);
  const std::string defect = inertia_defect(mass, I);
  if (defect.empty()) {
    return;
  }
  if (!options.repair_inertia) {
    problems.add(where, defect);
    problems.repairable = true;
    return;
  }
  const Eigen::Matrix3d J = repaired_inertia(mass, I);
  const std::array<double, 6> fixed = {J(0, 0), J(0, 1), J(0, 2), J(1, 1), J(1, 2), J(2, 2)};
  for (std::size_t k = 0; k < kInertiaAttributes.size(); ++k) {
    inertia->SetAttribute(kInertiaAttributes[k], fixed[k]);
  }
  repaired = true;
  spdlog::warn(
      "{}: {}: repair_inertia: {}; inertia (ixx, ixy, ixz, iyy, iyz, izz) ({}) -> ({}) kg·m²",
      file.string(), where, defect, fmt_all(values), fmt_all(fixed));
}

// ---- geometry ------------------------------------------------------------------------------

void check_positive(const XMLElement* shape, const char* attr, const std::string& where,
                    Problems& problems) {
  const auto v = number_attribute(shape, attr, where, problems);
  if (v && !(std::isfinite(*v) && *v > 0.0)) {
    problems.add(where, std::string(attr) + " " + fmt(*v) + " (expected a finite value > 0, m)");
  }
}

void check_geometry(const XMLElement* owner, const std::string& where,
                    const std::filesystem::path& urdf_dir, Problems& problems) {
  check_origin(owner, where, problems);
  const XMLElement* geometry = owner->FirstChildElement("geometry");
  if (geometry == nullptr) {
    problems.add(where, "no <geometry>");
    return;
  }
  const XMLElement* shape = geometry->FirstChildElement();
  if (shape == nullptr) {
    problems.add(where + " <geometry>", "empty (expected box, cylinder, sphere or mesh)");
    return;
  }
  const std::string type = shape->Name();
  const std::string at = where + " <" + type + "> (" + line_of(shape) + ")";
  if (type == "box") {
    const char* size = shape->Attribute("size");
    const auto v = parse_numbers(size, 3);
    if (!v || !all_finite(*v) ||
        std::any_of(v->begin(), v->end(), [](double x) { return x <= 0.0; })) {
      problems.add(
          at, "size '" + std::string(size ? size : "") + "' (expected three finite values > 0, m)");
    }
  } else if (type == "cylinder") {
    check_positive(shape, "radius", at, problems);
    check_positive(shape, "length", at, problems);
  } else if (type == "sphere") {
    check_positive(shape, "radius", at, problems);
  } else if (type == "mesh") {
    const char* filename = shape->Attribute("filename");
    try {
      const std::filesystem::path p = resolve_urdf_resource(filename ? filename : "", urdf_dir);
      std::error_code ec;
      if (!std::filesystem::is_regular_file(p, ec)) {
        problems.add(
            at, "mesh file '" + std::string(filename) + "' (" + p.string() + ") does not exist");
      }
    } catch (const std::runtime_error& e) {
      problems.add(at, std::string("mesh filename: ") + e.what());
    }
    if (const char* scale = shape->Attribute("scale")) {
      const auto v = parse_numbers(scale, 3);
      if (!v || !all_finite(*v) ||
          std::any_of(v->begin(), v->end(), [](double x) { return x == 0.0; })) {
        problems.add(at,
                     "scale '" + std::string(scale) + "' (expected three finite non-zero numbers)");
      }
    }
  } else {
    problems.add(at, "unknown geometry (expected box, cylinder, sphere or mesh)");
  }
}

// ---- joint tree ----------------------------------------------------------------------------

struct Joint {
  std::string name, parent, child;
  int line = 0;
};

std::string joint_desc(const Joint& j) {
  return "'" + j.name + "' (" + j.parent + " -> " + j.child + ", line " + std::to_string(j.line) +
         ")";
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) {
    out += (out.empty() ? "'" : ", '") + n + "'";
  }
  return out;
}

// Links are known by name, in document order; `parent_joint[l]` is the joint whose child l is.
void check_tree(const std::vector<std::string>& links, const std::vector<Joint>& joints,
                const std::map<std::string, std::size_t>& parent_joint, Problems& problems) {
  if (links.empty()) {
    problems.add("<robot>", "no <link>");
    return;
  }
  // Walk each link's parent chain; a chain that meets itself is a loop.
  constexpr int kUnknown = -2, kInLoop = -1;
  std::map<std::string, int> root_of;  // index into links of the chain's root, or kInLoop
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < links.size(); ++i) {
    index[links[i]] = i;
    root_of[links[i]] = kUnknown;
  }
  std::vector<std::vector<std::size_t>> loops;  // joint indices, child to parent
  for (const std::string& start : links) {
    std::vector<std::string> path;
    std::map<std::string, std::size_t> on_path;
    std::string l = start;
    int root = kUnknown;
    while (true) {
      if (root_of[l] != kUnknown) {
        root = root_of[l];
        break;
      }
      if (const auto it = on_path.find(l); it != on_path.end()) {
        std::vector<std::size_t> loop;
        for (std::size_t k = it->second; k < path.size(); ++k) {
          loop.push_back(parent_joint.at(path[k]));
        }
        loops.push_back(loop);
        root = kInLoop;
        break;
      }
      const auto pj = parent_joint.find(l);
      if (pj == parent_joint.end()) {
        root = static_cast<int>(index[l]);
        break;
      }
      on_path[l] = path.size();
      path.push_back(l);
      l = joints[pj->second].parent;
    }
    for (const std::string& p : path) {
      root_of[p] = root;
    }
    root_of[l] = root_of[l] == kUnknown ? root : root_of[l];
  }
  for (const auto& loop : loops) {
    std::string desc;
    for (const std::size_t j : loop) {
      desc += (desc.empty() ? "" : ", ") + joint_desc(joints[j]);
    }
    problems.add("joint cycle",
                 desc + " (a URDF is a tree: no chain of joints may return to a link)");
  }
  // The root is the parentless link carrying the most links; the others are cut off from it.
  std::map<int, std::vector<std::string>> members;
  for (const std::string& l : links) {
    members[root_of[l]].push_back(l);
  }
  int root = kUnknown;
  for (const auto& [r, m] : members) {
    if (r >= 0 && (root == kUnknown || m.size() > members.at(root).size())) {
      root = r;
    }
  }
  if (root == kUnknown) {
    problems.add("<robot>", "no root link (every link is the child of a joint)");
    return;
  }
  const std::string& root_name = links[static_cast<std::size_t>(root)];
  for (const auto& [r, m] : members) {
    if (r == root) {
      continue;
    }
    const std::string why =
        r == kInLoop ? "in or below a joint cycle"
                     : "'" + links[static_cast<std::size_t>(r)] + "' is the child of no joint";
    problems.add("link" + std::string(m.size() > 1 ? "s " : " ") + quoted_list(m),
                 "not reachable from the root link '" + root_name + "' (" + why + ")");
  }
}

void check_structure(const XMLElement* robot, Problems& problems) {
  std::vector<std::string> links;
  std::map<std::string, int> link_line;
  for (const XMLElement* l = robot->FirstChildElement("link"); l != nullptr;
       l = l->NextSiblingElement("link")) {
    const char* name = l->Attribute("name");
    if (name == nullptr) {
      problems.add("<link> (" + line_of(l) + ")", "no 'name' attribute");
      continue;
    }
    if (const auto [it, added] = link_line.emplace(name, l->GetLineNum()); !added) {
      problems.add("link '" + std::string(name) + "' (" + line_of(l) + ")",
                   "duplicate link name (first at line " + std::to_string(it->second) + ")");
      continue;
    }
    links.emplace_back(name);
  }
  std::vector<Joint> joints;
  std::map<std::string, int> joint_line;
  bool complete = true;
  for (const XMLElement* j = robot->FirstChildElement("joint"); j != nullptr;
       j = j->NextSiblingElement("joint")) {
    Joint joint{j->Attribute("name") ? j->Attribute("name") : "", "", "", j->GetLineNum()};
    const std::string where = "joint '" + joint.name + "' (" + line_of(j) + ")";
    if (const auto [it, added] = joint_line.emplace(joint.name, joint.line); !added) {
      problems.add(where,
                   "duplicate joint name (first at line " + std::to_string(it->second) + ")");
    }
    bool ok = true;
    for (const char* role : {"parent", "child"}) {
      const XMLElement* e = j->FirstChildElement(role);
      const char* link = e ? e->Attribute("link") : nullptr;
      if (link == nullptr) {
        problems.add(where, "no <" + std::string(role) + " link=\"...\">");
        ok = false;
      } else if (link_line.count(link) == 0) {
        problems.add(where,
                     std::string(role) + " link '" + link + "' is not a <link> of this URDF");
        ok = false;
      } else {
        (std::string(role) == "parent" ? joint.parent : joint.child) = link;
      }
    }
    const std::string limit_where = where + " <limit>";
    check_non_negative(j->FirstChildElement("limit"), "effort", limit_where, problems);
    check_non_negative(j->FirstChildElement("limit"), "velocity", limit_where, problems);
    check_non_negative(j->FirstChildElement("dynamics"), "damping", where + " <dynamics>",
                       problems);
    check_non_negative(j->FirstChildElement("dynamics"), "friction", where + " <dynamics>",
                       problems);
    check_origin(j, where, problems);
    complete = complete && ok;
    if (ok) {
      joints.push_back(joint);
    }
  }
  std::map<std::string, std::vector<std::size_t>> parents;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    parents[joints[k].child].push_back(k);
  }
  std::map<std::string, std::size_t> parent_joint;
  for (const auto& [child, js] : parents) {
    parent_joint[child] = js.front();
    if (js.size() > 1) {
      std::string desc;
      for (const std::size_t k : js) {
        desc += (desc.empty() ? "" : ", ") + joint_desc(joints[k]);
      }
      problems.add("link '" + child + "' (line " + std::to_string(link_line[child]) + ")",
                   "the child of " + std::to_string(js.size()) + " joints: " + desc +
                       " (a URDF is a tree: a link has at most one parent joint)");
    }
  }
  if (complete) {
    check_tree(links, joints, parent_joint, problems);
  }
}

}  // namespace

std::string validate_urdf(const std::string& text, const std::filesystem::path& file,
                          const UrdfOptions& options) {
  const std::string name = file.string();
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error(name + ": invalid XML at line " + std::to_string(doc.ErrorLineNum()) +
                             ": " + doc.ErrorStr());
  }
  XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) {
    throw std::runtime_error(name + ": no <robot> element");
  }
  Problems problems;
  bool repaired = false;
  check_structure(robot, problems);
  const std::filesystem::path dir = file.parent_path();
  for (XMLElement* l = robot->FirstChildElement("link"); l != nullptr;
       l = l->NextSiblingElement("link")) {
    const std::string where = "link '" +
                              std::string(l->Attribute("name") ? l->Attribute("name") : "") +
                              "' (" + line_of(l) + ")";
    check_inertial(l, where, file, options, problems, repaired);
    for (const char* kind : {"visual", "collision"}) {
      for (const XMLElement* g = l->FirstChildElement(kind); g != nullptr;
           g = g->NextSiblingElement(kind)) {
        check_geometry(g, where + " <" + kind + "> (" + line_of(g) + ")", dir, problems);
      }
    }
  }
  if (!problems.list.empty()) {
    std::string msg = name + ": ";
    if (problems.list.size() == 1) {
      msg += problems.list.front();
    } else {
      msg += std::to_string(problems.list.size()) + " problems:";
      for (const std::string& p : problems.list) {
        msg += "\n  " + p;
      }
    }
    if (problems.repairable) {
      msg += "\n(a third-party model's non-physical inertias can be clamped with repair_inertia)";
    }
    throw std::runtime_error(msg);
  }
  if (!repaired) {
    return text;
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace mindstep::robot
