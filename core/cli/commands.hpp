#pragma once

/// @file
/// The subcommands of the morphodev program, one file each. Each add_* function declares its
/// subcommand and, when it is chosen, sets the action that main() runs.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace morphodev::cli {

/// The chosen subcommand's work; returns the process exit code (0 ok, 1 failure, 2 bad input).
using Action = std::function<int()>;

/// `morphodev run FILE ...`
void add_run_command(CLI::App& app, Action& action);
/// `morphodev validate FILE...`
void add_validate_command(CLI::App& app, Action& action);
/// `morphodev plugins [--json]`
void add_plugins_command(CLI::App& app, Action& action);
/// `morphodev evaluate ...`
void add_evaluate_command(CLI::App& app, Action& action);
/// `morphodev robustness ...`
void add_robustness_command(CLI::App& app, Action& action);
/// `morphodev analyze ...`
void add_analyze_command(CLI::App& app, Action& action);
/// `morphodev compare EXPERIMENT --physics A,B ...` (compare_command.cpp)
void add_compare_command(CLI::App& app, Action& action);
/// `morphodev genome import FILE ...` (genome_command.cpp)
void add_genome_command(CLI::App& app, Action& action);
/// `morphodev bench neat|physics|study|fidelity ...`
void add_bench_command(CLI::App& app, Action& action);

/// Runs the analysis of a results folder (what `morphodev analyze DIR ARGS...` does); returns
/// the exit code.
int run_analysis(const std::filesystem::path& results, const std::vector<std::string>& arguments);

/// `morphodev bench neat TASK ...`, under the bench subcommand.
void add_bench_neat_command(CLI::App& bench, Action& action);
/// `morphodev bench physics ...`, under the bench subcommand.
void add_bench_physics_command(CLI::App& bench, Action& action);
/// `morphodev bench study ...`, under the bench subcommand.
void add_bench_study_command(CLI::App& bench, Action& action);
/// `morphodev bench fidelity ...`, under the bench subcommand.
void add_bench_fidelity_command(CLI::App& bench, Action& action);

}  // namespace morphodev::cli
