// The conformance program's main: Catch2's session plus `--plugin NAME` (default: the
// environment variable MORPHODEV_CONFORMANCE_PLUGIN, else physics.ode).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <cstdlib>

#include "conformance_context.hpp"

int main(int argc, char** argv) {
  Catch::Session session;
  std::string plugin = "physics.ode";
  if (const char* env = std::getenv("MORPHODEV_CONFORMANCE_PLUGIN")) plugin = env;
  using Catch::clara::Opt;
  session.cli(session.cli() | Opt(plugin, "name")["--plugin"]("physics plugin under test"));
  if (const int rc = session.applyCommandLine(argc, argv); rc != 0) return rc;
  morphodev::conformance::set_plugin_name(plugin);
  return session.run();
}
