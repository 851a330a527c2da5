/// @file
/// `morphodev bench fidelity RESULTS... [--setting JSON]... [--champion FILE=FITNESS]...`:
/// genomes of evolved populations (the runs' checkpoints) and champions evaluated under the
/// experiment's own physics settings (the reference) and under cheaper settings; per setting
/// the CPU time per evaluation, Spearman's rank correlation with the reference, the median
/// absolute fitness difference, and each champion's fitness as a share of a target (for
/// example its fitness in the study's simulator).

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numeric>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "morphodev/errors.hpp"
#include "morphodev/experiment/config.hpp"
#include "morphodev/experiment/evaluator.hpp"
#include "morphodev/experiment/result_files.hpp"
#include "morphodev/experiment/results.hpp"
#include "morphodev/experiment/worker_threads.hpp"
#include "morphodev/io/json_file.hpp"
#include "morphodev/neat/population.hpp"
#include "morphodev/neat/quantile.hpp"
#include "morphodev/plugin_registry.hpp"

namespace morphodev::cli {
namespace {

namespace fs = std::filesystem;

struct BenchFidelityOptions {
  std::vector<std::string> results;
  std::vector<std::string> settings;
  std::vector<std::string> champions;
  std::string reference;  // JSON object overriding the experiments' physics parameters
  int per_run = 10;
  int threads = 0;
  bool json = false;
};

/// A genome evaluated under every setting.
struct Subject {
  const Evaluator* evaluator = nullptr;
  neat::Genome genome;
  int generation = 0;
  double target = 0.0;  // champions: the fitness to reach (0: none)
  std::string label;
};

/// Average ranks (1-based), ties sharing their mean rank.
std::vector<double> ranks(const std::vector<double>& values) {
  std::vector<size_t> order(values.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return values[a] < values[b]; });
  std::vector<double> rank(values.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]]) ++j;
    for (size_t k = i; k <= j; ++k) rank[order[k]] = 0.5 * static_cast<double>(i + j) + 1.0;
    i = j + 1;
  }
  return rank;
}

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

nlohmann::json parse_object(const std::string& text, const std::string& option) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object()) throw InputError("", option, "a JSON object, got " + text);
  return j;
}

