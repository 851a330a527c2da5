#pragma once

/// @file
/// Numbers as text: exact for result files (format_double), readable for messages
/// (number_text). Nothing else in morphodev turns a double into text.

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace morphodev {

/// Shortest text that reads back as the same double, so CSV files are exact and reproducible.
inline std::string format_double(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

/// A number as messages show it: printf's %g with the fewest significant digits, 6 or more,
/// that read back as the same double (0.1, 0.0001, 1e+08, 0.123456789), so a message never
/// rounds a value into another one.
inline std::string number_text(double value) {
  char buffer[64];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

}  // namespace morphodev
