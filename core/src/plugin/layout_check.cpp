#include "plugin/layout_check.hpp"

#include <cstring>
#include <vector>

namespace morphodev {

namespace {

std::string text_or_none(const char* text) {
  return text == nullptr ? "(none)" : text;
}

std::string layout_text(const LayoutEntry& entry) {
  return std::to_string(entry.size) + " bytes (alignment " + std::to_string(entry.alignment) + ")";
}

}  // namespace

std::string layout_problem(const LayoutRecord& plugin, const LayoutRecord& core) {
  std::vector<std::string> differences;
  if (plugin.standard_library == nullptr ||
      std::strcmp(plugin.standard_library, core.standard_library) != 0) {
    differences.push_back("standard library " + text_or_none(plugin.standard_library) +
                          " in the plugin, " + core.standard_library + " in this morphodev");
  }
  if (plugin.entries == nullptr || plugin.count != core.count) {
    differences.push_back("the plugin's record lists " + std::to_string(plugin.count) +
                          " types, this morphodev's " + std::to_string(core.count));
  } else {
    for (std::size_t i = 0; i < core.count; ++i) {
      const LayoutEntry& theirs = plugin.entries[i];
      const LayoutEntry& ours = core.entries[i];
      if (theirs.type == nullptr || std::strcmp(theirs.type, ours.type) != 0) {
        differences.push_back("the plugin's record lists " + text_or_none(theirs.type) +
                              " where this morphodev's lists " + ours.type);
      } else if (theirs.size != ours.size || theirs.alignment != ours.alignment) {
        differences.push_back(std::string(ours.type) + " is " + layout_text(theirs) +
                              " in the plugin, " + layout_text(ours) + " in this morphodev");
      }
    }
  }
  if (differences.empty()) return "";
  std::string text = "ABI layout mismatch: ";
  for (std::size_t i = 0; i < differences.size(); ++i) {
    text += (i == 0 ? "" : "; ") + differences[i];
  }
  return text +
         "; rebuild the plugin against this morphodev's SDK with the same compiler settings and "
         "standard library";
}

}  // namespace morphodev
