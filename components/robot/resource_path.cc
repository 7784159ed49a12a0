#include "robot/resource_path.h"

#include <tinyxml2.h>

#include <stdexcept>
#include <system_error>

namespace mindstep::robot {
namespace {

// The <name> of dir/package.xml, or "" when there is no readable package manifest.
std::string package_name(const std::filesystem::path& dir) {
  const std::filesystem::path manifest = dir / "package.xml";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(manifest, ec)) {
    return "";
  }
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(manifest.string().c_str()) != tinyxml2::XML_SUCCESS) {
    return "";
  }
  const tinyxml2::XMLElement* package = doc.FirstChildElement("package");
  const tinyxml2::XMLElement* name = package ? package->FirstChildElement("name") : nullptr;
  return name && name->GetText() ? name->GetText() : "";
}

}  // namespace

std::filesystem::path resolve_urdf_resource(const std::string& reference,
                                            const std::filesystem::path& urdf_dir) {
  if (reference.empty()) {
    throw std::runtime_error("empty file name");
  }
  constexpr std::string_view kPackage = "package://";
  constexpr std::string_view kFile = "file://";
  const std::string_view ref = reference;
  if (ref.starts_with(kFile)) {
    const std::filesystem::path p(std::string(ref.substr(kFile.size())));
    if (!p.is_absolute()) {
      throw std::runtime_error("'" + reference + "': a file:// URI needs an absolute path");
    }
    return p;
  }
  if (ref.starts_with(kPackage)) {
    const std::string_view rest = ref.substr(kPackage.size());
    const std::size_t slash = rest.find('/');
    if (slash == 0 || slash == std::string_view::npos || slash + 1 == rest.size()) {
      throw std::runtime_error("'" + reference + "': expected package://<package>/<path>");
    }
    const std::string package(rest.substr(0, slash));
    const std::filesystem::path inside(std::string(rest.substr(slash + 1)));
    std::filesystem::path dir =
        urdf_dir.empty() ? std::filesystem::current_path() : std::filesystem::absolute(urdf_dir);
    for (dir = dir.lexically_normal();; dir = dir.parent_path()) {
      if (package_name(dir) == package) {
        return dir / inside;
      }
      if (dir == dir.parent_path()) {
        break;
      }
    }
    throw std::runtime_error("'" + reference + "': package '" + package +
                             "' not found (no package.xml naming it in " + urdf_dir.string() +
                             " or a folder above it)");
  }
  if (const std::size_t colon = ref.find("://"); colon != std::string_view::npos) {
    throw std::runtime_error("'" + reference + "': unsupported URI scheme '" +
                             std::string(ref.substr(0, colon)) +
                             "' (expected a path, file:// or package://)");
  }
  const std::filesystem::path p(reference);
  return p.is_absolute() ? p : urdf_dir / p;
}

}  // namespace mindstep::robot
