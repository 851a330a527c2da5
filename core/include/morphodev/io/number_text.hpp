#pragma once

/// @file
/// Numbers as text for result files.

#include <charconv>
#include <string>

namespace morphodev {

/// Shortest text that reads back as the same double, so CSV files are exact and reproducible.
inline std::string format_double(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

}  // namespace morphodev
