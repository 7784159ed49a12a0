#include "fuzz/mutator.h"

#include <cstdlib>
#include <sstream>

namespace mindstep::fuzz {
namespace {

std::size_t ascii_size(const std::vector<char>& b, std::size_t offset, std::size_t width) {
  if (offset + width > b.size()) return 0;
  const std::string s(b.data() + offset, width);
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  return v > 0 ? static_cast<std::size_t>(v) : 0;
}

// Values that have broken readers: bounds, overflow, NaN, signs, types.
const std::vector<std::string> kHostile = {"0",
                                           "-1",
                                           "1",
                                           "1e9",
                                           "1e-9",
                                           "nan",
                                           ".nan",
                                           "NaN",
                                           "inf",
                                           "-inf",
                                           ".inf",
                                           "-.inf",
                                           "1e308",
                                           "-1e308",
                                           "1e12",
                                           "99999999",
                                           "-99999999",
                                           "9223372036854775807",
                                           "18446744073709551616",
                                           "4294967296",
                                           "65536",
                                           "0.5",
                                           "1e-300",
                                           "2147483648",
                                           "",
                                           "abc",
                                           "~",
                                           "[]",
                                           "{}",
                                           "\"\"",
                                           "true",
                                           "0x10",
                                           "1,5",
                                           "-0",
                                           "4097",
                                           "100001",
                                           "1e5"};

bool is_number(const std::string& s) {
  if (s.empty()) return false;
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

bool is_nan_text(const std::string& s) { return s == "nan" || s == ".nan" || s == "NaN"; }

}  // namespace

std::vector<HeaderField> edf_header_fields(const std::vector<char>& bytes) {
  std::vector<HeaderField> f = {{184, 8, "number of header bytes"},
                                {236, 8, "number of data records"},
                                {244, 8, "duration of a data record"},
                                {252, 4, "number of signals"},
                                {192, 44, "reserved (EDF+C/D)"}};
  const std::size_t ns = ascii_size(bytes, 252, 4);
  if (ns == 0 || 256 * (ns + 1) > bytes.size())
    return bytes.size() >= 256 ? f : std::vector<HeaderField>{};
  // Per-signal fields: (offset of the block in units of ns, width).
  const struct {
    std::size_t block, width;
    const char* name;
  } sig[] = {{0, 16, "label"},
             {96, 8, "physical dimension"},
             {104, 8, "physical minimum"},
             {112, 8, "physical maximum"},
             {120, 8, "digital minimum"},
             {128, 8, "digital maximum"},
             {216, 8, "samples per record"}};
  for (std::size_t s = 0; s < ns; ++s) {
    for (const auto& g : sig) {
      f.push_back({256 + g.block * ns + g.width * s, g.width,
                   "signal " + std::to_string(s) + " " + g.name});
    }
  }
  return f;
}

const std::string& Mutator::hostile_value() { return kHostile[below(kHostile.size())]; }

std::vector<char> Mutator::mutate_binary(const std::vector<char>& in,
                                         const std::vector<HeaderField>& fields,
                                         std::size_t header_bytes, Mutation& what) {
  std::vector<char> out = in;
  std::ostringstream d;
  const std::size_t kind = below(10);
  if (kind < 5 && !fields.empty()) {
    // Header-field edits: one to three fields at once (consistent-looking lies get further).
    const std::size_t n = 1 + below(3);
    for (std::size_t k = 0; k < n; ++k) {
      const HeaderField& f = fields[below(fields.size())];
      std::string v = hostile_value();
      if (below(4) == 0) v = std::to_string(static_cast<long long>(below(200000)) - 1000);
      v = v.substr(0, f.width);
      for (std::size_t i = 0; i < f.width && f.offset + i < out.size(); ++i) {
        out[f.offset + i] = i < v.size() ? v[i] : ' ';
      }
      d << "field '" << f.name << "' := '" << v << "'; ";
    }
  } else if (kind < 8) {
    const std::size_t n = 1 + below(8);
    const std::size_t span = below(4) == 0 ? out.size() : std::min(out.size(), header_bytes);
    for (std::size_t k = 0; k < n && span > 0; ++k) {
      const std::size_t at = below(span);
      if (below(2) == 0) {
        out[at] = static_cast<char>(out[at] ^ static_cast<char>(1u << below(8)));
        d << "bit flip at " << at << "; ";
      } else {
        out[at] = static_cast<char>(below(256));
        d << "byte at " << at << " := " << static_cast<int>(static_cast<unsigned char>(out[at]))
          << "; ";
      }
    }
  } else {
    const std::size_t keep = below(3) == 0 ? below(std::min(out.size(), header_bytes + 16) + 1)
                                           : out.size() - std::min(out.size(), 1 + below(4096));
    out.resize(keep);
    d << "truncated to " << keep << " bytes";
  }
  what.description = d.str();
  return out;
}

std::string Mutator::mutate_text(const std::string& in, Mutation& what) {
  std::vector<std::string> lines;
  {
    std::istringstream s(in);
    for (std::string l; std::getline(s, l);) lines.push_back(l);
  }
  std::ostringstream d;
  const std::size_t kind = below(10);
  if (kind < 6 && !lines.empty()) {
    // Value edit on a "key: value" line (a value, not a nested mapping or a comment).
    std::vector<std::size_t> candidates;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const std::string t = trim(lines[i]);
      const auto colon = t.find(": ");
      if (t.empty() || t[0] == '#' || colon == std::string::npos) continue;
      if (trim(t.substr(colon + 2)).empty() || trim(t.substr(colon + 2))[0] == '|') continue;
      candidates.push_back(i);
    }
    if (!candidates.empty()) {
      const std::size_t i = candidates[below(candidates.size())];
      const auto colon = lines[i].find(": ");
      std::string old_value = trim(lines[i].substr(colon + 2));
      if (const auto hash = old_value.find(" #"); hash != std::string::npos)
        old_value = trim(old_value.substr(0, hash));
      const std::string v = hostile_value();
      lines[i] = lines[i].substr(0, colon + 2) + v;
      what.numeric_value_made_nan = is_number(old_value) && is_nan_text(v);
      what.edited_line = lines[i];
      d << "line " << i + 1 << " value '" << old_value << "' := '" << v << "'";
    }
  } else if (kind < 8 && !lines.empty()) {
    const std::size_t i = below(lines.size());
    switch (below(3)) {
      case 0:
        lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i), lines[i]);
        d << "line " << i + 1 << " duplicated";
        break;
      case 1:
        lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(i));
        d << "line " << i + 1 << " deleted";
        break;
      default:
        lines[i] = std::string(below(2) == 0 ? 1 : 3, ' ') + lines[i];
        d << "line " << i + 1 << " indented";
    }
  }
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  if (kind >= 8 || d.str().empty()) {
    if (below(2) == 0 && !out.empty()) {
      const std::size_t at = below(out.size());
      out[at] = static_cast<char>(below(256));
      d << "byte at " << at << " := " << static_cast<int>(static_cast<unsigned char>(out[at]));
    } else {
      out.resize(below(out.size() + 1));
      d << "truncated to " << out.size() << " bytes";
    }
  }
  what.description = d.str();
  return out;
}

}  // namespace mindstep::fuzz