int bench_fidelity(const BenchFidelityOptions& options) {
  if (options.results.empty()) throw InputError("", "RESULTS", "at least one results folder");
  if (options.per_run < 0) throw InputError("", "--per-run", "0 or more");
  const PluginRegistry& plugins = PluginRegistry::instance();
  const WorkerThreads workers(options.threads);
  const int threads = workers.count();
  std::vector<nlohmann::json> settings{
      options.reference.empty() ? nlohmann::json::object()
                                : parse_object(options.reference, "--reference")};
  std::vector<std::string> labels{"reference " + settings[0].dump()};
  std::vector<nlohmann::json> settings_only{settings[0]};
  for (const std::string& s : options.settings) {
    nlohmann::json overrides = settings[0];
    overrides.update(parse_object(s, "--setting"));
    settings.push_back(overrides);
    settings_only.push_back(parse_object(s, "--setting"));
    labels.push_back(parse_object(s, "--setting").dump());
  }
  // evaluators[folder][setting]
  std::vector<std::vector<std::unique_ptr<Evaluator>>> evaluators;
  std::vector<Subject> subjects;
  std::vector<ExperimentConfig> configs;
  auto add_folder = [&](const fs::path& folder) {
    ExperimentConfig config = load_results_experiment(folder, plugins);
    std::vector<std::unique_ptr<Evaluator>> row;
    for (size_t s = 0; s < settings.size(); ++s) {
      ExperimentConfig c = config;
      nlohmann::json merged = c.physics.params;
      // "plugin" names another physics backend; its parameters then start from its defaults.
      const nlohmann::json given = s == 0 ? settings[0] : settings_only[s];
      if (given.contains("plugin")) {
        if (!given["plugin"].is_string()) throw InputError("", "--setting", "plugin: a name");
        c.physics.plugin = given["plugin"].get<std::string>();
        merged = given;
        merged.erase("plugin");
      } else {
        merged.update(settings[s]);
      }
      // "physics_step" is the experiment's step size, not a plugin parameter.
      if (merged.contains("physics_step")) {
        if (!merged["physics_step"].is_number() || !(merged["physics_step"].get<double>() > 0)) {
          throw InputError("", "--setting", "physics_step: a step size in seconds > 0");
        }
        c.evaluation.physics_step = merged["physics_step"].get<double>();
        merged.erase("physics_step");
      }
      // "robot" replaces the robot file (the same morphology parameters apply), e.g. a variant
      // with the held legs locked.
      if (merged.contains("robot")) {
        if (!merged["robot"].is_string()) throw InputError("", "--setting", "robot: a robot file");
        c.robot_file = fs::absolute(merged["robot"].get<std::string>());
        c.robot = std::make_shared<const RobotModel>(RobotModel::load(c.robot_file));
        c.robot_embedded = false;
        merged.erase("robot");
      }
      c.physics.params = plugins.resolve_parameters(PluginKind::kPhysics, c.physics.plugin, merged,
                                                    "--setting", "/physics");
      row.push_back(std::make_unique<Evaluator>(c, plugins));
    }
    evaluators.push_back(std::move(row));
    return evaluators.size() - 1;
  };
  for (const std::string& given : options.results) {
    const std::vector<fs::path> experiments = is_experiment_results(given)
                                                  ? std::vector<fs::path>{given}
                                                  : experiment_results_in(given);
    for (const fs::path& folder : experiments) {
      const size_t e = add_folder(folder);
      for (const fs::path& run : run_folders(folder)) {
        const fs::path checkpoint = run / result_files::kCheckpointFile;
        if (!fs::exists(checkpoint)) continue;
        const neat::Population population = neat::Population::restore(
            result_files::read_checkpoint(checkpoint).population, checkpoint.string());
        const int generation = population.generation();
        const auto& genomes = population.genomes();
        for (size_t i = 0; i < genomes.size() && static_cast<int>(i) < options.per_run; ++i) {
          subjects.push_back(Subject{evaluators[e][0].get(), genomes[i], generation, 0.0,
                                     run.string() + "#" + std::to_string(i)});
        }
      }
    }
  }
  const size_t population_subjects = subjects.size();
  for (const std::string& given : options.champions) {
    // FILE=FITNESS[@GENERATION[@K]]: replayed at GENERATION's morphology (default: the file's)
    // under the experiment of the K-th results folder (1-based, default 1).
    const size_t eq = given.rfind('=');
    if (eq == std::string::npos) {
      throw InputError("", "--champion", "FILE=FITNESS[@GENERATION[@K]], got " + given);
    }
    const fs::path file = given.substr(0, eq);
    std::vector<std::string> parts;
    std::stringstream rest(given.substr(eq + 1));
    for (std::string part; std::getline(rest, part, '@');) parts.push_back(part);
    Champion champion = read_champion(file);
    size_t folder = 0;
    int generation = champion.generation;
    double target = 0.0;
    try {
      target = std::stod(parts.at(0));
      if (parts.size() > 1) generation = std::stoi(parts[1]);
      if (parts.size() > 2) folder = static_cast<size_t>(std::stoi(parts[2]) - 1);
    } catch (const std::exception&) {
      throw InputError("", "--champion", "FILE=FITNESS[@GENERATION[@K]], got " + given);
    }
    if (folder >= evaluators.size()) {
      throw InputError("", "--champion", "K must name one of the results folders, got " + given);
    }
    subjects.push_back(Subject{evaluators[folder][0].get(), std::move(champion.genome), generation,
                               target, file.string()});
  }
  if (subjects.empty()) throw InputError("", "RESULTS", "no checkpoints or champions found");

  // The evaluator of a subject under setting s: same folder row, column s.
  auto evaluator_for = [&](const Subject& subject, size_t s) -> const Evaluator& {
    for (const auto& row : evaluators) {
      if (row[0].get() == subject.evaluator) return *row[s];
    }
    throw std::logic_error("bench fidelity: subject without evaluator");
  };
  std::vector<std::vector<double>> fitness(settings.size(),
                                           std::vector<double>(subjects.size(), 0.0));
  std::vector<double> cpu_ms(settings.size(), 0.0);
  for (size_t s = 0; s < settings.size(); ++s) {
    const std::clock_t start = std::clock();
    tbb::parallel_for(size_t{0}, subjects.size(), [&](size_t i) {
      const Evaluator& evaluator = evaluator_for(subjects[i], s);
      const RobotInstance robot = evaluator.robot_at(subjects[i].generation);
      fitness[s][i] = evaluator.evaluate(subjects[i].genome, robot).fitness;
    });
    cpu_ms[s] = 1000.0 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC /
                static_cast<double>(subjects.size());
  }

  nlohmann::json report{{"population_genomes", population_subjects},
                        {"champions", subjects.size() - population_subjects},
                        {"threads", threads}};
  const std::vector<double> reference(fitness[0].begin(),
                                      fitness[0].begin() + static_cast<long>(population_subjects));
  for (size_t s = 0; s < settings.size(); ++s) {
    const std::vector<double> values(fitness[s].begin(),
                                     fitness[s].begin() + static_cast<long>(population_subjects));
    std::vector<double> difference;
    for (size_t i = 0; i < values.size(); ++i) difference.push_back(std::fabs(values[i] - reference[i]));
    nlohmann::json row{
        {"setting", labels[s]},
        {"params", settings[s]},
        {"cpu_ms_per_evaluation", cpu_ms[s]},
        {"spearman", values.size() > 1 ? pearson(ranks(values), ranks(reference)) : 1.0},
        {"median_abs_difference", neat::quantile(difference, 0.5)}};
    for (size_t i = population_subjects; i < subjects.size(); ++i) {
      row["champions"].push_back({{"file", subjects[i].label},
                                  {"fitness", fitness[s][i]},
                                  {"target", subjects[i].target},
                                  {"share", fitness[s][i] / subjects[i].target}});
    }
    report["settings"].push_back(row);
  }
  if (options.json) {
    std::cout << report.dump(2) << '\n';
    return 0;
  }
  std::printf("bench fidelity: %zu population genomes, %zu champions, %d threads (cpu ms = "
              "process CPU per evaluation)\n",
              population_subjects, subjects.size() - population_subjects, threads);
  std::printf("%9s %9s %11s", "cpu ms", "spearman", "median |d|");
  for (size_t i = population_subjects; i < subjects.size(); ++i) {
    std::printf(" %10s", ("champ " + std::to_string(i - population_subjects + 1)).c_str());
  }
  std::printf("  setting\n");
  for (const nlohmann::json& row : report["settings"]) {
    std::printf("%9.2f %9.4f %11.4f", row["cpu_ms_per_evaluation"].get<double>(),
                row["spearman"].get<double>(), row["median_abs_difference"].get<double>());
    if (row.contains("champions")) {
      for (const nlohmann::json& c : row["champions"]) {
        std::printf(" %9.1f%%", 100.0 * c["share"].get<double>());
      }
    }
    std::printf("  %s\n", row["setting"].get<std::string>().c_str());
  }
  for (size_t i = population_subjects; i < subjects.size(); ++i) {
    std::printf("champ %zu: %s (target %.4f)\n", i - population_subjects + 1,
                subjects[i].label.c_str(), subjects[i].target);
  }
  return 0;
}

}  // namespace

