#pragma once
// The `key: value` lines of a run summary (the controller's, the simulated user's): what the
// process tests read back. Indented lines (items of a list) are skipped; a missing file gives an
// empty map, so the test's own check names what is missing.

#include <filesystem>
#include <map>
#include <string>

namespace mindstep::test {

using SummaryLines = std::map<std::string, std::string>;

SummaryLines read_summary_lines(const std::filesystem::path& file);

}  // namespace mindstep::test
