#include "support/edf_writer.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace mindstep::test {
namespace {

void put(std::vector<char>& out, const std::string& text, std::size_t width) {
  if (text.size() > width) throw std::invalid_argument("EDF field '" + text + "' too wide");
  out.insert(out.end(), text.begin(), text.end());
  out.insert(out.end(), width - text.size(), ' ');
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

std::vector<char> edf_bytes(const EdfSpec& spec) {
  const std::size_t ns = spec.signals.size();
  std::vector<char> out;
  put(out, "0", 8);
  put(out, "X X X X", 80);
  put(out, "Startdate 01-JAN-2020 X X X", 80);
  put(out, "01.01.20", 8);
  put(out, "00.00.00", 8);
  put(out, std::to_string(256 * (ns + 1)), 8);
  put(out, "", 44);
  put(out, std::to_string(spec.records), 8);
  put(out, spec.record_duration, 8);
  put(out, std::to_string(ns), 4);
  for (const auto& s : spec.signals) put(out, s.label, 16);
  for (std::size_t i = 0; i < ns; ++i) put(out, "AgAgCl electrode", 80);
  for (std::size_t i = 0; i < ns; ++i) put(out, "uV", 8);
  for (const auto& s : spec.signals) put(out, number(s.physical_min), 8);
  for (const auto& s : spec.signals) put(out, number(s.physical_max), 8);
  for (const auto& s : spec.signals) put(out, std::to_string(s.digital_min), 8);
  for (const auto& s : spec.signals) put(out, std::to_string(s.digital_max), 8);
  for (std::size_t i = 0; i < ns; ++i) put(out, "HP:0.1Hz", 80);
  for (const auto& s : spec.signals) put(out, std::to_string(s.samples_per_record), 8);
  for (std::size_t i = 0; i < ns; ++i) put(out, "", 32);
  std::vector<std::size_t> next(ns, 0);
  for (int r = 0; r < spec.records; ++r) {
    for (std::size_t s = 0; s < ns; ++s) {
      for (int k = 0; k < spec.signals[s].samples_per_record; ++k) {
        const std::size_t i = next[s]++;
        const std::int16_t v =
            spec.sample != nullptr
                ? spec.sample(s, i)
                : static_cast<std::int16_t>(static_cast<int>((100 * s + i) % 2000) - 1000);
        const auto u = static_cast<std::uint16_t>(v);
        out.push_back(static_cast<char>(u & 0xFF));
        out.push_back(static_cast<char>(u >> 8));
      }
    }
  }
  return out;
}

void write_file(const std::filesystem::path& path, const std::vector<char>& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!f) throw std::runtime_error("cannot write " + path.string());
}

void set_edf_field(std::vector<char>& bytes, std::size_t offset, std::size_t width,
                   const std::string& text) {
  if (text.size() > width || offset + width > bytes.size()) {
    throw std::invalid_argument("set_edf_field: '" + text + "' does not fit at " +
                                std::to_string(offset));
  }
  for (std::size_t i = 0; i < width; ++i) bytes[offset + i] = i < text.size() ? text[i] : ' ';
}

}  // namespace mindstep::test