void add_bench_fidelity_command(CLI::App& bench, Action& action) {
  auto options = std::make_shared<BenchFidelityOptions>();
  CLI::App* command = bench.add_subcommand(
      "fidelity", "Cheaper physics settings against the experiment's own, on evolved genomes");
  command->add_option("results", options->results,
                      "Results folders (an experiment's or a suite's) whose checkpoints hold "
                      "evolved populations")
      ->required();
  command->add_option("--setting", options->settings,
                      "A JSON object of physics parameters to compare, applied over the "
                      "reference; \"physics_step\" sets the step size, \"plugin\" another backend "
                      "with its own parameters, \"robot\" another robot file (repeatable)");
  command->add_option("--reference", options->reference,
                      "JSON object of physics parameters for the reference (default: the "
                      "experiments' own)");
  command->add_option("--champion", options->champions,
                      "FILE=FITNESS[@GENERATION[@K]]: a champion or genome file and the fitness "
                      "it should reach, replayed at the generation's morphology (default: the "
                      "file's) under the K-th results folder's experiment (default 1); repeatable");
  command->add_option("--per-run", options->per_run, "Genomes taken from each run's checkpoint")
      ->capture_default_str();
  command->add_option("--threads", options->threads, kThreadsHelp);
  command->add_flag("--json", options->json, "Print one JSON object");
  command->callback(
      [options, &action] { action = [options] { return bench_fidelity(*options); }; });
}

}  // namespace morphodev::cli
