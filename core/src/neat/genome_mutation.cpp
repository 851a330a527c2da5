#include <algorithm>
#include <array>

#include "morphodev/neat/genome.hpp"
#include "morphodev/neat/innovation_database.hpp"
#include "morphodev/neat/rng.hpp"

namespace morphodev::neat {
namespace {

double clamp(double x, double lo, double hi) {
  return std::min(hi, std::max(lo, x));
}

bool computes(const NeuronGene& n) {
  return n.type == NeuronType::hidden || n.type == NeuronType::output;
}

/// A new hidden neuron with the parameters' activation function and slope.
NeuronGene hidden_neuron(int id, const NeatParameters& p) {
  NeuronGene n;
  n.id = id;
  n.type = NeuronType::hidden;
  n.activation = p.hidden_activation;
  n.slope = p.activation_slope;
  return n;
}

}  // namespace

bool Genome::mutate_add_link(const NeatParameters& p, InnovationDatabase& innovations, Rng& rng) {
  std::vector<int> targets;
  int bias_id = -1;
  for (const NeuronGene& n : neurons_) {
    if (computes(n)) targets.push_back(n.id);
    if (n.type == NeuronType::bias) bias_id = n.id;
  }
  if (targets.empty() || neurons_.empty()) return false;
  const bool recurrent = rng.chance(p.recurrent_prob);
  const bool loop = recurrent && rng.chance(p.recurrent_loop_prob);
  for (int attempt = 0; attempt < p.link_tries; ++attempt) {
    const int to = targets[rng.below(targets.size())];
    int from = to;
    if (!loop) {
      const bool from_bias = bias_id >= 0 && p.mutate_add_link_from_bias_prob > 0.0 &&
                             rng.chance(p.mutate_add_link_from_bias_prob);
      from = from_bias ? bias_id : neurons_[rng.below(neurons_.size())].id;
      if (from == to) continue;
    }
    const bool parallel = p.parallel_recurrent_links;
    if (parallel ? has_link(from, to, recurrent) : has_link(from, to)) continue;
    const bool cycle = loop || reaches(to, from);
    const bool output_link =
        p.output_links_recurrent && (find_neuron(from)->type == NeuronType::output ||
                                     find_neuron(to)->type == NeuronType::output);
    if ((cycle || output_link) != recurrent) continue;
    LinkGene l;
    l.from = from;
    l.to = to;
    const bool kind = parallel && recurrent;  // the innovation record's recurrent flag
    l.innovation = innovations.link_innovation(from, to, kind);
    if (has_innovation(l.innovation)) continue;  // a link this genome has, under another flag
    const std::optional<double> shared = p.new_link_weight_shared
                                             ? innovations.generation_link_weight(from, to, kind)
                                             : std::nullopt;
    if (shared) {
      l.weight = *shared;
      if (p.compatibility_mutation_num) l.mutation_num = 0.0;
    } else {
      const double range =
          p.new_link_weight_range > 0.0 ? p.new_link_weight_range : p.weight_replacement_max_power;
      l.weight = clamp(rng.uniform(-range, range), -p.max_weight, p.max_weight);
      if (p.new_link_weight_shared) {
        innovations.record_generation_link_weight(from, to, kind, l.weight);
      }
    }
    l.recurrent = parallel ? recurrent : cycle;
    add_link(l);
    return true;
  }
  return false;
}

bool Genome::mutate_remove_link(Rng& rng) {
  std::vector<std::size_t> enabled;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].enabled) enabled.push_back(i);
  }
  if (enabled.empty()) return false;
  links_.erase(links_.begin() + static_cast<std::ptrdiff_t>(enabled[rng.below(enabled.size())]));
  remove_orphan_hidden();
  return true;
}

