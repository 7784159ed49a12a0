#include "support/summary_file.h"

#include <fstream>

namespace mindstep::test {

SummaryLines read_summary_lines(const std::filesystem::path& file) {
  SummaryLines lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    const auto sp = line.find(':');
    if (sp == std::string::npos || line.empty() || line.front() == ' ') continue;
    std::string value = line.substr(sp + 1);
    if (!value.empty() && value.front() == ' ') value.erase(0, 1);
    lines[line.substr(0, sp)] = value;
  }
  return lines;
}

}  // namespace mindstep::test
