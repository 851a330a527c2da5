#pragma once

/// @file
/// Reading JSON files with errors that name the file, the place and what went wrong.

#include <cstddef>
#include <cstdint>
#include <filesystem>

#include <nlohmann/json.hpp>

namespace morphodev {

/// The largest JSON file morphodev reads (parsing takes about ten times its size in memory).
inline constexpr std::uintmax_t kMaxJsonFileBytes = std::uintmax_t{512} << 20;

/// The deepest nesting of arrays and objects morphodev reads (recursive readers such as the
/// schema check would otherwise exhaust the stack).
inline constexpr std::size_t kMaxJsonDepth = 256;

/// Reads and parses a JSON file.
/// @throws InputError "FILE: /: not valid JSON at line L, column C: ..." (also for empty files);
/// "FILE: /: cannot read the file (...)" for a missing or unreadable file; a file larger than
/// kMaxJsonFileBytes or nested deeper than kMaxJsonDepth is refused the same way.
nlohmann::json read_json_file(const std::filesystem::path& file);

/// Parses JSON text that came from `file` (used in messages only).
/// @throws InputError "FILE: /: not valid JSON at line L, column C: ..." as read_json_file.
nlohmann::json parse_json_text(const std::string& text, const std::string& file);

}  // namespace morphodev
