#pragma once

/// @file
/// Reading JSON files with errors that name the file, the place and what went wrong.

#include <filesystem>

#include <nlohmann/json.hpp>

namespace morphodev {

/// Reads and parses a JSON file.
/// @throws InputError "FILE: /: not valid JSON at line L, column C: ..." (also for empty files);
/// "FILE: /: cannot read the file (...)" for a missing or unreadable file.
nlohmann::json read_json_file(const std::filesystem::path& file);

/// Parses JSON text that came from `file` (used in messages only).
/// @throws InputError "FILE: /: not valid JSON at line L, column C: ..." as read_json_file.
nlohmann::json parse_json_text(const std::string& text, const std::string& file);

}  // namespace morphodev
