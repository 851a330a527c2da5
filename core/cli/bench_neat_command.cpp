/// @file
/// `morphodev bench neat TASK [--runs N] [--seed S | --seeds A-B] [--json]`: the NEAT benchmarks of
/// Stanley & Miikkulainen 2002 (xor, pole, pole-nv) and the core's own time per generation (epoch).
/// Runs are independent and run in parallel; each is deterministic for its seed, so the figures
/// (timings aside) do not depend on the number of threads.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "morphodev/errors.hpp"
#include "morphodev/experiment/worker_threads.hpp"
#include "morphodev/neat/benchmarks.hpp"
#include "morphodev/neat/quantile.hpp"

namespace morphodev::cli {
namespace {

namespace nb = morphodev::neat::bench;

struct BenchNeatOptions {
  std::string task;
  int runs = 0;  // 0: the task's default
  std::uint64_t seed = 1;
  std::string seeds;        // "A-B": --runs runs of each seed A..B, pooled; empty: --seed alone
  int max_generations = 0;  // 0: the task's default
  int threads = 0;          // 0: all cores
  bool json = false;
  std::string profile = "neat2002";
  std::string ablate;         // empty: none
  std::string neat_json;      // parameters set over the profile
  std::string champion_test;  // empty: the profile's (tuned: best, neat2002: species)
  std::string pole_setup;     // empty: the profile's (tuned: gruau, neat2002: neat-code)
};

/// Paper figures (Stanley & Miikkulainen 2002; docs/study.md#neat-benchmarks).
struct Paper {
  double evaluations;
  const char* failures;
  const char* hidden;
};

struct Summary {
  int runs = 0;
  int solved = 0;
  double mean = 0, sd = 0, median = 0, worst = 0;
  double generations = 0;
  double hidden = 0, links = 0;
  double generalisation = 0;  // mean score of the solutions (pole-nv)
};

/// The base seeds of --seed S (S) or --seeds A-B (A..B). @throws InputError on a bad range.
std::vector<std::uint64_t> base_seeds(const BenchNeatOptions& o) {
  if (o.seeds.empty()) return {o.seed};
  const auto dash = o.seeds.find('-');
  std::uint64_t first = 0, last = 0;
  auto number = [](const std::string& text, std::uint64_t& value) {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
        text.size() > 9) {
      return false;
    }
    value = std::stoull(text);
    return true;
  };
  if (dash == std::string::npos || !number(o.seeds.substr(0, dash), first) ||
      !number(o.seeds.substr(dash + 1), last) || last < first || last - first >= 1000) {
    throw InputError("--seeds", "",
                     "expected A-B, two seeds A <= B with at most 1000 seeds, e.g. 1-20; got \"" +
                         o.seeds + "\"");
  }
  std::vector<std::uint64_t> out;
  for (std::uint64_t s = first; s <= last; ++s) out.push_back(s);
  return out;
}

Summary summarise(const std::vector<nb::RunResult>& results, std::size_t begin = 0,
                  std::size_t end = static_cast<std::size_t>(-1)) {
  end = std::min(end, results.size());
  Summary s;
  s.runs = static_cast<int>(end - begin);
  std::vector<double> evals;
  for (std::size_t i = begin; i < end; ++i) {
    const nb::RunResult& r = results[i];
    if (!r.solved) continue;
    ++s.solved;
    evals.push_back(static_cast<double>(r.evaluations));
    s.generations += r.generations;
    s.hidden += r.hidden;
    s.links += r.links;
    s.generalisation += r.generalisation;
  }
  if (s.solved == 0) return s;
  const double n = s.solved;
  for (double e : evals) s.mean += e / n;
  for (double e : evals) s.sd += (e - s.mean) * (e - s.mean);
  s.sd = s.solved > 1 ? std::sqrt(s.sd / (n - 1)) : 0.0;
  std::sort(evals.begin(), evals.end());
  s.median = neat::quantile_of_sorted(evals, 0.5);
  s.worst = evals.back();
  s.generations /= n;
  s.hidden /= n;
  s.links /= n;
  s.generalisation /= n;
  return s;
}

std::string fixed(double x, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, x);
  return buffer;
}

