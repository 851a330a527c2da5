#include "morphodev/neat/population.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "morphodev/neat/quantile.hpp"

namespace morphodev::neat {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// ceil(fraction * n), guarded against products like 0.3 * 10 = 3.0000000000000004.
std::size_t fraction_of(double fraction, std::size_t n) {
  return static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(n) - 1e-9));
}

}  // namespace

Population::Population(const NeatParameters& parameters, int num_inputs, int num_outputs,
                       std::uint64_t seed)
    : parameters_(parameters), rng_(seed) {
  parameters.validate();
  if (num_inputs < 1 || num_outputs < 1) {
    throw std::invalid_argument("Population: need at least 1 input (the bias) and 1 output");
  }
  num_inputs_ = num_inputs;
  num_outputs_ = num_outputs;
  compat_threshold_ = parameters.compat_threshold;
  innovations_ = InnovationDatabase(num_inputs + num_outputs);
  const auto size = static_cast<std::size_t>(parameters.population_size);
  genomes_.reserve(size);
  for (std::size_t i = 0; i < size; ++i) {
    Genome g = Genome::minimal(num_inputs, num_outputs, parameters_, innovations_, rng_);
    const int hidden = parameters.initial_hidden_neurons;
    if (parameters.initial_topology == InitialTopology::hidden_layer) {
      g.add_hidden_layer(hidden, parameters_, innovations_, rng_);
    } else if (parameters.initial_topology == InitialTopology::random && hidden > 0) {
      const int n = 1 + static_cast<int>(rng_.below(static_cast<std::size_t>(hidden)));
      for (int k = 0; k < n; ++k) g.mutate_add_neuron(parameters_, innovations_, rng_);
      for (int k = 0; k < n; ++k) g.mutate_add_link(parameters_, innovations_, rng_);
    }
    genomes_.push_back(std::move(g));
  }
  fitness_.assign(size, kNaN);
  speciate();
}

void Population::set_fitness(std::size_t index, double fitness) {
  if (index >= fitness_.size()) {
    throw std::out_of_range("Population::set_fitness: index " + std::to_string(index) +
                            " out of range");
  }
  if (!std::isfinite(fitness)) {
    throw std::invalid_argument("Population::set_fitness: fitness must be finite");
  }
  fitness_[index] = fitness;
}

const Genome& Population::best_ever() const {
  if (best_ever_generation_ < 0) throw std::logic_error("Population: no generation evaluated yet");
  return best_ever_;
}

void Population::speciate() {
  for (std::size_t i = 0; i < genomes_.size(); ++i) {
    bool placed = false;
    for (Species& s : species_) {
      if (genomes_[i].distance(s.representative, parameters_) < compat_threshold_) {
        s.members.push_back(i);
        placed = true;
        break;
      }
    }
    if (!placed) {
      Species s;
      s.id = next_species_id_++;
      s.best_fitness = -std::numeric_limits<double>::infinity();
      s.representative = genomes_[i];
      s.members.push_back(i);
      species_.push_back(std::move(s));
    }
  }
  species_.erase(std::remove_if(species_.begin(), species_.end(),
                                [](const Species& s) { return s.members.empty(); }),
                 species_.end());
}

std::vector<int> carried_offspring_counts(const std::vector<std::vector<double>>& expected,
                                          int size) {
  // Stanley's NEAT code: Species::count_offspring and the correction in Population::epoch.
  std::vector<int> counts(expected.size(), 0);
  double carry = 0.0;
  int assigned = 0;
  std::size_t best = expected.size();
  for (std::size_t s = 0; s < expected.size(); ++s) {
    for (double e : expected[s]) {
      const double whole = std::floor(e);
      counts[s] += static_cast<int>(whole);
      carry += e - whole;
      if (carry > 1.0) {
        const double extra = std::floor(carry);
        counts[s] += static_cast<int>(extra);
        carry -= extra;
      }
    }
    assigned += counts[s];
  }
  for (std::size_t s = 0; s < expected.size(); ++s) {
    if (!expected[s].empty() && (best == expected.size() || counts[s] >= counts[best])) best = s;
  }
  if (best == expected.size()) return counts;
  if (assigned < size) {
    ++counts[best];
    if (++assigned < size) {  // the code's "population died" case: all to the best
      std::fill(counts.begin(), counts.end(), 0);
      counts[best] = size;
      assigned = size;
    }
  }
  for (std::size_t s = 0; assigned > size; s = (s + 1) % counts.size()) {  // rounding excess
    if (counts[s] > 0) {
      --counts[s];
      --assigned;
    }
  }
  return counts;
}

