#include <set>
#include <utility>

#include "experiment/config_internal.hpp"

namespace morphodev::detail {
namespace {

/// Whether the patch holds a value at the pointer's first token (so it set that part).
bool patch_sets(const nlohmann::json& patch, const std::string& pointer) {
  if (pointer.empty() || !patch.is_object()) return false;
  const nlohmann::json* node = &patch;
  std::size_t start = 1;
  bool any = false;
  while (start <= pointer.size()) {
    const std::size_t end = std::min(pointer.find('/', start), pointer.size());
    std::string token = pointer.substr(start, end - start);
    for (std::size_t at = token.find("~1"); at != std::string::npos; at = token.find("~1", at)) {
      token.replace(at, 2, "/");
    }
    for (std::size_t at = token.find("~0"); at != std::string::npos; at = token.find("~0", at)) {
      token.replace(at, 2, "~");
    }
    if (node->is_object() && node->contains(token)) {
      node = &node->at(token);
      any = true;
    } else {
      // A merge patch replaces arrays and scalars whole: what lies below a set value is the
      // patch's too.
      return any && !node->is_object();
    }
    start = end + 1;
  }
  return any;
}

}  // namespace

void attribute_problems(std::vector<Problem>* problems, const std::string& merged_file,
                        const nlohmann::json& patch, const std::string& patch_file,
                        const std::string& patch_prefix, const std::string& base_file,
                        const std::string& base_prefix) {
  for (Problem& problem : *problems) {
    if (problem.file != merged_file) continue;
    if (patch_sets(patch, problem.pointer)) {
      problem.file = patch_file;
      problem.pointer = patch_prefix + problem.pointer;
    } else {
      problem.file = base_file;
      problem.pointer = base_prefix + problem.pointer;
    }
  }
}

std::vector<Problem> unique_problems(const std::vector<Problem>& problems) {
  std::vector<Problem> kept;
  std::set<std::string> seen;
  for (const Problem& problem : problems) {
    if (seen.insert(problem.to_string()).second) kept.push_back(problem);
  }
  return kept;
}

}  // namespace morphodev::detail
