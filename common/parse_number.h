#pragma once
// Strict number parsing for values read from files and specs: the whole text must be the number,
// and an error names the field and where it came from (not std::stoull's bare "stoull").
// Header-only, for every module.

#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mb {

/// Parses all of `text` as a decimal integer (an optional '-', digits) in [lo, hi]; throws
/// std::runtime_error "WHERE: FIELD 'TEXT' is not an integer" or "... is outside LO..HI".
inline std::int64_t parseInteger(std::string_view text, std::int64_t lo, std::int64_t hi, const std::string& field,
                                 const std::string& where) {
  std::int64_t v = 0;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, v);
  const std::string quoted = field + " '" + std::string(text) + "'";
  if (text.empty() || (ec != std::errc() && ec != std::errc::result_out_of_range) || p != end)
    throw std::runtime_error(where + ": " + quoted + " is not an integer");
  if (ec == std::errc::result_out_of_range || v < lo || v > hi)
    throw std::runtime_error(where + ": " + quoted + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
  return v;
}

/// Parses all of `text` as a decimal integer in 0..2^64-1 (no sign); errors as parseInteger.
inline std::uint64_t parseUnsigned(std::string_view text, const std::string& field, const std::string& where) {
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, v);
  const std::string quoted = field + " '" + std::string(text) + "'";
  if (text.empty() || (ec != std::errc() && ec != std::errc::result_out_of_range) || p != end)
    throw std::runtime_error(where + ": " + quoted + " is not a non-negative integer");
  if (ec == std::errc::result_out_of_range) throw std::runtime_error(where + ": " + quoted + " is above 2^64-1");
  return v;
}

/// Parses all of `text` as a finite decimal number; throws std::runtime_error naming the field.
inline double parseFinite(std::string_view text, const std::string& field, const std::string& where) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || p != end || !std::isfinite(v))
    throw std::runtime_error(where + ": " + field + " '" + std::string(text) + "' is not a finite number");
  return v;
}

}  // namespace mb
