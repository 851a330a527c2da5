// A program (not a plugin) that uses the core's API through morphodev::core.
#include "morphodev/neat/genome.hpp"
#include "morphodev/plugin_registry.hpp"

int main() {
  const morphodev::PluginRegistry registry = morphodev::PluginRegistry::discover({});
  return registry.plugins().empty() ? 0 : 1;
}
