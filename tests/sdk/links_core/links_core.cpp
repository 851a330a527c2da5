// A library built like a plugin that links the core (which a plugin must not): the plugin link
// test expects to find the core in its link closure and core code among its symbols.

#include <string>

#include "morphodev/io/json_schema.hpp"

extern "C" __attribute__((visibility("default"))) const char* fixture_links_core_text() {
  static const std::string text = morphodev::append_pointer("/a", "b");
  return text.c_str();
}
