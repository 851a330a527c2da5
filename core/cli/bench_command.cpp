#include "commands.hpp"

namespace morphodev::cli {

void add_bench_command(CLI::App& app, Action& action) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks: NEAT tasks and physics throughput");
  bench->require_subcommand(1);
  add_bench_neat_command(*bench, action);
  add_bench_physics_command(*bench, action);
}

}  // namespace morphodev::cli
