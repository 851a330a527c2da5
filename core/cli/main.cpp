#include <iostream>

#include "commands.hpp"
#include "mpi_coordinator.hpp"
#include "morphodev/errors.hpp"
#include "morphodev/version.hpp"

int main(int argc, char** argv) {
  using namespace morphodev;
  CLI::App app{"morphodev: evolve NEAT controllers while a simulated robot's body develops"};
  app.set_version_flag("--version", std::string(kVersion));
  app.require_subcommand(1);
  cli::Action action;
  cli::add_run_command(app, action);
  cli::add_validate_command(app, action);
  cli::add_plugins_command(app, action);
  cli::add_evaluate_command(app, action);
  cli::add_robustness_command(app, action);
  cli::add_analyze_command(app, action);
  cli::add_bench_command(app, action);
  cli::add_compare_command(app, action);
  cli::add_genome_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    const std::unique_ptr<RunCoordinator> coordinator = cli::make_mpi_coordinator(&argc, &argv);
    cli::set_process_coordinator(coordinator.get());
    return action ? action() : 2;
  } catch (const InputError& e) {
    for (const Problem& p : e.problems()) std::cerr << p.to_string() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "morphodev: " << e.what() << '\n';
    return 1;
  }
}