bool Genome::mutate_add_neuron(const NeatParameters& p, InnovationDatabase& innovations, Rng& rng) {
  if (num_links() == 0) return false;
  auto splittable = [&](const LinkGene& l) {
    if (!l.enabled) return false;
    if (l.from == l.to && !p.split_looped_recurrent) return false;
    if (l.recurrent && l.from != l.to && !p.split_recurrent) return false;
    return p.split_bias_links || find_neuron(l.from)->type != NeuronType::bias;
  };
  // Small genomes: the oldest links first, so splits do not chain on the newest link.
  const bool oldest_first = links_.size() < static_cast<std::size_t>(p.split_oldest_below);
  for (int attempt = 0; attempt < p.neuron_tries; ++attempt) {
    std::size_t index = oldest_first ? links_.size() : rng.below(links_.size());
    if (oldest_first) {
      for (std::size_t k = 0; k < links_.size(); ++k) {
        if (splittable(links_[k]) && rng.chance(0.7)) {
          index = k;
          break;
        }
      }
      if (index == links_.size()) return false;
    }
    const LinkGene old = links_[index];
    if (!splittable(old)) continue;
    const int id = innovations.split_neuron(old.from, old.to,
                                            [this](int n) { return find_neuron(n) != nullptr; });
    if (p.erase_split_link) {
      links_.erase(links_.begin() + static_cast<std::ptrdiff_t>(index));
    } else {
      links_[index].enabled = false;
    }
    add_neuron(hidden_neuron(id, p));
    // The flags as in Stanley's code under parallel_recurrent_links (the link in carries the
    // split link's, the link out none); the innovation record tells them apart there.
    const bool parallel = p.parallel_recurrent_links;
    LinkGene in;
    in.from = old.from;
    in.to = id;
    in.recurrent = parallel && old.recurrent;
    in.innovation = innovations.link_innovation(in.from, in.to, in.recurrent);
    in.weight = 1.0;
    if (p.compatibility_mutation_num) in.mutation_num = 0.0;
    add_link(in);
    LinkGene out;
    out.from = id;
    out.to = old.to;
    out.recurrent = !parallel && old.recurrent;
    out.innovation = innovations.link_innovation(out.from, out.to);  // feed-forward record
    out.weight = old.weight;
    if (p.compatibility_mutation_num) out.mutation_num = 0.0;
    add_link(out);
    return true;
  }
  return false;
}

bool Genome::mutate_remove_simple_neuron(InnovationDatabase& innovations, Rng& rng) {
  std::vector<int> candidates;
  for (const NeuronGene& n : neurons_) {
    if (n.type != NeuronType::hidden) continue;
    int in = 0, out = 0, other = 0;
    for (const LinkGene& l : links_) {
      if (l.from == n.id && l.to == n.id) {
        ++other;
      } else if (l.to == n.id) {
        l.enabled ? ++in : ++other;
      } else if (l.from == n.id) {
        l.enabled ? ++out : ++other;
      }
    }
    if (in == 1 && out == 1 && other == 0) candidates.push_back(n.id);
  }
  if (candidates.empty()) return false;
  const int id = candidates[rng.below(candidates.size())];
  LinkGene in, out;
  for (const LinkGene& l : links_) {
    if (l.to == id) in = l;
    if (l.from == id) out = l;
  }
  links_.erase(std::remove_if(links_.begin(), links_.end(),
                              [id](const LinkGene& l) { return l.from == id || l.to == id; }),
               links_.end());
  neurons_.erase(std::remove_if(neurons_.begin(), neurons_.end(),
                                [id](const NeuronGene& n) { return n.id == id; }),
                 neurons_.end());
  for (LinkGene& l : links_) {
    if (l.from == in.from && l.to == out.to) l.enabled = true;  // e.g. the link it once split
  }
  if (!has_link(in.from, out.to)) {
    LinkGene joined;
    joined.from = in.from;
    joined.to = out.to;
    joined.innovation = innovations.link_innovation(joined.from, joined.to);
    joined.weight = out.weight;
    joined.recurrent = joined.from == joined.to || reaches(joined.to, joined.from);
    add_link(joined);
  }
  return true;
}

