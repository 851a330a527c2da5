#pragma once

/// @file
/// The NEAT benchmarks of Stanley & Miikkulainen 2002: XOR and double pole balancing with and
/// without velocities, plus the NEAT core's own time per generation. Used by
/// `morphodev bench neat TASK`; each run is deterministic for its seed.

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "morphodev/neat/genome.hpp"
#include "morphodev/neat/parameters.hpp"

namespace morphodev::neat {
class Population;
}

namespace morphodev::neat::bench {

/// Outcome of one benchmark run.
struct RunResult {
  /// The run's seed.
  std::uint64_t seed = 0;
  /// A solution was found within the generation limit.
  bool solved = false;
  /// Evaluations until the first solution (counted in evaluation order), or all spent.
  long long evaluations = 0;
  /// Generations evaluated (the solving one included).
  int generations = 0;
  /// Hidden neurons of the solution (of the last best when unsolved).
  int hidden = 0;
  /// Enabled links of the solution.
  int links = 0;
  /// The solution (or the last generation's best), for inspection.
  Genome solution;
  /// Double pole without velocities: starts (of 625) the solution balances for 1,000 steps;
  /// when unsolved, the best score of a tested genome (-1: none balanced 100,000 steps).
  int generalisation = -1;
  /// Double pole without velocities: tested genomes that balanced 100,000 steps.
  int long_runs_passed = 0;
};

/// Which genome double pole without velocities tests each generation (100,000 steps from the
/// standard start, then generalisation).
enum class ChampionTest {
  /// The generation's best genome.
  best,
  /// Stanley's released NEAT code: the champion of the best species (by its best fitness)
  /// whose best fitness rose since its champion was last tested; when there is none, the
  /// best species' champion.
  species,
};

/// The 2002 paper's XOR setting in this core's terms: population 150, steepened sigmoid
/// (slope 4.9), c1 = c2 = 1, c3 = 0.4, threshold 3, stagnation 15, add-node 0.03, weights 0.8;
/// tuned: add-link 0.3, weight steps +-4, every offspring mutated, survival 0.4.
NeatParameters xor_parameters();
/// Double pole balancing with velocities (Markovian): the paper's setting as above, population
/// 150, add-link 0.05, untuned.
NeatParameters pole_parameters();
/// Double pole balancing without velocities (damped fitness): population 1,000, c3 = 3,
/// threshold 4, add-link 0.3, recurrent links allowed.
NeatParameters pole_nv_parameters();

/// NEAT 2002 as the paper states its settings (docs/neat-benchmarks.md lists them and what comes
/// from its code instead): population 150, or 1,000 with c3 = 3, threshold 4 and add-link 0.3
/// for the larger population (double pole without velocities). One profile for every task.
NeatParameters neat_2002_parameters(bool large_population);
/// The same values run by the mechanisms of the paper's released NEAT code where they differ
/// from its text (docs/neat-benchmarks.md, "The released code's mechanisms").
NeatParameters neat_2002_code_parameters(bool large_population);
/// The paper's ablations: "mating" (no crossover), "speciation" (one species), "growth" (a
/// fixed topology: 10 hidden neurons fully connected, no structural mutation),
/// "initial-topology" (random initial topologies, up to 10 hidden neurons).
/// @throws std::invalid_argument on another name.
NeatParameters ablate(NeatParameters parameters, const std::string& component);

/// XOR fitness of a genome: (4 - sum |output - target|)^2 over the four patterns, network
/// flushed and settled for each; `solved` is set when every output is on the right side of 0.5.
double xor_fitness(const Genome& genome, bool& solved);
/// One XOR run: evolve until a genome solves XOR or max_generations pass.
RunResult run_xor(const NeatParameters& parameters, std::uint64_t seed, int max_generations);

/// Cart with two poles (Wieland 1991; the constants and equations of the NEAT paper's
/// implementation): cart 1 kg, poles 0.1 kg / 1 m and 0.01 kg / 0.1 m, pole hinge friction
/// 2e-6, force +-10 N, fourth-order Runge-Kutta with 0.01 s, two integration steps per action.
class DoublePole {
 public:
  /// State: x, x', theta1, theta1', theta2, theta2' (m, m/s, rad, rad/s).
  using State = std::array<double, 6>;
  /// The standard start: long pole at 4.5 degrees (0.07854 rad), everything else 0.
  static State standard_start();
  /// The long pole at `angle` (rad), everything else 0.
  static State start_at(double angle);
  /// A cart in `state`.
  explicit DoublePole(const State& state = standard_start());
  /// Applies force (action - 0.5) * 20 N for 0.02 s; action is clamped to [0, 1].
  void step(double action);
  /// The cart left the track (|x| > 2.4 m) or a pole passed 36 degrees.
  bool failed() const;
  /// Current state.
  const State& state() const { return state_; }

 private:
  State derivatives(double force, const State& s) const;
  State state_;
};

/// The double pole conventions in which published setups differ (the rest is shared).
struct PoleSetup {
  /// Value of the bias input.
  double bias_input = 1.0;
  /// Start angle of the long pole (rad); the rest of the state starts at 0.
  double start_angle = 4.5 * 3.14159265358979323846 / 180.0;
};
/// Gruau et al. 1996 and Gomez & Miikkulainen: long pole at 4.5 degrees; bias input 1.
PoleSetup gruau_setup();
/// Stanley's released NEAT code (experiments.cpp): long pole at 0.07 rad (4.01 degrees), bias
/// input 0.5.
PoleSetup neat_code_setup();

/// One double pole run. With velocities: fitness = steps balanced (max 100,000), solved at
/// 100,000. Without: Gruau's damped fitness over 1,000 steps; each generation one genome
/// (chosen by `champion`) is tested for 100,000 steps and then for generalisation (balances
/// 1,000 steps from at least 200 of 625 start states); evaluations count whole generations.
/// `setup` gives the start angle (also of the 100,000-step test) and the bias input.
RunResult run_pole(const NeatParameters& parameters, std::uint64_t seed, int max_generations,
                   bool velocities, ChampionTest champion = ChampionTest::best,
                   const PoleSetup& setup = gruau_setup());
/// The genome (index) that double pole without velocities tests this generation, by `rule`.
/// `checked` maps species ids to "its champion was tested since its best fitness last rose";
/// the caller keeps it from one generation to the next.
std::size_t genome_to_test(const Population& population, ChampionTest rule,
                           std::map<int, bool>& checked);
/// Starts (of the 625 of the NEAT paper) from which `genome` balances both poles without
/// velocities for 1,000 steps, with bias input `bias_input`.
int generalisation_score(const Genome& genome, bool neuron_bias, double bias_input = 1.0);

/// Time of Population::epoch() alone (selection, reproduction, speciation).
struct EpochTiming {
  /// Population size measured.
  int population_size = 0;
  /// Generations timed.
  int generations = 0;
  /// Mean seconds per epoch().
  double mean_seconds = 0.0;
  /// Neurons of the last generation's largest genome (growth makes later epochs slower).
  int final_max_neurons = 0;
};
/// Times `generations` epochs of a population with `parameters` (fitness: XOR, outside the
/// timing) from `seed`.
EpochTiming time_epochs(const NeatParameters& parameters, std::uint64_t seed, int generations);

/// The seed of run `run` of a benchmark started with `seed`: derive_seed(seed, run).
std::uint64_t run_seed(std::uint64_t seed, int run);

}  // namespace morphodev::neat::bench