void row(const std::string& name, const std::string& ours, const std::string& paper) {
  std::printf("  %-32s %16s %16s\n", name.c_str(), ours.c_str(), paper.c_str());
}

int run_task(const BenchNeatOptions& o) {
  const bool is_xor = o.task == "xor";
  const bool velocities = o.task == "pole";
  const int runs = o.runs > 0 ? o.runs : (o.task == "pole-nv" ? 10 : 100);
  const int max_generations = o.max_generations > 0 ? o.max_generations
                                                    : (is_xor       ? 100
                                                       : velocities ? 200
                                                                    : 150);
  const bool large = o.task == "pole-nv";
  neat::NeatParameters p = o.profile == "tuned"           ? (is_xor       ? nb::xor_parameters()
                                                             : velocities ? nb::pole_parameters()
                                                                          : nb::pole_nv_parameters())
                           : o.profile == "neat2002-code" ? nb::neat_2002_code_parameters(large)
                                                          : nb::neat_2002_parameters(large);
  if (!o.ablate.empty()) p = nb::ablate(p, o.ablate);
  if (!o.neat_json.empty()) {
    nlohmann::json set;
    try {
      set = nlohmann::json::parse(o.neat_json);
    } catch (const nlohmann::json::parse_error&) {
      throw InputError("--neat", "", "expected a JSON object of NEAT parameters");
    }
    nlohmann::json merged = p.to_json();
    if (set.is_object()) merged.update(set);
    p = neat::NeatParameters::from_json(set.is_object() ? merged : set, "--neat", "");
  }
  Paper paper = is_xor       ? Paper{4755, "0", "2.35"}
                : velocities ? Paper{3600, "0", "-"}
                             : Paper{33184, "-", "-"};
  if (velocities && !o.ablate.empty()) {  // the paper's ablations, all on this task
    paper = o.ablate == "mating"       ? Paper{5557, "-", "-"}
            : o.ablate == "speciation" ? Paper{25600, "25 %", "-"}
            : o.ablate == "growth"     ? Paper{30239, "80 %", "-"}
                                       : Paper{23033, "-", "-"};
  } else if (!o.ablate.empty()) {
    paper = Paper{0, "-", "-"};
  }
  const std::string champion_test =
      !o.champion_test.empty() ? o.champion_test : (o.profile == "tuned" ? "best" : "species");
  const nb::ChampionTest champion =
      champion_test == "best" ? nb::ChampionTest::best : nb::ChampionTest::species;
  const std::string pole_setup =
      !o.pole_setup.empty() ? o.pole_setup : (o.profile == "tuned" ? "gruau" : "neat-code");
  const nb::PoleSetup setup = pole_setup == "gruau" ? nb::gruau_setup() : nb::neat_code_setup();
  const std::vector<std::uint64_t> seeds = base_seeds(o);
  const bool pooled = !o.seeds.empty();
  const int total = runs * static_cast<int>(seeds.size());
  std::vector<nb::RunResult> results(static_cast<std::size_t>(total));
  tbb::parallel_for(0, total, [&](int i) {
    const std::uint64_t seed = nb::run_seed(seeds[static_cast<std::size_t>(i / runs)], i % runs);
    results[static_cast<std::size_t>(i)] =
        is_xor ? nb::run_xor(p, seed, max_generations)
               : nb::run_pole(p, seed, max_generations, velocities, champion, setup);
  });
  const Summary s = summarise(results);
  const double se = s.solved > 0 ? s.sd / std::sqrt(static_cast<double>(s.solved)) : 0.0;
  std::vector<Summary> per_seed;
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    const std::size_t n = static_cast<std::size_t>(runs);
    per_seed.push_back(summarise(results, k * n, (k + 1) * n));
  }
  if (o.json) {
    nlohmann::json per_run = nlohmann::json::array();
    for (const auto& r : results) {
      nlohmann::json run = {{"seed", r.seed},
                            {"solved", r.solved},
                            {"evaluations", r.evaluations},
                            {"generations", r.generations},
                            {"hidden", r.hidden},
                            {"links", r.links}};
      if (o.task == "pole-nv") {
        run["generalisation"] = r.generalisation;
        run["long_runs_passed"] = r.long_runs_passed;
      }
      per_run.push_back(run);
    }
    nlohmann::json out = {{"task", o.task},
                          {"runs", total},
                          {"seed", seeds.front()},
                          {"max_generations", max_generations},
                          {"solved", s.solved},
                          {"failures", total - s.solved},
                          {"evaluations_mean", s.mean},
                          {"evaluations_sd", s.sd},
                          {"evaluations_median", s.median},
                          {"evaluations_worst", s.worst},
                          {"generations_mean", s.generations},
                          {"hidden_mean", s.hidden},
                          {"links_mean", s.links},
                          {"generalisation_mean", s.generalisation},
                          {"paper_evaluations_mean", paper.evaluations},
                          {"profile", o.profile},
                          {"ablate", o.ablate},
                          {"champion_test", o.task == "pole-nv" ? champion_test : ""},
                          {"pole_setup", is_xor ? "" : pole_setup},
                          {"parameters", p.to_json()},
                          {"per_run", per_run}};
    if (pooled) {
      nlohmann::json by_seed = nlohmann::json::array();
      for (std::size_t k = 0; k < seeds.size(); ++k) {
        by_seed.push_back({{"seed", seeds[k]},
                           {"runs", per_seed[k].runs},
                           {"solved", per_seed[k].solved},
                           {"evaluations_mean", per_seed[k].mean},
                           {"evaluations_median", per_seed[k].median}});
        for (int r = 0; r < runs; ++r) {
          out["per_run"][k * static_cast<std::size_t>(runs) + r]["base_seed"] = seeds[k];
        }
      }
      out["seeds"] = seeds;
      out["runs_per_seed"] = runs;
      out["evaluations_se"] = se;
      out["per_seed"] = by_seed;
    }
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  const std::string seed_text = pooled
                                    ? std::to_string(runs) + " of each seed " + o.seeds + " pooled"
                                    : "seed " + std::to_string(o.seed);
  std::printf(
      "NEAT benchmark %s: %d runs, %s, profile %s%s%s, population %d, at most %d "
      "generations%s%s%s%s\n",
      o.task.c_str(), total, seed_text.c_str(), o.profile.c_str(),
      o.ablate.empty() ? "" : ", without ", o.ablate.c_str(), p.population_size, max_generations,
      o.task == "pole-nv" ? ", champion test " : "",
      o.task == "pole-nv" ? champion_test.c_str() : "", is_xor ? "" : ", pole setup ",
      is_xor ? "" : pole_setup.c_str());
  row("", "morphodev", "Stanley 2002");
  row("solved runs", std::to_string(s.solved) + "/" + std::to_string(total),
      is_xor ? "100/100" : "-");
  row("failures", std::to_string(total - s.solved), paper.failures);
  row("evaluations to solve, mean", fixed(s.mean, 0),
      paper.evaluations > 0 ? fixed(paper.evaluations, 0) : "-");
  row("evaluations to solve, SD", fixed(s.sd, 0), "-");
  if (pooled) row("evaluations to solve, SE of mean", fixed(se, 0), "-");
  row("evaluations to solve, median", fixed(s.median, 0), "-");
  row("evaluations to solve, worst", fixed(s.worst, 0), "-");
  row("generations, mean", fixed(s.generations, 2), "-");
  row("hidden neurons of solutions", fixed(s.hidden, 2), paper.hidden);
  row("enabled links of solutions", fixed(s.links, 2), "-");
  if (o.task == "pole-nv") {
    row("generalisation of solutions", fixed(s.generalisation, 1) + "/625", "286/625");
  }
  std::printf("  (means over solved runs; evaluations counted in evaluation order%s)\n",
              o.task == "pole-nv" ? ", whole generations" : "");
  if (pooled) {
    std::printf("  per seed: %-8s %10s %12s %12s\n", "seed", "solved", "mean", "median");
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      std::printf("            %-8llu %10s %12s %12s\n", static_cast<unsigned long long>(seeds[k]),
                  (std::to_string(per_seed[k].solved) + "/" + std::to_string(runs)).c_str(),
                  fixed(per_seed[k].mean, 0).c_str(), fixed(per_seed[k].median, 0).c_str());
    }
  }
  return 0;
}

