#include "morphodev/io/json_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>

#include "morphodev/errors.hpp"
#include "morphodev/io/json_schema.hpp"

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

/// Finds keys given twice in one object while parsing (JSON parsers keep the last one silently).
class DuplicateKeyFinder {
 public:
  explicit DuplicateKeyFinder(std::string file) : file_(std::move(file)) {}

  bool operator()(int /*depth*/, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        if (frames_.size() >= kMaxJsonDepth) {
          // Deeper documents would exhaust the stack of recursive readers (schema checks).
          throw InputError(file_, pointer(),
                           "nested more than " + std::to_string(kMaxJsonDepth) +
                               " arrays and objects deep; no morphodev file needs that");
        }
        frames_.push_back(Frame{event == Event::object_start, {}, "", 0});
        break;
      case Event::key: {
        Frame& top = frames_.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second) {
          problems_.push_back(
              {file_, pointer(),
               "duplicate key \"" + top.key + "\" (a JSON reader would keep only the last value)"});
        }
        break;
      }
      case Event::object_end:
      case Event::array_end:
        frames_.pop_back();
        advance();
        break;
      case Event::value:
        advance();
        break;
    }
    return true;
  }

  const std::vector<Problem>& problems() const { return problems_; }

 private:
  struct Frame {
    bool object;
    std::set<std::string> keys;
    std::string key;
    std::size_t index;
  };

  void advance() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
  }

  std::string pointer() const {
    std::string text;
    for (const Frame& frame : frames_) {
      text = frame.object ? append_pointer(text, frame.key) : append_pointer(text, frame.index);
    }
    return text;
  }

  std::string file_;
  std::vector<Frame> frames_;
  std::vector<Problem> problems_;
};

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& file) {
  if (text.size() > kMaxJsonFileBytes) {
    throw InputError(file, "", "the text has " + std::to_string(text.size()) +
                                   " bytes; morphodev reads JSON of at most " +
                                   std::to_string(kMaxJsonFileBytes >> 20) + " MiB");
  }
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError(file, "", "not valid JSON at line 1, column 1: the file is empty");
  }
  try {
    DuplicateKeyFinder finder(file);
    nlohmann::json value = nlohmann::json::parse(text, std::ref(finder));
    if (!finder.problems().empty()) throw InputError(finder.problems());
    return value;
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann reports the byte after the offending one; step back so the column points at it.
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    const auto [line, column] = line_and_column(text, offset);
    throw InputError(file, "",
                     "not valid JSON at line " + std::to_string(line) + ", column " +
                         std::to_string(column) + ": " + plain_parse_message(e.what()));
  } catch (const nlohmann::json::out_of_range& e) {
    // A number too large for a double (1e999) is refused by the parser as out_of_range.
    throw InputError(file, "", std::string("not valid JSON: ") + plain_parse_message(e.what()));
  }
}

nlohmann::json read_json_file(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw InputError(name, "", "cannot read the file (it is a directory)");
  }
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (!ec && size > kMaxJsonFileBytes) {
    throw InputError(name, "", "the file has " + std::to_string(size) +
                                   " bytes; morphodev reads JSON files of at most " +
                                   std::to_string(kMaxJsonFileBytes >> 20) + " MiB");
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
