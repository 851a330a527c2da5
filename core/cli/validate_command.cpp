/// @file
/// `morphodev validate FILE...`: checks experiments, suites, robots, genomes, champions and
/// checkpoints without running anything. Prints "FILE: ok" for each valid file; otherwise one line
/// per problem on stderr, "FILE: /json/pointer: what was expected", and exits 2.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "morphodev/experiment/config.hpp"
#include "morphodev/plugin_registry.hpp"

namespace morphodev::cli {

void add_validate_command(CLI::App& app, Action& action) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* command = app.add_subcommand(
      "validate",
      "Check experiment, suite, robot, genome, champion and checkpoint files (exit 0 valid, 2 "
      "invalid)");
  command->add_option("FILE", *files, "Files to check")->required();
  command->callback([files, &action] {
    action = [files] {
      const PluginRegistry& plugins = PluginRegistry::instance();
      bool all_valid = true;
      for (const std::string& file : *files) {
        const std::vector<Problem> problems = validate_file(file, plugins);
        if (problems.empty()) {
          std::cout << file << ": ok\n";
          continue;
        }
        all_valid = false;
        for (const Problem& problem : problems) std::cerr << problem.to_string() << '\n';
      }
      return all_valid ? 0 : 2;
    };
  });
}

}  // namespace morphodev::cli
