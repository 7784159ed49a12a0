// Broken copies of the project's own URDF (models/hrp2/hrp2.urdf, edited as text into a scratch
// folder): every defect is an error naming the file, the element and what was expected, found
// before urdfdom repairs it in silence.

#include "robot/urdf_validation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <random>
#include <sstream>

#include "robot/robot_model.h"
#include "support/shared_data.h"
#include "test_files.h"

namespace mindstep::robot {
namespace {

using test::error_of;
using test::read_file;
using test::ScratchDir;
using ::testing::HasSubstr;
using ::testing::Not;

std::filesystem::path hrp2_urdf() { return mindstep::test::source_dir() / "models/hrp2/hrp2.urdf"; }

std::string hrp2_text() {
  const std::string text = read_file(hrp2_urdf());
  EXPECT_FALSE(text.empty()) << "cannot read " << hrp2_urdf();
  return text;
}

// 1-based line of the first occurrence of `needle` (0 when absent).
int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  return at == std::string::npos
             ? 0
             : 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

std::string link_line(const std::string& text, const std::string& link) {
  return std::to_string(line_of(text, "<link name=\"" + link + "\">"));
}

// Replaces the first `from` inside the element that starts with `open` (e.g. <link name="X">).
std::string edit_in(std::string text, const std::string& open, const std::string& close,
                    const std::string& from, const std::string& to) {
  const std::size_t start = text.find(open);
  EXPECT_NE(start, std::string::npos) << open;
  const std::size_t end = text.find(close, start);
  const std::size_t at = text.find(from, start);
  EXPECT_TRUE(at != std::string::npos && at < end) << from << " in " << open;
  if (at == std::string::npos || at >= end) return text;
  return text.replace(at, from.size(), to);
}

std::string before_robot_end(std::string text, const std::string& insert) {
  const std::size_t at = text.rfind("</robot>");
  EXPECT_NE(at, std::string::npos);
  return text.insert(at, insert);
}

std::string edit_link(const std::string& text, const std::string& link, const std::string& from,
                      const std::string& to) {
  return edit_in(text, "<link name=\"" + link + "\">", "</link>", from, to);
}

std::string edit_joint(const std::string& text, const std::string& joint, const std::string& from,
                       const std::string& to) {
  return edit_in(text, "<joint name=\"" + joint + "\"", "</joint>", from, to);
}

// The value of attribute `attr` of the first element `tag` inside link `link`.
std::string attribute_in_link(const std::string& text, const std::string& link,
                              const std::string& tag_attr) {
  const std::size_t start = text.find("<link name=\"" + link + "\">");
  const std::size_t at = text.find(tag_attr + "=\"", start);
  const std::size_t begin = at + tag_attr.size() + 2;
  return text.substr(begin, text.find('"', begin) - begin);
}

std::string set_attribute_in_link(const std::string& text, const std::string& link,
                                  const std::string& attr, const std::string& value) {
  return edit_link(text, link, attr + "=\"" + attribute_in_link(text, link, attr) + "\"",
                   attr + "=\"" + value + "\"");
}

struct Broken {
  ScratchDir dir;
  std::filesystem::path file;
  std::string text;
  explicit Broken(std::string t) : file(dir.write("hrp2.urdf", t)), text(std::move(t)) {}
  std::string error(const UrdfOptions& options = {}) const {
    return error_of([&] { load_robot_urdf(file, {}, options); });
  }
  std::string prefix() const { return file.string() + ": "; }
};

// ---- the model as shipped --------------------------------------------------------------------

TEST(UrdfValidation, ProjectModelPassesUnchanged) {
  const std::string text = hrp2_text();
  EXPECT_EQ(validate_urdf(text, hrp2_urdf()), text);
  EXPECT_EQ(validate_urdf(text, hrp2_urdf(), {.repair_inertia = true}), text);
}

TEST(UrdfValidation, ThirdPartyJvrc1NeedsNoRepairAndItsPackageMeshesResolve) {
  MINDSTEP_REQUIRE_SHARED(urdf, "models/jvrc1/urdf/jvrc1.urdf");
  const std::string text = read_file(urdf);
  // 35 collision and 35 visual meshes, package://jvrc_description/..., all found; no inertia of
  // the 60 links needs repair (the repaired text would differ).
  EXPECT_EQ(validate_urdf(text, urdf), text);
  EXPECT_EQ(validate_urdf(text, urdf, {.repair_inertia = true}), text);
  // Away from its package.xml the same file's meshes cannot be found, each one reported.
  ScratchDir dir;
  const auto copy = dir.write("jvrc1.urdf", text);
  const std::string msg = error_of([&] { load_robot_urdf(copy); });
  EXPECT_THAT(msg, HasSubstr(copy.string() + ": 70 problems:\n  link 'R_HIP_R_S' (line "));
  EXPECT_THAT(msg, HasSubstr("<mesh> (line 20): mesh filename: "
                             "'package://jvrc_description/meshes/R_HIP_R_S.dae': package "
                             "'jvrc_description' not found"));
}

// ---- masses and inertias -------------------------------------------------------------------

TEST(UrdfValidation, NanMassIsAnErrorNamingTheLink) {
  const std::string t = hrp2_text();
  const Broken b(edit_link(t, "LLEG_LINK3", "<mass value=\"3.197\"/>", "<mass value=\"nan\"/>"));
  EXPECT_EQ(b.error(), b.prefix() + "link 'LLEG_LINK3' (line " + link_line(t, "LLEG_LINK3") +
                           ") <inertial>: mass nan kg (expected a finite value >= 0)");
}

TEST(UrdfValidation, NegativeMassIsAnErrorNamingTheLink) {
  const std::string t = hrp2_text();
  const Broken b(edit_link(t, "LLEG_LINK3", "<mass value=\"3.197\"/>", "<mass value=\"-3.197\"/>"));
  EXPECT_EQ(b.error(), b.prefix() + "link 'LLEG_LINK3' (line " + link_line(t, "LLEG_LINK3") +
                           ") <inertial>: mass -3.197 kg (expected a finite value >= 0)");
}

TEST(UrdfValidation, InfiniteMassIsAnErrorNamingTheLink) {
  const std::string t = hrp2_text();
  const Broken b(edit_link(t, "WAIST", "<mass value=\"8.236\"/>", "<mass value=\"inf\"/>"));
  EXPECT_EQ(b.error(), b.prefix() + "link 'WAIST' (line " + link_line(t, "WAIST") +
                           ") <inertial>: mass inf kg (expected a finite value >= 0)");
}

TEST(UrdfValidation, NonNumericMassIsAnError) {
  const std::string t = hrp2_text();
  const Broken b(edit_link(t, "WAIST", "<mass value=\"8.236\"/>", "<mass value=\"8.236kg\"/>"));
  EXPECT_EQ(b.error(), b.prefix() + "link 'WAIST' (line " + link_line(t, "WAIST") +
                           ") <inertial> <mass>: value '8.236kg' is not a number");
}

TEST(UrdfValidation, NanInertiaIsAnErrorNamingTheLinkAndTheEntries) {
  const std::string t = hrp2_text();
  std::string broken = set_attribute_in_link(t, "RARM_LINK2", "ixx", "nan");
  broken = set_attribute_in_link(broken, "RARM_LINK2", "iyz", "-inf");
  const Broken b(broken);
  EXPECT_EQ(b.error(), b.prefix() + "link 'RARM_LINK2' (line " + link_line(t, "RARM_LINK2") +
                           ") <inertial>: inertia ixx nan, iyz -inf (expected finite values, "
                           "kg·m²)");
}

TEST(UrdfValidation, NonPositiveDefiniteInertiaIsAnErrorGivingThePrincipalMoments) {
  const std::string t = hrp2_text();
  // A diagonal tensor's principal moments are its diagonal: -0.002, iyy, izz of LLEG_LINK3.
  const Broken b(set_attribute_in_link(t, "LLEG_LINK3", "ixx", "-0.002"));
  const std::string msg = b.error();
  EXPECT_THAT(msg, HasSubstr(b.prefix() + "link 'LLEG_LINK3' (line " + link_line(t, "LLEG_LINK3") +
                             ") <inertial>: inertia is not positive definite (principal "
                             "moments -0.002, 0.00399625, 0.0186492 kg·m²; a mass of 3.197 kg "
                             "needs all three > 0)"));
  EXPECT_THAT(msg, HasSubstr("repair_inertia"));
  // A point mass (zero tensor) is not a rigid body either.
  std::string point = t;
  for (const char* a : {"ixx", "iyy", "izz"})
    point = set_attribute_in_link(point, "HEAD_LINK1", a, "0");
  const Broken p(point);
  EXPECT_THAT(p.error(), HasSubstr("link 'HEAD_LINK1' (line " + link_line(t, "HEAD_LINK1") +
                                   ") <inertial>: inertia is not positive definite (principal "
                                   "moments 0, 0, 0 kg·m²"));
}

TEST(UrdfValidation, TriangleInequalityViolationIsAnError) {
  const std::string t = hrp2_text();
  // izz of LLEG_LINK3 raised above ixx + iyy = 0.0372983.
  const Broken b(set_attribute_in_link(t, "LLEG_LINK3", "izz", "0.04"));
  EXPECT_THAT(b.error(),
              HasSubstr(b.prefix() + "link 'LLEG_LINK3' (line " + link_line(t, "LLEG_LINK3") +
                        ") <inertial>: inertia violates the triangle inequality "
                        "(principal moments 0.0186492, 0.0186492, 0.04 kg·m²: the "
                        "largest exceeds the sum of the other two)"));
  // Rotated into off-diagonal terms the defect is the same (principal moments 0.01, 0.01, 0.05):
  // [[0.03, 0.02, 0], [0.02, 0.03, 0], [0, 0, 0.01]] has eigenvalues 0.01, 0.05, 0.01.
  std::string rotated = t;
  for (const auto& [a, v] : std::vector<std::pair<std::string, std::string>>{
           {"ixx", "0.03"}, {"ixy", "0.02"}, {"iyy", "0.03"}, {"izz", "0.01"}}) {
    rotated = set_attribute_in_link(rotated, "CHEST_LINK0", a, v);
  }
  const Broken r(rotated);
  EXPECT_THAT(r.error(), HasSubstr("link 'CHEST_LINK0' (line " + link_line(t, "CHEST_LINK0") +
                                   ") <inertial>: inertia violates the triangle inequality "
                                   "(principal moments 0.01, 0.01, 0.05 kg·m²"));
}

TEST(UrdfValidation, ZeroMassWithAnInertiaIsAnError) {
  const std::string t = hrp2_text();
  const Broken b(edit_link(t, "LLEG_LINK3", "<mass value=\"3.197\"/>", "<mass value=\"0\"/>"));
  EXPECT_THAT(b.error(), HasSubstr("link 'LLEG_LINK3' (line " + link_line(t, "LLEG_LINK3") +
                                   ") <inertial>: mass 0 kg with a non-zero inertia"));
}

TEST(UrdfValidation, EveryOffendingLinkIsListedInOneError) {
  const std::string t = hrp2_text();
  std::vector<std::string> links;
  for (std::size_t at = t.find("<link name=\""); at != std::string::npos;
       at = t.find("<link name=\"", at + 1)) {
    const std::size_t b = at + 12;
    links.push_back(t.substr(b, t.find('"', b) - b));
  }
  ASSERT_EQ(links.size(), 31u);
  std::mt19937 rng(20261216);
  std::shuffle(links.begin(), links.end(), rng);
  links.resize(8);
  // Each chosen link gets one defect, in turn: NaN mass, negative mass, NaN inertia, negative
  // moment, triangle violation.
  std::string broken = t;
  for (std::size_t k = 0; k < links.size(); ++k) {
    const std::string& l = links[k];
    switch (k % 5) {
      case 0:
        broken = set_attribute_in_link(broken, l, "value", "nan");
        break;
      case 1:
        broken = set_attribute_in_link(broken, l, "value", "-1");
        break;
      case 2:
        broken = set_attribute_in_link(broken, l, "iyy", "nan");
        break;
      case 3:
        broken = set_attribute_in_link(broken, l, "iyy", "-1e-3");
        break;
      default:
        broken = set_attribute_in_link(broken, l, "izz", "10");
        break;
    }
  }
  const Broken b(broken);
  const std::string msg = b.error();
  EXPECT_THAT(msg, HasSubstr(b.prefix() + "8 problems:\n"));
  const char* expected[] = {"mass nan kg", "mass -1 kg", "inertia iyy nan",
                            "inertia is not positive definite",
                            "inertia violates the triangle inequality"};
  std::vector<std::size_t> positions;
  for (std::size_t k = 0; k < links.size(); ++k) {
    SCOPED_TRACE(links[k]);
    const std::string head =
        "\n  link '" + links[k] + "' (line " + link_line(t, links[k]) + ") <inertial>: ";
    EXPECT_THAT(msg, HasSubstr(head + expected[k % 5]));
    positions.push_back(msg.find(head));
    EXPECT_EQ(msg.find(head, positions.back() + 1), std::string::npos) << "listed twice";
  }
  // Listed in document order (line order), one line each.
  std::vector<std::size_t> by_line = positions;
  std::sort(by_line.begin(), by_line.end());
  std::vector<int> lines;
  for (const std::size_t p : by_line)
    lines.push_back(std::stoi(msg.substr(msg.find("(line ", p) + 6)));
  EXPECT_TRUE(std::is_sorted(lines.begin(), lines.end()));
  EXPECT_EQ(std::count(msg.begin(), msg.end(), '\n'), 9);  // 8 problems + the repair hint
}

// ---- the joint tree ------------------------------------------------------------------------

TEST(UrdfValidation, LinkUnreachableFromTheRootIsAnErrorNamingTheCutOffLinks) {
  const std::string t = hrp2_text();
  // Without LARM_JOINT0 the left arm hangs from nothing (urdfdom: "two root links").
  const std::size_t start = t.find("<joint name=\"LARM_JOINT0\"");
  const std::size_t end = t.find("</joint>", start) + 8;
  std::string broken = t;
  broken.erase(start, end - start);
  const Broken b(broken);
  EXPECT_EQ(b.error(), b.prefix() +
                           "links 'LARM_LINK0', 'LARM_LINK1', 'LARM_LINK2', 'LARM_LINK3', "
                           "'LARM_LINK4', 'LARM_LINK5', 'LARM_LINK6': not reachable from the "
                           "root link 'WAIST' ('LARM_LINK0' is the child of no joint)");
  // A stray link alone is named too.
  const Broken s(before_robot_end(t, "  <link name=\"STRAY\"/>\n"));
  EXPECT_EQ(s.error(), s.prefix() +
                           "link 'STRAY': not reachable from the root link 'WAIST' "
                           "('STRAY' is the child of no joint)");
}

TEST(UrdfValidation, JointLoopIsAnErrorNamingItsJoints) {
  const std::string t = hrp2_text();
  // CHEST_JOINT0 hung from the head: chest and head form a loop, everything else below it.
  const Broken b(
      edit_joint(t, "CHEST_JOINT0", "<parent link=\"WAIST\"/>", "<parent link=\"HEAD_LINK1\"/>"));
  const std::string msg = b.error();
  const auto line = [&](const std::string& j) {
    return std::to_string(line_of(t, "<joint name=\"" + j + "\""));
  };
  EXPECT_THAT(msg,
              HasSubstr(b.prefix() +
                        "2 problems:\n  joint cycle: 'CHEST_JOINT0' "
                        "(HEAD_LINK1 -> CHEST_LINK0, line " +
                        line("CHEST_JOINT0") + "), 'HEAD_JOINT1' (HEAD_LINK0 -> HEAD_LINK1, line " +
                        line("HEAD_JOINT1") +
                        "), 'HEAD_JOINT0' (CHEST_LINK1 -> HEAD_LINK0, "
                        "line " +
                        line("HEAD_JOINT0") +
                        "), 'CHEST_JOINT1' (CHEST_LINK0 -> "
                        "CHEST_LINK1, line " +
                        line("CHEST_JOINT1") + ") (a URDF is a tree"));
  EXPECT_THAT(msg, HasSubstr("\n  links 'CHEST_LINK0', 'CHEST_LINK1', 'HEAD_LINK0', "));
  // The legs hang from the root directly and stay reachable.
  EXPECT_THAT(msg, HasSubstr("'RARM_LINK6': not reachable from the root link 'WAIST' (in or "
                             "below a joint cycle)"));
  EXPECT_THAT(msg, Not(HasSubstr("LLEG")));
  // A joint that is its own parent is the shortest loop.
  const Broken s(edit_joint(t, "HEAD_JOINT1", "<parent link=\"HEAD_LINK0\"/>",
                            "<parent link=\"HEAD_LINK1\"/>"));
  EXPECT_THAT(s.error(), HasSubstr("joint cycle: 'HEAD_JOINT1' (HEAD_LINK1 -> HEAD_LINK1, line " +
                                   line("HEAD_JOINT1") + ")"));
}

TEST(UrdfValidation, LinkWithTwoParentJointsIsAnErrorNamingBoth) {
  const std::string t = hrp2_text();
  const std::string extra =
      "  <joint name=\"EXTRA\" type=\"fixed\">\n    <parent link=\"RLEG_LINK5\"/>\n"
      "    <child link=\"LLEG_LINK5\"/>\n  </joint>\n";
  const std::string broken = before_robot_end(t, extra);
  const Broken b(broken);
  EXPECT_EQ(b.error(),
            b.prefix() + "link 'LLEG_LINK5' (line " + link_line(t, "LLEG_LINK5") +
                "): the child of 2 joints: 'LLEG_JOINT5' (LLEG_LINK4 -> LLEG_LINK5, line " +
                std::to_string(line_of(t, "<joint name=\"LLEG_JOINT5\"")) +
                "), 'EXTRA' (RLEG_LINK5 -> LLEG_LINK5, line " +
                std::to_string(line_of(broken, "<joint name=\"EXTRA\"")) +
                ") (a URDF is a tree: a link has at most one parent joint)");
}

TEST(UrdfValidation, JointOnAnUnknownLinkIsAnError) {
  const std::string t = hrp2_text();
  const Broken b(
      edit_joint(t, "RLEG_JOINT5", "<child link=\"RLEG_LINK5\"/>", "<child link=\"RLEG_FOOT\"/>"));
  EXPECT_THAT(b.error(), HasSubstr("joint 'RLEG_JOINT5' (line " +
                                   std::to_string(line_of(t, "<joint name=\"RLEG_JOINT5\"")) +
                                   "): child link 'RLEG_FOOT' is not a <link> of this URDF"));
}

// ---- geometry --------------------------------------------------------------------------------

std::string first_collision_line(const std::string& t, const std::string& link) {
  const std::size_t start = t.find("<link name=\"" + link + "\">");
  const std::size_t at = t.find("<collision>", start);
  return std::to_string(1 + std::count(t.begin(), t.begin() + static_cast<long>(at), '\n'));
}

TEST(UrdfValidation, MissingMeshFileIsAnErrorWithTheResolvedPath) {
  const std::string t = hrp2_text();
  const std::string box = attribute_in_link(t, "LARM_LINK5", "size");
  // The collision box (after the visual's box of the same size) becomes a mesh.
  std::string broken = t;
  const std::size_t c = broken.find("<collision>", broken.find("<link name=\"LARM_LINK5\">"));
  const std::string box_element = "<box size=\"" + box + "\"/>";
  broken.replace(broken.find(box_element, c), box_element.size(),
                 "<mesh filename=\"meshes/hand.stl\"/>");
  const Broken b(broken);
  const std::string mesh_line = std::to_string(line_of(broken, "<mesh filename"));
  EXPECT_EQ(b.error(), b.prefix() + "link 'LARM_LINK5' (line " + link_line(t, "LARM_LINK5") +
                           ") <collision> (line " + first_collision_line(t, "LARM_LINK5") +
                           ") <mesh> (line " + mesh_line + "): mesh file 'meshes/hand.stl' (" +
                           (b.dir.path() / "meshes/hand.stl").string() + ") does not exist");
  // Once the file is where the URDF says, the model loads (the mesh is resolved, not read).
  std::filesystem::create_directories(b.dir.path() / "meshes");
  b.dir.write("meshes/hand.stl", "solid hand\nendsolid hand\n");
  EXPECT_EQ(b.error(), "");

  // package:// resolves through the nearest package.xml above the URDF's folder.
  ScratchDir pkg;
  std::filesystem::create_directories(pkg.path() / "urdf");
  pkg.write("package.xml", "<package format=\"3\"><name>hrp2_description</name></package>");
  std::string packaged = broken;
  packaged.replace(packaged.find("meshes/hand.stl"), 15, "package://hrp2_description/m/hand.stl");
  const auto f = pkg.write("urdf/hrp2.urdf", packaged);
  EXPECT_THAT(error_of([&] { load_robot_urdf(f); }),
              HasSubstr("<mesh> (line " + mesh_line +
                        "): mesh file 'package://hrp2_description/m/hand.stl' (" +
                        (pkg.path() / "m/hand.stl").string() + ") does not exist"));
}

TEST(UrdfValidation, ZeroBoxSizeIsAnError) {
  const std::string t = hrp2_text();
  const Broken b(
      edit_link(t, "WAIST", "<box size=\"0.18 0.3 0.21\"/>", "<box size=\"0.18 0 0.21\"/>"));
  EXPECT_EQ(b.error(), b.prefix() + "link 'WAIST' (line " + link_line(t, "WAIST") +
                           ") <visual> (line " + std::to_string(line_of(t, "<visual>")) +
                           ") <box> (line " + std::to_string(line_of(t, "<box size")) +
                           "): size '0.18 0 0.21' (expected three finite values > 0, m)");
}

TEST(UrdfValidation, NegativeCylinderRadiusIsAnError) {
  const std::string t = hrp2_text();
  const Broken b(
      edit_link(t, "LLEG_LINK3", "<cylinder radius=\"0.05\"", "<cylinder radius=\"-0.05\""));
  EXPECT_THAT(b.error(), HasSubstr(b.prefix() + "link 'LLEG_LINK3' (line " +
                                   link_line(t, "LLEG_LINK3") + ") <visual> (line "));
  EXPECT_THAT(b.error(),
              HasSubstr("<cylinder> (line " + std::to_string(line_of(b.text, "radius=\"-0.05\"")) +
                        "): radius -0.05 (expected a finite value > 0, m)"));
}

TEST(UrdfValidation, NanSphereRadiusIsAnError) {
  const std::string t = hrp2_text();
  const std::size_t at = t.find("<sphere radius=\"");
  ASSERT_NE(at, std::string::npos);
  std::string broken = t;
  const std::size_t v = at + 16;
  broken.replace(v, t.find('"', v) - v, "nan");
  const Broken b(broken);
  EXPECT_THAT(b.error(), HasSubstr("<sphere> (line " + std::to_string(line_of(t, "<sphere")) +
                                   "): radius nan (expected a finite value > 0, m)"));
}

TEST(UrdfValidation, NonFiniteOriginIsAnError) {
  const std::string t = hrp2_text();
  const Broken b(edit_joint(t, "RLEG_JOINT3", "<origin xyz=\"", "<origin xyz=\"nan "));
  EXPECT_THAT(b.error(), HasSubstr("joint 'RLEG_JOINT3' (line " +
                                   std::to_string(line_of(t, "<joint name=\"RLEG_JOINT3\"")) +
                                   ") <origin> (line "));
  EXPECT_THAT(b.error(), HasSubstr("(expected three finite numbers)"));
}

// ---- repair opt-in -------------------------------------------------------------------------

// Captures the default logger's output for the lifetime of the object.
class CapturedLog {
 public:
  CapturedLog() : previous_(spdlog::default_logger()) {
    auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(out_);
    sink->set_pattern("%l %v");
    spdlog::set_default_logger(std::make_shared<spdlog::logger>("captured", sink));
  }
  ~CapturedLog() { spdlog::set_default_logger(previous_); }
  std::string text() const { return out_.str(); }