void Genome::add_hidden_layer(int count, const NeatParameters& p, InnovationDatabase& innovations,
                              Rng& rng) {
  std::vector<int> inputs, outputs;
  for (const NeuronGene& n : neurons_) {
    if (n.type == NeuronType::input || n.type == NeuronType::bias) inputs.push_back(n.id);
    if (n.type == NeuronType::output) outputs.push_back(n.id);
  }
  for (int k = 0; k < count; ++k) {
    // Ids as if the first input -> first output link were split k times: the same in every genome.
    const int id = innovations.split_neuron(inputs.front(), outputs.front(),
                                            [this](int n) { return find_neuron(n) != nullptr; });
    add_neuron(hidden_neuron(id, p));
    auto link = [&](int from, int to) {
      LinkGene l;
      l.from = from;
      l.to = to;
      l.innovation = innovations.link_innovation(from, to);
      l.weight = rng.uniform(-p.init_weight_range, p.init_weight_range);
      add_link(l);
    };
    for (int from : inputs) link(from, id);
    for (int to : outputs) link(id, to);
  }
}

bool Genome::mutate_weights(const NeatParameters& p, Rng& rng) {
  if (links_.empty()) return false;
  for (LinkGene& l : links_) l.mutation_num.reset();  // as Stanley's code: mutation_num = weight
  const bool severe = rng.chance(p.mutate_weights_severe_prob);
  if (p.weight_mutation_neat_code) {
    mutate_weights_neat_code(p, severe, rng);
    return true;
  }
  // MultiNEAT 2018's severe branch computes new weights but stores none.
  if (severe && p.severe_weight_mutation == SevereWeightMutation::noop) return true;
  // Links from index `newest` on (by innovation) are the newest fraction, initial links excluded.
  const std::size_t initial = static_cast<std::size_t>(num_inputs() * num_outputs());
  std::size_t newest = links_.size();
  if (p.weight_replace_newest_fraction > 0.0 && links_.size() > initial) {
    const double kept = (1.0 - p.weight_replace_newest_fraction) * links_.size();
    newest = std::max(initial, static_cast<std::size_t>(kept + 1e-9));
  }
  auto replace = [&](std::size_t i) {
    if (severe || i >= newest) return true;
    return p.weight_replacement_rate > 0.0 && rng.chance(p.weight_replacement_rate);
  };
  auto change = [&](std::size_t i) {
    LinkGene& l = links_[i];
    if (replace(i)) {
      l.weight = rng.uniform(-p.weight_replacement_max_power, p.weight_replacement_max_power);
    } else {
      l.weight += rng.uniform(-p.weight_mutation_max_power, p.weight_mutation_max_power);
    }
    l.weight = clamp(l.weight, -p.max_weight, p.max_weight);
  };
  bool any = false;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (rng.chance(p.weight_mutation_rate)) {
      change(i);
      any = true;
    }
  }
  if (!any) change(rng.below(links_.size()));
  return true;
}

void Genome::mutate_toggle_enable(Rng& rng) {
  // Stanley's NEAT code: disabling needs another enabled link out of the same neuron.
  if (links_.empty()) return;
  LinkGene& l = links_[rng.below(links_.size())];
  if (!l.enabled) {
    l.enabled = true;
    return;
  }
  for (const LinkGene& o : links_) {
    if (o.enabled && o.from == l.from && o.innovation != l.innovation) {
      l.enabled = false;
      return;
    }
  }
}

void Genome::mutate_reenable() {
  for (LinkGene& l : links_) {
    if (!l.enabled) {
      l.enabled = true;
      return;
    }
  }
}

void Genome::mutate_weights_neat_code(const NeatParameters& p, bool severe, Rng& rng) {
  // Stanley's NEAT 1.2.1 Genome::mutate_link_weights(power, rate 1, GAUSSIAN).
  const double power = p.weight_mutation_max_power;
  const bool has_tail = links_.size() >= 10;
  const double tail_from = 0.8 * static_cast<double>(links_.size());
  for (std::size_t i = 0; i < links_.size(); ++i) {
    double perturb = 0.0;  // a draw above `perturb` perturbs, above `replace` replaces
    double replace = 0.0;
    if (severe) {
      perturb = 0.3;
      replace = 0.1;
    } else if (has_tail && static_cast<double>(i) > tail_from) {
      perturb = 0.5;
      replace = 0.3;
    }
    const double choice = rng.uniform(0.0, 1.0);
    const double step = rng.uniform(-power, power);
    LinkGene& l = links_[i];
    if (choice > perturb) {
      l.weight += step;
    } else if (choice > replace) {
      l.weight = step;
    }
    l.weight = clamp(l.weight, -p.max_weight, p.max_weight);
  }
}

