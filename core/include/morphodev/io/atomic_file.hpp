#pragma once

/// @file
/// Crash-safe file writes.

#include <filesystem>
#include <string>

namespace morphodev {

/// Writes content to path atomically (temp file in the same folder, fsync, rename). A reader
/// sees the old or the new file, never a partial one. The folder must exist.
/// @throws std::runtime_error naming the file when any step fails (the temp file is removed).
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace morphodev