int run_epoch_timing(const BenchNeatOptions& o) {
  const int generations = o.max_generations > 0 ? o.max_generations : 100;
  nlohmann::json rows = nlohmann::json::array();
  if (!o.json) {
    std::printf(
        "NEAT core time per generation (epoch: sharing, selection, reproduction, "
        "speciation), study parameters, XOR fitness, %d generations, seed %llu\n",
        generations, static_cast<unsigned long long>(o.seed));
    std::printf("  %-12s %18s %22s\n", "population", "ms per epoch", "largest genome (neurons)");
  }
  for (int size : {50, 150}) {
    neat::NeatParameters p;
    p.population_size = size;
    const nb::EpochTiming t = nb::time_epochs(p, o.seed, generations);
    rows.push_back({{"population_size", size},
                    {"generations", generations},
                    {"ms_per_epoch", t.mean_seconds * 1e3},
                    {"final_max_neurons", t.final_max_neurons}});
    if (!o.json) {
      std::printf("  %-12d %18.3f %22d\n", size, t.mean_seconds * 1e3, t.final_max_neurons);
    }
  }
  if (o.json) std::cout << nlohmann::json{{"task", "epoch"}, {"timings", rows}}.dump(2) << '\n';
  return 0;
}

}  // namespace

void add_bench_neat_command(CLI::App& bench, Action& action) {
  auto options = std::make_shared<BenchNeatOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "neat",
      "NEAT benchmarks against Stanley & Miikkulainen 2002 (xor, pole, pole-nv) and the "
      "core's time per generation (epoch)");
  cmd->add_option("task", options->task, "xor, pole (with velocities), pole-nv, or epoch")
      ->required()
      ->check(CLI::IsMember({"xor", "pole", "pole-nv", "epoch"}));
  cmd->add_option("--runs", options->runs, "independent runs (default 100; pole-nv 10)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", options->seed,
                  "seed of the runs; run k uses derive_seed(seed, k) (morphodev/neat/seeds.hpp)");
  cmd->add_option("--seeds", options->seeds,
                  "A-B: --runs runs of each seed A..B (each as with --seed), pooled; prints the "
                  "standard error of the pooled mean and each seed's figures")
      ->excludes("--seed");
  cmd->add_option("--max-generations", options->max_generations,
                  "generation limit per run (default xor 100, pole 200, pole-nv 150; epoch: "
                  "generations timed, default 100)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--threads", options->threads, kThreadsHelp)->check(CLI::NonNegativeNumber);
  cmd->add_flag("--json", options->json, "print the figures as one JSON object");
  cmd->add_option("--profile", options->profile,
                  "neat2002 (default: the 2002 paper's settings, one profile for every task), "
                  "neat2002-code (the same values run by the mechanisms of the paper's released "
                  "code) or tuned (the earlier per-task sets of docs/neat-benchmarks.md)")
      ->check(CLI::IsMember({"neat2002", "neat2002-code", "tuned"}));
  cmd->add_option("--ablate", options->ablate,
                  "leave out one component, as the paper's ablations: mating, speciation (one "
                  "species, from random initial topologies), growth (fixed topology) or "
                  "initial-topology (random initial topologies)")
      ->check(CLI::IsMember({"mating", "speciation", "growth", "initial-topology"}));
  cmd->add_option("--champion-test", options->champion_test,
                  "pole-nv: the genome tested each generation: best (the generation's best; "
                  "default of the tuned profile) or species (Stanley's NEAT code: the champion "
                  "of the best species not tested since it improved; default of the neat2002 profiles)")
      ->check(CLI::IsMember({"best", "species"}));
  cmd->add_option("--pole-setup", options->pole_setup,
                  "pole, pole-nv: gruau (long pole at 4.5 degrees, bias input 1; default of the "
                  "tuned profile) or neat-code (Stanley's NEAT code: 0.07 rad, bias input 0.5; "
                  "default of the neat2002 profiles)")
      ->check(CLI::IsMember({"gruau", "neat-code"}));
  cmd->add_option("--neat", options->neat_json,
                  "JSON object of NEAT parameters set over the profile, e.g. "
                  "'{\"mutation_scheme\": \"roulette\"}'");
  cmd->callback([options, &action] {
    action = [options]() {
      const WorkerThreads workers(options->threads);
      return options->task == "epoch" ? run_epoch_timing(*options) : run_task(*options);
    };
  });
}

}  // namespace morphodev::cli
