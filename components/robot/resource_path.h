#pragma once
// Where a file a URDF refers to (a <mesh filename>) lives on disk.

#include <filesystem>
#include <string>

namespace mindstep::robot {

/// Resolves a URDF resource reference: a path relative to `urdf_dir` (the folder of the URDF), an
/// absolute path, `file:///absolute/path`, or `package://<package>/<path>`, where <package> is the
/// nearest folder at or above `urdf_dir` that holds a package.xml whose <name> is <package> (the
/// ROS convention; no environment variable is consulted, so the result does not depend on the
/// shell). Does not check that the file exists. Throws std::runtime_error saying what is wrong
/// (empty reference, unsupported URI scheme, package not found); the caller adds the file and
/// element.
std::filesystem::path resolve_urdf_resource(const std::string& reference,
                                            const std::filesystem::path& urdf_dir);

}  // namespace mindstep::robot
