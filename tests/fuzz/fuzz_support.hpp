#pragma once

// Shared by the fuzz targets: bytes to a JSON document the way morphodev reads files.
// Bad input must end as InputError (exit 2 with a pointer); any other exception, crash, hang
// or out-of-memory is a finding.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "morphodev/errors.hpp"
#include "morphodev/io/json_file.hpp"

namespace morphodev::fuzz {

/// The document, or nothing when the parser refused it (as it must, with an InputError).
inline std::optional<nlohmann::json> parse(const std::uint8_t* data, std::size_t size,
                                           const std::string& file) {
  try {
    return parse_json_text(std::string(reinterpret_cast<const char*>(data), size), file);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

}  // namespace morphodev::fuzz
