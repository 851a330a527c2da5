// The conformance program's main: Catch2's session plus `--plugin NAME` (default: the
// environment variable MORPHODEV_CONFORMANCE_PLUGIN, else physics.ode) and `--robot FILE`.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <cstdlib>

#include "conformance_context.hpp"

int main(int argc, char** argv) {
  Catch::Session session;
  std::string plugin = "physics.ode";
  if (const char* env = std::getenv("MORPHODEV_CONFORMANCE_PLUGIN")) plugin = env;
  using Catch::clara::Opt;
  std::string robot;
  session.cli(session.cli() | Opt(plugin, "name")["--plugin"]("physics plugin under test") |
              Opt(robot, "file")["--robot"]("quadruped robot file (default: the study's)"));
  if (const int rc = session.applyCommandLine(argc, argv); rc != 0) return rc;
  morphodev::conformance::set_plugin_name(plugin);
  if (!robot.empty()) morphodev::conformance::set_robot_file(robot);
  return session.run();
}
