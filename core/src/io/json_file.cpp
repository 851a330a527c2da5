#include "morphodev/io/json_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "morphodev/errors.hpp"

namespace morphodev {
namespace {

/// Line and column (both from 1) of the byte at a 0-based offset.
std::pair<std::size_t, std::size_t> line_and_column(const std::string& text, std::size_t offset) {
  std::size_t line = 1;
  std::size_t column = 1;
  const std::size_t end = std::min(offset, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

/// nlohmann's message without its "[json.exception...] parse error at ...: " prefix.
std::string plain_parse_message(const std::string& what) {
  std::string message = what;
  const std::size_t bracket = message.find("] ");
  if (message.rfind("[json.exception", 0) == 0 && bracket != std::string::npos) {
    message = message.substr(bracket + 2);
  }
  const std::size_t colon = message.find(": ");
  if (message.rfind("parse error", 0) == 0 && colon != std::string::npos) {
    message = message.substr(colon + 2);
  }
  return message;
}

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& file) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError(file, "", "not valid JSON at line 1, column 1: the file is empty");
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann reports the byte after the offending one; step back so the column points at it.
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    const auto [line, column] = line_and_column(text, offset);
    throw InputError(file, "",
                     "not valid JSON at line " + std::to_string(line) + ", column " +
                         std::to_string(column) + ": " + plain_parse_message(e.what()));
  }
}

nlohmann::json read_json_file(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw InputError(name, "", "cannot read the file (it is a directory)");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw InputError(name, "", std::string("cannot read the file (") + std::strerror(errno) + ")");
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) {
    throw InputError(name, "", std::string("cannot read the file (") + std::strerror(errno) + ")");
  }
  return parse_json_text(buffer.str(), name);
}

}  // namespace morphodev
