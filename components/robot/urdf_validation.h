#pragma once
// Strict checks of a URDF's raw XML, before urdfdom parses it: urdfdom repairs some errors in
// silence (a NaN inertia becomes a point mass, a NaN mass a massless link, with a warning on
// stderr only) and accepts others (a joint cycle, a missing mesh file, a zero-size box) that fail
// later far from their cause.

#include <filesystem>
#include <string>

namespace mindstep::robot {

/// How strictly the physical values of a URDF are taken.
struct UrdfOptions {
  /// For third-party models only: a non-physical inertia tensor (not positive definite, violating
  /// the triangle inequality of principal moments, or non-zero on a zero mass) is replaced by the
  /// nearest physical one along the same principal axes (each principal moment at least 1e-3 of
  /// the largest and at least that of a 1-cm solid sphere of the link's mass, then the two
  /// smaller raised until they sum to the largest; zero on a zero mass), with one warning per link
  /// naming the link and the old and new values. Non-finite values and bad masses stay errors.
  bool repair_inertia = false;
};

/// Checks the URDF text read from `file` (used in messages, and its folder to resolve meshes):
/// - <inertial>: mass finite and >= 0; all six inertia values present and finite; for a positive
///   mass the tensor positive definite with principal moments satisfying the triangle inequality
///   (to 1e-9 of the largest), for a zero mass the tensor zero;
/// - the joint tree: link and joint names unique, every joint's parent and child an existing link,
///   no link the child of two joints, no joint loop, every link reachable from the root (the
///   parentless link with the largest subtree);
/// - <visual> and <collision> geometry: box sizes, cylinder radius and length, sphere radius
///   finite and > 0; a mesh file (resolved by resolve_urdf_resource) exists; mesh scales finite
///   and non-zero;
/// - <origin> xyz / rpy (joints, inertials, visuals, collisions) three finite numbers each;
///   joint <limit> effort and velocity, <dynamics> damping and friction finite and >= 0.
/// Every problem in the file is collected; the std::runtime_error thrown names the file, then
/// each element (link or joint name, XML line) and what was expected. Returns the text urdfdom
/// should parse: `text` unchanged, or the document with repaired inertias.
std::string validate_urdf(const std::string& text, const std::filesystem::path& file,
                          const UrdfOptions& options = {});

}  // namespace mindstep::robot