std::vector<int> Population::offspring_counts(const std::vector<bool>& eligible,
                                             const std::vector<bool>& stagnant) const {
  // Explicit fitness sharing: each individual counts fitness / species size (with the age
  // modifiers). Sharing needs positive values: MultiNEAT counts a fitness <= 0 as 1e-4; the
  // "shift" mode shifts everything by a negative minimum instead.
  const bool floor = parameters_.nonpositive_fitness == NonpositiveFitness::floor;
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < species_.size(); ++s) {
    if (!eligible[s]) continue;
    for (std::size_t m : species_[s].members) lowest = std::min(lowest, fitness_[m]);
  }
  const double shift = !floor && lowest < 0.0 ? -lowest : 0.0;
  auto value = [&](double f) { return floor ? (f <= 0.0 ? 1e-4 : f) : f + shift; };
  std::vector<double> share(species_.size(), 0.0);
  std::vector<double> modifier(species_.size(), 1.0);
  double total = 0.0;
  for (std::size_t s = 0; s < species_.size(); ++s) {
    if (!eligible[s]) continue;
    const Species& sp = species_[s];
    if (sp.age < parameters_.young_age_threshold) {
      modifier[s] *= parameters_.young_age_fitness_boost;
    }
    if (sp.age > parameters_.old_age_threshold) modifier[s] *= parameters_.old_age_penalty;
    if (stagnant[s]) modifier[s] *= parameters_.stagnation_penalty;
    double sum = 0.0;
    for (std::size_t m : sp.members) sum += value(fitness_[m]) * modifier[s];
    share[s] = sum / static_cast<double>(sp.members.size());
    total += share[s];
  }
  const bool sharing = total > 0.0;
  if (!sharing) {  // all shared fitness zero: offspring in proportion to species size
    total = 0.0;
    for (std::size_t s = 0; s < species_.size(); ++s) {
      share[s] = eligible[s] ? static_cast<double>(species_[s].members.size()) : 0.0;
      total += share[s];
    }
  }
  const int size = parameters_.population_size;
  if (parameters_.offspring_fraction_carry && sharing) {
    std::vector<std::vector<double>> expected(species_.size());
    for (std::size_t s = 0; s < species_.size(); ++s) {
      if (!eligible[s]) continue;
      const std::vector<std::size_t>& members = species_[s].members;  // best first (epoch)
      const double per_member = modifier[s] / static_cast<double>(members.size());
      for (std::size_t m : members) {
        expected[s].push_back(size * value(fitness_[m]) * per_member / total);
      }
    }
    return carried_offspring_counts(expected, size);
  }
  // Largest-remainder rounding, so the counts add up to the population size exactly.
  std::vector<int> counts(species_.size(), 0);
  std::vector<double> remainder(species_.size(), -1.0);
  int assigned = 0;
  for (std::size_t s = 0; s < species_.size(); ++s) {
    if (!eligible[s]) continue;
    const double quota = size * share[s] / total;
    counts[s] = static_cast<int>(std::floor(quota));
    remainder[s] = quota - counts[s];
    assigned += counts[s];
  }
  while (assigned < size) {
    std::size_t best = 0;
    for (std::size_t s = 1; s < species_.size(); ++s) {
      if (remainder[s] > remainder[best]) best = s;
    }
    ++counts[best];
    remainder[best] = -1.0;
    ++assigned;
    if (std::all_of(remainder.begin(), remainder.end(), [](double r) { return r < 0.0; })) {
      for (std::size_t s = 0; s < species_.size(); ++s) {
        if (eligible[s]) remainder[s] = 0.0;
      }
    }
  }
  return counts;
}

std::size_t Population::parent_pool(std::size_t size) const {
  const double survival = parameters_.survival_rate;
  if (parameters_.parent_selection == ParentSelection::uniform) {
    // MultiNEAT 2018: a random index in [0, floor(survival * n)], at most n - 1; a species of
    // two chooses between both.
    if (size <= 2) return size;
    const auto top = static_cast<std::size_t>(survival * static_cast<double>(size) + 1e-9);
    return std::min(top, size - 1) + 1;
  }
  return std::min(size, std::max<std::size_t>(1, fraction_of(survival, size)));
}

