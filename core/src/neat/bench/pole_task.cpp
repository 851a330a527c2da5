#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <vector>

#include "morphodev/neat/benchmarks.hpp"
#include "morphodev/neat/network.hpp"
#include "morphodev/neat/population.hpp"
#include "unsolved.hpp"

namespace morphodev::neat::bench {
namespace {

constexpr int kBalanceSteps = 100000;
constexpr int kDampedSteps = 1000;

/// Network inputs for the cart's state (the scaling of the NEAT paper's implementation).
void inputs_of(const DoublePole::State& s, bool velocities, double bias, double* in) {
  if (velocities) {
    in[0] = s[0] / 4.8;
    in[1] = s[1] / 2.0;
    in[2] = s[2] / 0.52;
    in[3] = s[3] / 2.0;
    in[4] = s[4] / 0.52;
    in[5] = s[5] / 2.0;
    in[6] = bias;
  } else {
    in[0] = s[0] / 4.8;
    in[1] = s[2] / 0.52;
    in[2] = s[4] / 0.52;
    in[3] = bias;
  }
}

/// Steps balanced from `start`, at most `limit`. With velocities the network is settled each
/// step (it is read as a feed-forward controller); without, it is activated once per step so
/// that recurrent links carry the memory the task needs.
int balance(Network& net, const DoublePole::State& start, bool velocities, double bias, int limit,
            double* damping_sum = nullptr) {
  DoublePole cart(start);
  net.flush();
  double in[7];
  std::deque<double> recent;
  double recent_sum = 0.0;
  int t = 0;
  while (t < limit) {
    inputs_of(cart.state(), velocities, bias, in);
    net.set_inputs(in, velocities ? 7 : 4);
    if (velocities) {
      net.settle(20);
    } else {
      net.activate();
    }
    cart.step(net.outputs()[0]);
    if (cart.failed()) break;
    ++t;
    if (damping_sum) {
      const auto& s = cart.state();
      const double wiggle = std::fabs(s[0]) + std::fabs(s[1]) + std::fabs(s[2]) + std::fabs(s[3]);
      recent.push_back(wiggle);
      recent_sum += wiggle;
      if (recent.size() > 100) {
        recent_sum -= recent.front();
        recent.pop_front();
      }
    }
  }
  if (damping_sum) *damping_sum = recent_sum;
  return t;
}

/// Gruau's damped fitness: 0.1 t/1000 + 0.9 * (t < 100 ? 0 : 0.75 / sum of the last 100
/// steps' |x| + |x'| + |theta1| + |theta1'|).
double damped_fitness(Network& net, const PoleSetup& setup) {
  double wiggle = 0.0;
  const int t = balance(net, DoublePole::start_at(setup.start_angle), false, setup.bias_input,
                        kDampedSteps, &wiggle);
  const double f1 = static_cast<double>(t) / kDampedSteps;
  const double f2 = t < 100 || wiggle <= 0.0 ? 0.0 : 0.75 / wiggle;
  return 0.1 * f1 + 0.9 * f2;
}

/// Starts (of 625: x, x', theta1, theta1' each at 0.05, 0.25, 0.5, 0.75, 0.95 of its range)
/// from which the network balances 1,000 steps.
int generalisation_of(Network& net, double bias) {
  static constexpr double kLevels[5] = {0.05, 0.25, 0.5, 0.75, 0.95};
  const double deg = 3.14159265358979323846 / 180.0;
  int good = 0;
  for (double a : kLevels) {
    for (double b : kLevels) {
      for (double c : kLevels) {
        for (double d : kLevels) {
          const DoublePole::State s = {a * 4.32 - 2.16,
                                       b * 2.70 - 1.35,
                                       (c * 7.2 - 3.6) * deg,
                                       (d * 17.2 - 8.6) * deg,
                                       0.0,
                                       0.0};
          if (balance(net, s, false, bias, kDampedSteps) == kDampedSteps) ++good;
        }
      }
    }
  }
  return good;
}

}  // namespace

std::size_t genome_to_test(const Population& pop, ChampionTest rule, std::map<int, bool>& checked) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < pop.genomes().size(); ++i) {
    if (pop.fitness(i) > pop.fitness(best)) best = i;
  }
  if (rule == ChampionTest::best) return best;
  struct Entry {
    int id;
    std::size_t champion;
    double fitness;
  };
  std::vector<Entry> order;
  for (const Species& s : pop.species()) {
    std::size_t champion = s.members.front();
    for (std::size_t m : s.members) {
      if (pop.fitness(m) > pop.fitness(champion)) champion = m;
    }
    const double f = pop.fitness(champion);
    if (f > s.best_fitness) checked[s.id] = false;  // new species too (best -infinity)
    order.push_back({s.id, champion, f});
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const Entry& a, const Entry& b) { return a.fitness > b.fitness; });
  const Entry* pick = &order.front();
  for (const Entry& e : order) {
    if (!checked[e.id]) {
      pick = &e;
      break;
    }
  }
  checked[pick->id] = true;
  return pick->champion;
}

int generalisation_score(const Genome& genome, bool neuron_bias, double bias_input) {
  Network net(genome, neuron_bias);
  return generalisation_of(net, bias_input);
}

RunResult run_pole(const NeatParameters& parameters, std::uint64_t seed, int max_generations,
                   bool velocities, ChampionTest champion_test, const PoleSetup& setup) {
  const DoublePole::State start = DoublePole::start_at(setup.start_angle);
  Population pop(parameters, velocities ? 7 : 4, 1, seed);
  RunResult result;
  result.seed = seed;
  auto finish = [&](const Genome& g, long long evaluations, int generations) {
    result.solved = true;
    result.evaluations = evaluations;
    result.generations = generations;
    result.solution = g;
    result.hidden = g.num_hidden();
    result.links = g.num_links();
  };
  std::map<int, bool> checked;
  for (int gen = 0; gen < max_generations; ++gen) {
    const auto& genomes = pop.genomes();
    for (std::size_t i = 0; i < genomes.size(); ++i) {
      Network net(genomes[i], parameters.neuron_bias_in_activation);
      double fitness = 0.0;
      if (velocities) {
        const int t = balance(net, start, true, setup.bias_input, kBalanceSteps);
        fitness = t;
        if (t == kBalanceSteps) {
          finish(genomes[i], pop.evaluations() + static_cast<long long>(i) + 1, gen + 1);
          return result;
        }
      } else {
        fitness = damped_fitness(net, setup);
      }
      pop.set_fitness(i, fitness);
    }
    if (!velocities) {
      const std::size_t champion = genome_to_test(pop, champion_test, checked);
      Network net(genomes[champion], parameters.neuron_bias_in_activation);
      if (balance(net, start, false, setup.bias_input, kBalanceSteps) == kBalanceSteps) {
        ++result.long_runs_passed;
        const int score = generalisation_of(net, setup.bias_input);
        result.generalisation = std::max(result.generalisation, score);
        if (score >= 200) {
          result.generalisation = score;
          finish(genomes[champion], pop.evaluations() + static_cast<long long>(genomes.size()),
                 gen + 1);
          return result;
        }
      }
    }
    pop.epoch();
  }
  return unsolved(result, pop, max_generations);
}

}  // namespace morphodev::neat::bench
