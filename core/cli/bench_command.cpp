#include "commands.hpp"

namespace morphodev::cli {

void add_bench_command(CLI::App& app, Action& action) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks: NEAT tasks, physics throughput, the study, physics fidelity");
  bench->require_subcommand(1);
  add_bench_neat_command(*bench, action);
  add_bench_physics_command(*bench, action);
  add_bench_study_command(*bench, action);
  add_bench_fidelity_command(*bench, action);
}

}  // namespace morphodev::cli