std::size_t Population::select(const Species& s, std::size_t pool) {
  // Members are sorted best first; parents come from the first `pool` of them.
  switch (parameters_.parent_selection) {
    case ParentSelection::uniform:
      return s.members[rng_.below(pool)];
    case ParentSelection::roulette: {
      const double lowest = fitness_[s.members[pool - 1]];
      double total = 0.0;
      for (std::size_t k = 0; k < pool; ++k) total += fitness_[s.members[k]] - lowest;
      if (!(total > 0.0)) return s.members[rng_.below(pool)];
      double r = rng_.uniform() * total;
      for (std::size_t k = 0; k < pool; ++k) {
        r -= fitness_[s.members[k]] - lowest;
        if (r < 0.0) return s.members[k];
      }
      return s.members[0];
    }
    case ParentSelection::tournament:
      break;
  }
  std::size_t best = rng_.below(pool);
  for (int t = 1; t < parameters_.tournament_size; ++t) best = std::min(best, rng_.below(pool));
  return s.members[best];
}

Genome Population::reproduce_one(std::size_t species_index, std::size_t pool) {
  const NeatParameters& p = parameters_;
  const Species& s = species_[species_index];
  if (rng_.chance(p.crossover_rate)) {
    const std::size_t mom = select(s, pool);
    std::size_t dad = mom;
    if (species_.size() > 1 && rng_.chance(p.interspecies_crossover_rate)) {
      std::size_t other = rng_.below(species_.size() - 1);
      if (other >= species_index) ++other;
      const Species& o = species_[other];
      dad = select(o, parent_pool(o.members.size()));
    } else if (pool >= 2) {
      for (int k = 0; k < p.mate_draws && dad == mom; ++k) dad = select(s, pool);
    }
    if (dad != mom) {
      const bool multipoint = rng_.chance(p.multipoint_crossover_rate);
      Genome child = Genome::crossover(genomes_[mom], fitness_[mom], genomes_[dad], fitness_[dad],
                                       multipoint, p, rng_);
      if (rng_.chance(p.overall_mutation_rate)) child.mutate(p, innovations_, rng_);
      return child;
    }
  }
  Genome child = genomes_[select(s, pool)];
  child.mutate(p, innovations_, rng_);
  return child;
}