bool Genome::mutate_biases(const NeatParameters& p, Rng& rng) {
  std::vector<std::size_t> targets;
  for (std::size_t i = 0; i < neurons_.size(); ++i) {
    if (computes(neurons_[i])) targets.push_back(i);
  }
  if (targets.empty()) return false;
  auto change = [&](NeuronGene& n) {
    n.bias += rng.uniform(-p.bias_mutation_max_power, p.bias_mutation_max_power);
    n.bias = clamp(n.bias, p.min_neuron_bias, p.max_neuron_bias);
  };
  bool any = false;
  for (std::size_t i : targets) {
    if (rng.chance(p.bias_mutation_rate)) {
      change(neurons_[i]);
      any = true;
    }
  }
  if (!any) change(neurons_[targets[rng.below(targets.size())]]);
  return true;
}

void Genome::mutate(const NeatParameters& p, InnovationDatabase& innovations, Rng& rng) {
  if (p.mutation_scheme == MutationScheme::neat) {
    // Stanley's NEAT code: a structural mutation excludes the others.
    if (rng.chance(p.mutate_add_neuron_prob)) {
      mutate_add_neuron(p, innovations, rng);
      return;
    }
    if (rng.chance(p.mutate_add_link_prob)) {
      mutate_add_link(p, innovations, rng);
      return;
    }
  } else if (p.mutation_scheme == MutationScheme::independent) {
    if (rng.chance(p.mutate_add_neuron_prob)) mutate_add_neuron(p, innovations, rng);
    if (rng.chance(p.mutate_add_link_prob)) mutate_add_link(p, innovations, rng);
  }
  if (p.mutation_scheme != MutationScheme::roulette) {
    if (rng.chance(p.mutate_rem_link_prob)) mutate_remove_link(rng);
    if (rng.chance(p.mutate_rem_simple_neuron_prob)) mutate_remove_simple_neuron(innovations, rng);
    if (rng.chance(p.mutate_weights_prob)) mutate_weights(p, rng);
    if (p.mutation_scheme == MutationScheme::neat) {
      if (p.mutate_toggle_enable_prob > 0.0 && rng.chance(p.mutate_toggle_enable_prob)) {
        mutate_toggle_enable(rng);
      }
      if (p.mutate_gene_reenable_prob > 0.0 && rng.chance(p.mutate_gene_reenable_prob)) {
        mutate_reenable();
      }
    }
    if (rng.chance(p.mutate_neuron_biases_prob)) mutate_biases(p, rng);
    return;
  }
  const std::array<double, 6> weights = {p.mutate_add_neuron_prob, p.mutate_add_link_prob,
                                         p.mutate_rem_link_prob,   p.mutate_rem_simple_neuron_prob,
                                         p.mutate_weights_prob,    p.mutate_neuron_biases_prob};
  double total = 0.0;
  for (double w : weights) total += w;
  if (!(total > 0.0)) return;
  for (int attempt = 0; attempt < 20; ++attempt) {
    double r = rng.uniform() * total;
    std::size_t op = 0;  // the chosen operator; the last positive one if rounding runs past
    for (std::size_t i = 0; i < weights.size(); ++i) {
      if (weights[i] <= 0.0) continue;
      op = i;
      if (r < weights[i]) break;
      r -= weights[i];
    }
    bool changed = false;
    switch (op) {
      case 0:
        changed = mutate_add_neuron(p, innovations, rng);
        break;
      case 1:
        changed = mutate_add_link(p, innovations, rng);
        break;
      case 2:
        changed = mutate_remove_link(rng);
        break;
      case 3:
        changed = mutate_remove_simple_neuron(innovations, rng);
        break;
      case 4:
        changed = mutate_weights(p, rng);
        break;
      default:
        changed = mutate_biases(p, rng);
        break;
    }
    if (changed) return;
  }
}

}  // namespace morphodev::neat