 private:
  std::ostringstream out_;
  std::shared_ptr<spdlog::logger> previous_;
};

Eigen::Matrix3d inertia_of(const RobotModel& m, const std::string& link) {
  const auto& in = *m.urdf->getLink(link)->inertial;
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  return I;
}

TEST(UrdfValidation, RepairInertiaClampsEachBadLinkWithOneWarningEach) {
  const std::string t = hrp2_text();
  std::string broken = set_attribute_in_link(t, "LLEG_LINK3", "izz", "0.04");  // triangle
  broken = set_attribute_in_link(broken, "RARM_LINK2", "ixx", "-0.01");        // not PD
  for (const char* a : {"ixx", "iyy", "izz"}) {
    broken = set_attribute_in_link(broken, "HEAD_LINK1", a, "0");  // a point mass
  }
  const Broken b(broken);
  const RobotModel ref = load_robot_urdf(hrp2_urdf());
  CapturedLog log;
  const RobotModel m = load_robot_urdf(b.file, {}, {.repair_inertia = true});
  EXPECT_NEAR(m.total_mass(), 58.0, 1e-9);  // masses are never touched

  // Triangle: the two smaller moments raised by half the deficit each, sum = largest.
  const double ixx = ref.urdf->getLink("LLEG_LINK3")->inertial->ixx;  // = iyy
  const double d = 0.04 - 2.0 * ixx;
  const Eigen::Matrix3d leg = inertia_of(m, "LLEG_LINK3");
  EXPECT_NEAR(leg(0, 0), ixx + 0.5 * d, 1e-15);
  EXPECT_NEAR(leg(1, 1), ixx + 0.5 * d, 1e-15);
  EXPECT_NEAR(leg(2, 2), 0.04, 1e-15);
  EXPECT_NEAR(leg(0, 1), 0.0, 1e-15);

  // Each repaired tensor physical: positive definite, triangle inequality, axes kept (diagonal).
  for (const char* l : {"LLEG_LINK3", "RARM_LINK2", "HEAD_LINK1"}) {
    SCOPED_TRACE(l);
    const Eigen::Matrix3d I = inertia_of(m, l);
    const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    EXPECT_GT(p[0], 0.0);
    EXPECT_LE(p[2], p[0] + p[1] + 1e-12 * p[2]);
    EXPECT_LT((I - Eigen::Matrix3d(I.diagonal().asDiagonal())).norm(), 1e-15);
  }
  // The point mass: a solid sphere of 1 cm and the link's mass, 0.4 m r^2 per axis.
  const double head_mass = ref.urdf->getLink("HEAD_LINK1")->inertial->mass;
  EXPECT_NEAR(inertia_of(m, "HEAD_LINK1")(1, 1), 0.4 * head_mass * 1e-4, 1e-15);
  // The arm: the negative moment clamped up, then the triangle closed; the other links untouched.
  const Eigen::Matrix3d arm0 = inertia_of(ref, "RARM_LINK2");
  const Eigen::Matrix3d arm = inertia_of(m, "RARM_LINK2");
  const Eigen::Vector3d a = arm.diagonal();
  EXPECT_GE(a[0], 1e-3 * arm0.diagonal().maxCoeff() - 1e-15);
  for (const char* l : {"WAIST", "LLEG_LINK2", "RARM_LINK3"}) {
    EXPECT_EQ(inertia_of(m, l), inertia_of(ref, l)) << l;
  }

  const std::string out = log.text();
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 3) << out;
  for (const char* l : {"LLEG_LINK3", "RARM_LINK2", "HEAD_LINK1"}) {
    EXPECT_THAT(out, HasSubstr("warning " + b.file.string() + ": link '" + l + "' (line " +
                               link_line(t, l) + ") <inertial>: repair_inertia: "))
        << l;
  }
  EXPECT_THAT(out, HasSubstr("inertia (ixx, ixy, ixz, iyy, iyz, izz) (0.0186492, 0, 0, 0.0186492, "
                             "0, 0.04) -> (0.02, "));
}

TEST(UrdfValidation, RepairInertiaLeavesNonFiniteValuesAndBadMassesErrors) {
  const std::string t = hrp2_text();
  std::string broken = set_attribute_in_link(t, "LLEG_LINK3", "izz", "nan");
  broken = set_attribute_in_link(broken, "WAIST", "value", "-8");
  const Broken b(broken);
  const std::string msg = b.error({.repair_inertia = true});
  EXPECT_THAT(msg, HasSubstr("2 problems:"));
  EXPECT_THAT(
      msg, HasSubstr("link 'WAIST' (line " + link_line(t, "WAIST") + ") <inertial>: mass -8 kg"));
  EXPECT_THAT(msg, HasSubstr("link 'LLEG_LINK3' (line " + link_line(t, "LLEG_LINK3") +
                             ") <inertial>: inertia izz nan"));
  EXPECT_THAT(msg, Not(HasSubstr("can be clamped")));
}

TEST(UrdfValidation, RepairInertiaIsAnOptInOfTheRobotManifest) {
  const std::string t = hrp2_text();
  const Broken b(set_attribute_in_link(t, "LLEG_LINK3", "izz", "0.04"));
  const std::string surfaces =
      (mindstep::test::source_dir() / "models/hrp2/surfaces.yaml").string();
  const auto manifest =
      b.dir.write("robot.yaml", "name: hrp2\nurdf: hrp2.urdf\nsurfaces: " + surfaces + "\n");
  EXPECT_THAT(error_of([&] { load_robot(manifest); }),
              HasSubstr("link 'LLEG_LINK3' (line " + link_line(t, "LLEG_LINK3") +
                        ") <inertial>: inertia violates the triangle inequality"));
  b.dir.write("robot.yaml",
              "name: hrp2\nurdf: hrp2.urdf\nsurfaces: " + surfaces + "\nrepair_inertia: true\n");
  CapturedLog log;
  const RobotModel m = load_robot(manifest);
  EXPECT_NEAR(inertia_of(m, "LLEG_LINK3").trace(), 0.08, 1e-12);  // 0.02 + 0.02 + 0.04
  EXPECT_THAT(log.text(), HasSubstr("link 'LLEG_LINK3'"));
  b.dir.write("robot.yaml", "name: hrp2\nurdf: hrp2.urdf\nrepair_inertia: maybe\n");
  EXPECT_THAT(error_of([&] { load_robot(manifest); }), HasSubstr("repair_inertia (line 3)"));
}

}  // namespace
}  // namespace mindstep::robot
