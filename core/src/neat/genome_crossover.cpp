#include <algorithm>
#include <cmath>

#include "morphodev/neat/genome.hpp"
#include "morphodev/neat/rng.hpp"

namespace morphodev::neat {

Genome Genome::crossover(const Genome& a, double fitness_a, const Genome& b, double fitness_b,
                         bool multipoint, const NeatParameters& p, Rng& rng) {
  const bool a_fitter =
      fitness_a > fitness_b || (fitness_a == fitness_b && a.links_.size() <= b.links_.size());
  const Genome& fit = a_fitter ? a : b;
  const Genome& other = a_fitter ? b : a;
  Genome child;
  child.neurons_ = fit.neurons_;
  for (NeuronGene& n : child.neurons_) {
    if (n.type != NeuronType::hidden && n.type != NeuronType::output) continue;
    const NeuronGene* m = other.find_neuron(n.id);
    if (!m) continue;
    if (multipoint) {
      if (rng.chance(0.5)) n = *m;
    } else {
      n.bias = 0.5 * (n.bias + m->bias);
    }
  }
  child.links_.reserve(fit.links_.size());
  std::size_t j = 0;
  for (const LinkGene& l : fit.links_) {
    while (j < other.links_.size() && other.links_[j].innovation < l.innovation) ++j;
    LinkGene gene = l;
    if (j < other.links_.size() && other.links_[j].innovation == l.innovation) {
      const LinkGene& m = other.links_[j];
      if (multipoint) {
        if (rng.chance(0.5)) {
          gene.weight = m.weight;
          gene.mutation_num = m.mutation_num;
        }
      } else {
        gene.weight = 0.5 * (l.weight + m.weight);
        if (l.mutation_num || m.mutation_num) {
          gene.mutation_num = 0.5 * (l.compared_weight() + m.compared_weight());
        }
      }
      gene.enabled = true;
      if (!l.enabled || !m.enabled) gene.enabled = !rng.chance(p.disabled_gene_inherit_prob);
    }
    child.links_.push_back(gene);
  }
  return child;
}

double Genome::distance(const Genome& other, const NeatParameters& p) const {
  const auto& la = links_;
  const auto& lb = other.links_;
  const int max_a = la.empty() ? -1 : la.back().innovation;
  const int max_b = lb.empty() ? -1 : lb.back().innovation;
  double excess = 0, disjoint = 0, weight_diff = 0;
  int matching = 0;
  std::size_t i = 0, j = 0;
  while (i < la.size() || j < lb.size()) {
    if (i < la.size() && j < lb.size() && la[i].innovation == lb[j].innovation) {
      weight_diff += p.compatibility_mutation_num
                         ? std::fabs(la[i].compared_weight() - lb[j].compared_weight())
                         : std::fabs(la[i].weight - lb[j].weight);
      ++matching;
      ++i;
      ++j;
    } else if (j >= lb.size() || (i < la.size() && la[i].innovation < lb[j].innovation)) {
      (la[i].innovation > max_b ? excess : disjoint) += 1;
      ++i;
    } else {
      (lb[j].innovation > max_a ? excess : disjoint) += 1;
      ++j;
    }
  }
  double bias_diff = 0;
  int matching_neurons = 0;
  i = 0;
  j = 0;
  const auto& na = neurons_;
  const auto& nb = other.neurons_;
  while (i < na.size() && j < nb.size()) {
    if (na[i].id == nb[j].id) {
      if (na[i].type == NeuronType::hidden || na[i].type == NeuronType::output) {
        bias_diff += std::fabs(na[i].bias - nb[j].bias);
        ++matching_neurons;
      }
      ++i;
      ++j;
    } else if (na[i].id < nb[j].id) {
      ++i;
    } else {
      ++j;
    }
  }
  double n = 1.0;
  if (p.normalize_genome_size) n = std::max<double>(1.0, std::max(la.size(), lb.size()));
  double d = p.excess_coeff * excess / n + p.disjoint_coeff * disjoint / n;
  if (matching > 0) d += p.weight_diff_coeff * weight_diff / matching;
  if (matching_neurons > 0) d += p.bias_diff_coeff * bias_diff / matching_neurons;
  return d;
}

}  // namespace morphodev::neat
