#include "morphodev/neat/genome.hpp"

#include <algorithm>
#include <stdexcept>

#include "morphodev/neat/innovation_database.hpp"
#include "morphodev/neat/rng.hpp"

namespace morphodev::neat {

const char* neuron_type_name(NeuronType type) {
  switch (type) {
    case NeuronType::input:
      return "input";
    case NeuronType::bias:
      return "bias";
    case NeuronType::hidden:
      return "hidden";
    case NeuronType::output:
      return "output";
  }
  return "?";
}

Genome Genome::minimal(int num_inputs, int num_outputs, const NeatParameters& p,
                       InnovationDatabase& innovations, Rng& rng) {
  if (num_inputs < 1 || num_outputs < 1) {
    throw std::invalid_argument("Genome::minimal: need at least 1 input (the bias) and 1 output");
  }
  Genome g;
  for (int i = 0; i < num_inputs; ++i) {
    NeuronGene n;
    n.id = i;
    n.type = i + 1 == num_inputs ? NeuronType::bias : NeuronType::input;
    n.activation = Activation::linear;
    g.neurons_.push_back(n);
  }
  for (int o = 0; o < num_outputs; ++o) {
    NeuronGene n;
    n.id = num_inputs + o;
    n.type = NeuronType::output;
    n.activation = p.output_activation;
    n.slope = p.activation_slope;
    n.bias = p.init_bias_range > 0.0 ? rng.uniform(-p.init_bias_range, p.init_bias_range) : 0.0;
    g.neurons_.push_back(n);
  }
  for (int o = 0; o < num_outputs; ++o) {
    for (int i = 0; i < num_inputs; ++i) {
      LinkGene l;
      l.from = i;
      l.to = num_inputs + o;
      l.innovation = innovations.link_innovation(l.from, l.to);
      l.weight = rng.uniform(-p.init_weight_range, p.init_weight_range);
      g.links_.push_back(l);
    }
  }
  std::sort(g.links_.begin(), g.links_.end(),
            [](const LinkGene& a, const LinkGene& b) { return a.innovation < b.innovation; });
  return g;
}

int Genome::num_inputs() const {
  return static_cast<int>(std::count_if(neurons_.begin(), neurons_.end(), [](const NeuronGene& n) {
    return n.type == NeuronType::input || n.type == NeuronType::bias;
  }));
}

int Genome::num_outputs() const {
  return static_cast<int>(std::count_if(neurons_.begin(), neurons_.end(), [](const NeuronGene& n) {
    return n.type == NeuronType::output;
  }));
}

int Genome::num_hidden() const {
  return static_cast<int>(std::count_if(neurons_.begin(), neurons_.end(), [](const NeuronGene& n) {
    return n.type == NeuronType::hidden;
  }));
}

int Genome::num_links() const {
  return static_cast<int>(
      std::count_if(links_.begin(), links_.end(), [](const LinkGene& l) { return l.enabled; }));
}

const NeuronGene* Genome::find_neuron(int id) const {
  auto it = std::lower_bound(neurons_.begin(), neurons_.end(), id,
                             [](const NeuronGene& n, int key) { return n.id < key; });
  return it != neurons_.end() && it->id == id ? &*it : nullptr;
}

bool Genome::has_link(int from, int to) const {
  return std::any_of(links_.begin(), links_.end(),
                     [&](const LinkGene& l) { return l.from == from && l.to == to; });
}

bool Genome::has_link(int from, int to, bool recurrent) const {
  return std::any_of(links_.begin(), links_.end(), [&](const LinkGene& l) {
    return l.from == from && l.to == to && l.recurrent == recurrent;
  });
}

bool Genome::has_innovation(int innovation) const {
  auto it = std::lower_bound(links_.begin(), links_.end(), innovation,
                             [](const LinkGene& l, int key) { return l.innovation < key; });
  return it != links_.end() && it->innovation == innovation;
}

void Genome::add_neuron(const NeuronGene& neuron) {
  if (find_neuron(neuron.id)) {
    throw std::invalid_argument("Genome::add_neuron: duplicate id " + std::to_string(neuron.id));
  }
  auto it = std::lower_bound(neurons_.begin(), neurons_.end(), neuron.id,
                             [](const NeuronGene& n, int key) { return n.id < key; });
  neurons_.insert(it, neuron);
}

void Genome::add_link(const LinkGene& link) {
  const NeuronGene* from = find_neuron(link.from);
  const NeuronGene* to = find_neuron(link.to);
  if (!from || !to) throw std::invalid_argument("Genome::add_link: missing endpoint");
  if (to->type == NeuronType::input || to->type == NeuronType::bias) {
    throw std::invalid_argument("Genome::add_link: a link cannot end at an input");
  }
  if (has_link(link.from, link.to, link.recurrent)) {
    throw std::invalid_argument("Genome::add_link: duplicate pair and recurrent flag");
  }
  auto it = std::lower_bound(links_.begin(), links_.end(), link.innovation,
                             [](const LinkGene& l, int key) { return l.innovation < key; });
  if (it != links_.end() && it->innovation == link.innovation) {
    throw std::invalid_argument("Genome::add_link: duplicate innovation " +
                                std::to_string(link.innovation));
  }
  links_.insert(it, link);
}

bool Genome::reaches(int start, int goal) const {
  // Depth-first search over enabled links; genomes are small, so a vector stack is enough.
  std::vector<int> stack{start};
  std::vector<int> seen;
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    if (n == goal) return true;
    if (std::find(seen.begin(), seen.end(), n) != seen.end()) continue;
    seen.push_back(n);
    for (const LinkGene& l : links_) {
      if (l.enabled && l.from == n) stack.push_back(l.to);
    }
  }
  return false;
}

