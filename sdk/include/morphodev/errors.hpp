#pragma once

/// @file
/// Errors the core reports. InputError (bad files, parameters or usage) maps to exit code 2;
/// any other exception while running maps to exit code 1.

#include <stdexcept>
#include <string>
#include <vector>

namespace morphodev {

/// One problem found in an input file.
struct Problem {
  /// The file, as the user named it (empty when not from a file).
  std::string file;
  /// JSON pointer of the offending value ("" for the whole document).
  std::string pointer;
  /// What was expected.
  std::string message;

  /// "FILE: /json/pointer: message".
  std::string to_string() const {
    std::string text = file.empty() ? std::string() : file + ": ";
    text += (pointer.empty() ? std::string("/") : pointer) + ": " + message;
    return text;
  }
};

/// Bad input: one or more problems, each naming the file, the pointer and what was expected.
class InputError : public std::runtime_error {
 public:
  /// An error made of several problems.
  explicit InputError(std::vector<Problem> problems)
      : std::runtime_error(join(problems)), problems_(std::move(problems)) {}
  /// An error made of one problem.
  InputError(std::string file, std::string pointer, std::string message)
      : InputError(std::vector<Problem>{Problem{std::move(file), std::move(pointer),
                                                std::move(message)}}) {}

  /// The problems, in the order found.
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  static std::string join(const std::vector<Problem>& problems) {
    std::string text;
    for (const Problem& p : problems) text += (text.empty() ? "" : "\n") + p.to_string();
    return text;
  }
  std::vector<Problem> problems_;
};

/// A plugin library that the loader refuses, or a plugin that fails to build.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace morphodev