GenerationStats Population::epoch() {
  const NeatParameters& p = parameters_;
  for (std::size_t i = 0; i < fitness_.size(); ++i) {
    if (std::isnan(fitness_[i])) {
      throw std::logic_error("Population::epoch: fitness of genome " + std::to_string(i) +
                             " not set");
    }
  }
  // Figures of the evaluated generation.
  GenerationStats stats;
  stats.generation = generation_;
  std::vector<double> sorted = fitness_;
  std::sort(sorted.begin(), sorted.end());
  stats.best = sorted.back();
  stats.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / sorted.size();
  stats.median = quantile_of_sorted(sorted, 0.5);
  stats.q25 = quantile_of_sorted(sorted, 0.25);
  stats.q75 = quantile_of_sorted(sorted, 0.75);
  stats.species = static_cast<int>(species_.size());
  evaluations_ += static_cast<long long>(fitness_.size());
  stats.evaluations = evaluations_;
  stats.compat_threshold = compat_threshold_;
  const std::size_t best = static_cast<std::size_t>(
      std::max_element(fitness_.begin(), fitness_.end()) - fitness_.begin());
  stats.best_neurons = genomes_[best].num_neurons();
  stats.best_links = genomes_[best].num_links();
  if (fitness_[best] > best_ever_fitness_) {
    best_ever_ = genomes_[best];
    best_ever_fitness_ = fitness_[best];
    best_ever_generation_ = generation_;
    population_stagnation_ = 0;
  } else {
    ++population_stagnation_;
  }

  // Dynamic threshold, from the number of species this generation had.
  if (p.dynamic_compatibility && generation_ % p.compat_threshold_change_interval == 0) {
    const int n = static_cast<int>(species_.size());
    if (n < p.min_species) compat_threshold_ -= p.compat_threshold_modifier;
    if (n > p.max_species) compat_threshold_ += p.compat_threshold_modifier;
    compat_threshold_ =
        std::min(p.max_compat_threshold, std::max(p.min_compat_threshold, compat_threshold_));
  }

  // Species bookkeeping: members best first, stagnation, the species of the best individual.
  std::size_t best_species = 0;
  for (std::size_t s = 0; s < species_.size(); ++s) {
    Species& sp = species_[s];
    std::stable_sort(sp.members.begin(), sp.members.end(),
                     [&](std::size_t a, std::size_t b) { return fitness_[a] > fitness_[b]; });
    const double champion = fitness_[sp.members.front()];
    if (std::isinf(sp.best_fitness) || champion > sp.best_fitness + p.stagnation_delta) {
      sp.best_fitness = std::max(sp.best_fitness, champion);
      sp.gens_no_improvement = 0;
    } else {
      ++sp.gens_no_improvement;
    }
    if (std::find(sp.members.begin(), sp.members.end(), best) != sp.members.end()) {
      best_species = s;
    }
  }
  std::vector<bool> eligible(species_.size(), true);
  std::vector<bool> stagnant(species_.size(), false);
  for (std::size_t s = 0; s < species_.size(); ++s) {
    const bool spared = s == best_species && (p.stagnation_spares_best ||
                                              p.stagnant_species == StagnantSpecies::drop);
    if (!spared && species_[s].gens_no_improvement > p.species_dropoff_age) {
      if (p.stagnant_species == StagnantSpecies::drop) {
        eligible[s] = false;
      } else {
        stagnant[s] = true;
      }
    }
  }
  if (p.kill_worst_species && p.kill_worst_species_each > 0 && generation_ > 0 &&
      generation_ % p.kill_worst_species_each == 0) {
    std::size_t worst = species_.size();
    for (std::size_t s = 0; s < species_.size(); ++s) {
      if (!eligible[s] || s == best_species || species_[s].age < p.kill_worst_age) continue;
      if (worst == species_.size() ||
          fitness_[species_[s].members.front()] < fitness_[species_[worst].members.front()]) {
        worst = s;
      }
    }
    if (worst < species_.size()) eligible[worst] = false;
  }
  // Population stagnation: the two best species get every offspring, from their champions.
  std::vector<bool> from_champion(species_.size(), false);
  std::vector<int> counts;
  if (p.population_stagnation_age > 0 && population_stagnation_ >= p.population_stagnation_age) {
    population_stagnation_ = 0;
    std::vector<std::size_t> order(species_.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return fitness_[species_[a].members.front()] > fitness_[species_[b].members.front()];
    });
    counts.assign(species_.size(), 0);
    const int half = order.size() > 1 ? p.population_size / 2 : p.population_size;
    counts[order[0]] = half;
    if (order.size() > 1) counts[order[1]] = p.population_size - half;
    for (std::size_t k = 0; k < std::min<std::size_t>(2, order.size()); ++k) {
      species_[order[k]].gens_no_improvement = 0;
      from_champion[order[k]] = true;
    }
  } else {
    counts = offspring_counts(eligible, stagnant);
  }

  // Reproduction, species by species, in id order.
  innovations_.start_generation();
  if (!p.innovations_forever) innovations_.clear();
  std::vector<Genome> next;
  next.reserve(genomes_.size());
  for (std::size_t s = 0; s < species_.size(); ++s) {
    const Species& sp = species_[s];
    const std::size_t count = static_cast<std::size_t>(counts[s]);
    if (count == 0) continue;
    const std::size_t size = sp.members.size();
    const std::size_t pool = parent_pool(size);
    const std::size_t elites =
        size < static_cast<std::size_t>(p.champion_min_species_size) ||
                count < static_cast<std::size_t>(p.champion_min_offspring)
            ? 0
            : std::min(
                  {count, size, std::max<std::size_t>(1, fraction_of(p.elite_fraction, size))});
    if (from_champion[s]) {
      const Genome& champion = genomes_[sp.members.front()];
      next.push_back(champion);
      for (std::size_t k = 1; k < count; ++k) {
        Genome child = champion;
        if (p.mutate_add_link_prob == 0.0 || rng_.chance(0.8)) {
          child.mutate_weights(p, rng_);
        } else {
          child.mutate_add_link(p, innovations_, rng_);
        }
        next.push_back(std::move(child));
      }
      continue;
    }
    for (std::size_t k = 0; k < count; ++k) {
      next.push_back(k < elites ? genomes_[sp.members[k]] : reproduce_one(s, pool));
    }
  }

  // The new generation joins the surviving species (champions as representatives) or founds
  // new ones.
  std::vector<Species> survivors;
  for (std::size_t s = 0; s < species_.size(); ++s) {
    if (counts[s] == 0) continue;
    Species sp = std::move(species_[s]);
    sp.representative = genomes_[sp.members.front()];
    sp.members.clear();
    ++sp.age;
    survivors.push_back(std::move(sp));
  }
  species_ = std::move(survivors);
  genomes_ = std::move(next);
  fitness_.assign(genomes_.size(), kNaN);
  speciate();
  ++generation_;
  return stats;
}

}  // namespace morphodev::neat