void Genome::remove_orphan_hidden() {
  neurons_.erase(std::remove_if(neurons_.begin(), neurons_.end(),
                                [&](const NeuronGene& n) {
                                  if (n.type != NeuronType::hidden) return false;
                                  return std::none_of(links_.begin(), links_.end(),
                                                      [&](const LinkGene& l) {
                                                        return l.from == n.id || l.to == n.id;
                                                      });
                                }),
                 neurons_.end());
}

void Genome::check() const {
  auto fail = [](const std::string& what) { throw std::logic_error("invalid genome: " + what); };
  // Types must come in the order input*, bias, output+, hidden*.
  int stage = 0;
  int biases = 0;
  int outputs = 0;
  for (std::size_t i = 0; i < neurons_.size(); ++i) {
    const NeuronGene& n = neurons_[i];
    if (i > 0 && neurons_[i - 1].id >= n.id) fail("neuron ids not strictly increasing");
    const int s = n.type == NeuronType::input    ? 0
                  : n.type == NeuronType::bias   ? 1
                  : n.type == NeuronType::output ? 2
                                                 : 3;
    if (s < stage) fail("neurons must be inputs, one bias, outputs, hidden, in id order");
    stage = s;
    biases += s == 1;
    outputs += s == 2;
  }
  if (biases != 1 || outputs < 1) fail("a genome needs exactly one bias input and an output");
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const LinkGene& l = links_[i];
    if (i > 0 && links_[i - 1].innovation >= l.innovation) fail("innovations not increasing");
    const NeuronGene* from = find_neuron(l.from);
    const NeuronGene* to = find_neuron(l.to);
    if (!from || !to) fail("link " + std::to_string(l.innovation) + " has a missing endpoint");
    if (to->type == NeuronType::input || to->type == NeuronType::bias) {
      fail("link " + std::to_string(l.innovation) + " ends at an input");
    }
    for (std::size_t k = 0; k < i; ++k) {
      if (links_[k].from == l.from && links_[k].to == l.to && links_[k].recurrent == l.recurrent) {
        fail("links " + std::to_string(links_[k].innovation) + " and " +
             std::to_string(l.innovation) + " join the same neurons with the same recurrent flag");
      }
    }
  }
}

}  // namespace morphodev::neat
