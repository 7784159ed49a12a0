#pragma once
// Seeded mutations of input files for the input fuzz test: byte flips, truncations and edits of
// the fields a reader parses (EDF/BDF header fields; YAML scalar values, lines and keys). Every
// mutation is a pure function of the input and the seed, so a failing case can be replayed.

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace mindstep::fuzz {

/// One ASCII header field: offset and width in bytes, and a name for reports.
struct HeaderField {
  std::size_t offset = 0;
  std::size_t width = 0;
  std::string name;
};

/// The fields of an EDF/BDF header (fixed part and every signal's part) read from its bytes;
/// empty if the bytes are not long enough for the header they declare.
std::vector<HeaderField> edf_header_fields(const std::vector<char>& bytes);

/// What a mutation did, for the failure report and for the NaN property.
struct Mutation {
  std::string description;
  /// A YAML value that was numeric before the mutation now reads as NaN.
  bool numeric_value_made_nan = false;
  std::string edited_line;  ///< the edited YAML line, when there is one
};

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}

  /// Binary input: flips bits or sets bytes (mostly inside the first `header_bytes`), truncates,
  /// or writes a hostile value (huge, negative, zero, NaN, text) into one of `fields`.
  std::vector<char> mutate_binary(const std::vector<char>& in,
                                  const std::vector<HeaderField>& fields, std::size_t header_bytes,
                                  Mutation& what);

  /// YAML text: replaces a scalar value (NaN, infinities, huge, negative, zero, wrong types),
  /// duplicates or deletes a line, breaks indentation, flips bytes or truncates.
  std::string mutate_text(const std::string& in, Mutation& what);

 private:
  std::size_t below(std::size_t n) {
    return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
  }
  const std::string& hostile_value();

  std::mt19937_64 rng_;
};

}  // namespace mindstep::fuzz
