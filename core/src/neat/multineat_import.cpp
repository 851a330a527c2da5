#include "morphodev/neat/multineat_import.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "morphodev/errors.hpp"
#include "morphodev/io/python_pickle.hpp"

namespace morphodev::neat {
namespace {

/// Whitespace-separated tokens, read one by one with the MultiNEAT field they are meant to be.
class Tokens {
 public:
  Tokens(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  bool at_end() {
    skip_space();
    return at_ >= text_.size();
  }

  std::string word(const std::string& pointer) {
    skip_space();
    if (at_ >= text_.size()) fail(pointer, "the genome ends here; expected more of it");
    const std::size_t start = at_;
    while (at_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
    return text_.substr(start, at_ - start);
  }

  long long integer(const std::string& pointer, long long lo = -2147483648LL,
                    long long hi = 2147483647LL) {
    const std::string w = word(pointer);
    long long value = 0;
    const auto r = std::from_chars(w.data(), w.data() + w.size(), value);
    if (r.ec != std::errc() || r.ptr != w.data() + w.size()) {
      fail(pointer, "expected an integer, found \"" + shorten(w) + "\"");
    }
    if (value < lo || value > hi) {
      fail(pointer, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                        "], found " + w);
    }
    return value;
  }

  int id(const std::string& pointer) { return static_cast<int>(integer(pointer, 0)); }

  bool boolean(const std::string& pointer) { return integer(pointer, 0, 1) == 1; }

  double number(const std::string& pointer) {
    const std::string w = word(pointer);
    double value = 0.0;
    const auto r = std::from_chars(w.data(), w.data() + w.size(), value);
    if (r.ec != std::errc() || r.ptr != w.data() + w.size()) {
      fail(pointer, "expected a number, found \"" + shorten(w) + "\"");
    }
    if (!std::isfinite(value)) fail(pointer, "expected a finite number, found " + w);
    return value;
  }

  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const {
    throw InputError(file_, pointer, what);
  }

 private:
  static std::string shorten(const std::string& w) {
    return w.size() > 40 ? w.substr(0, 40) + "..." : w;
  }
  void skip_space() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
  }

  const std::string& text_;
  const std::string& file_;
  std::size_t at_ = 0;
};

std::string neuron_pointer(std::size_t i, const char* field) {
  return "/m_NeuronGenes/" + std::to_string(i) + "/" + field;
}

std::string link_pointer(std::size_t i, const char* field) {
  return "/m_LinkGenes/" + std::to_string(i) + "/" + field;
}

/// A class's header in the archive (written once, before its first object): tracking level
/// and class version. Only untracked objects of version 0 are what MultiNEAT wrote.
void class_header(Tokens& t, const std::string& pointer, const char* what) {
  const long long tracking = t.integer(pointer);
  const long long version = t.integer(pointer);
  if (tracking != 0 || version != 0) {
    t.fail(pointer, std::string("expected the archive header of ") + what +
                        " \"0 0\" (untracked, version 0), found \"" + std::to_string(tracking) +
                        " " + std::to_string(version) + "\"");
  }
}

/// A std::vector's size (and, from archive library version 4, its item version).
std::size_t vector_header(Tokens& t, const std::string& pointer, const char* what,
                          long long library) {
  class_header(t, pointer, what);
  const auto count = static_cast<std::size_t>(t.integer(pointer, 0, 1000000));
  if (library > 3) t.integer(pointer, 0, 0);
  return count;
}

/// One LinkGene's fields, in the order both MultiNEAT formats write them.
MultiNeatLink read_link(Tokens& t, std::size_t i) {
  MultiNeatLink l;
  l.from = t.id(link_pointer(i, "m_FromNeuronID"));
  l.to = t.id(link_pointer(i, "m_ToNeuronID"));
  l.innovation = t.id(link_pointer(i, "m_InnovationID"));
  l.recurrent = t.boolean(link_pointer(i, "m_IsRecurrent"));
  l.weight = t.number(link_pointer(i, "m_Weight"));
  return l;
}

MultiNeatGenome parse_archive(const std::string& text, const std::string& file) {
  Tokens t(text, file);
  MultiNeatGenome g;
  g.format = "archive";
  if (t.word("/") != "22" || t.word("/") != "serialization::archive") {
    t.fail("/", "expected a boost::serialization text archive (\"22 serialization::archive\")");
  }
  const long long library = t.integer("/", 0, 1000);
  class_header(t, "/", "Genome");
  g.id = t.id("/m_ID");
  const std::size_t neurons =
      vector_header(t, "/m_NeuronGenes", "std::vector<NeuronGene>", library);
  for (std::size_t i = 0; i < neurons; ++i) {
    if (i == 0) class_header(t, "/m_NeuronGenes/0", "NeuronGene");
    MultiNeatNeuron n;
    n.id = t.id(neuron_pointer(i, "m_ID"));
    n.type = static_cast<int>(t.integer(neuron_pointer(i, "m_Type")));
    n.a = t.number(neuron_pointer(i, "m_A"));
    n.b = t.number(neuron_pointer(i, "m_B"));
    n.time_constant = t.number(neuron_pointer(i, "m_TimeConstant"));
    n.bias = t.number(neuron_pointer(i, "m_Bias"));
    t.integer(neuron_pointer(i, "x"));
    t.integer(neuron_pointer(i, "y"));
    n.activation = static_cast<int>(t.integer(neuron_pointer(i, "m_ActFunction")));
    n.split_y = t.number(neuron_pointer(i, "m_SplitY"));
    g.neurons.push_back(n);
  }
  const std::size_t links = vector_header(t, "/m_LinkGenes", "std::vector<LinkGene>", library);
  for (std::size_t i = 0; i < links; ++i) {
    if (i == 0) class_header(t, "/m_LinkGenes/0", "LinkGene");
    g.links.push_back(read_link(t, i));
  }
  g.num_inputs = static_cast<int>(t.integer("/m_NumInputs", 0));
  g.num_outputs = static_cast<int>(t.integer("/m_NumOutputs", 0));
  g.fitness = t.number("/m_Fitness");
  g.has_fitness = true;
  t.number("/m_AdjustedFitness");
  t.integer("/m_Depth");
  t.number("/m_OffspringAmount");
  t.boolean("/m_Evaluated");
  if (!t.at_end()) t.fail("/", "unexpected text after the genome's last field (m_Evaluated)");
  return g;
}

/// Genome::Save()'s text: "GenomeStart ID", "Neuron ..." and "Link ..." lines, "GenomeEnd".
MultiNeatGenome parse_saved(const std::string& text, const std::string& file) {
  Tokens t(text, file);
  MultiNeatGenome g;
  g.format = "save";
  if (t.word("/") != "GenomeStart") t.fail("/", "expected \"GenomeStart\"");
  g.id = t.id("/m_ID");
  while (true) {
    const std::string what = t.word("/");
    if (what == "GenomeEnd") break;
    if (what == "Neuron") {
      const std::size_t i = g.neurons.size();
      MultiNeatNeuron n;
      n.id = t.id(neuron_pointer(i, "m_ID"));
      n.type = static_cast<int>(t.integer(neuron_pointer(i, "m_Type")));
      n.split_y = t.number(neuron_pointer(i, "m_SplitY"));
      n.activation = static_cast<int>(t.integer(neuron_pointer(i, "m_ActFunction")));
      n.a = t.number(neuron_pointer(i, "m_A"));
      n.b = t.number(neuron_pointer(i, "m_B"));
      n.time_constant = t.number(neuron_pointer(i, "m_TimeConstant"));
      n.bias = t.number(neuron_pointer(i, "m_Bias"));
      g.neurons.push_back(n);
    } else if (what == "Link") {
      const std::size_t i = g.links.size();
      g.links.push_back(read_link(t, i));
    } else {
      t.fail("/", "expected \"Neuron\", \"Link\" or \"GenomeEnd\", found \"" + what.substr(0, 40) +
                      "\"");
    }
  }
  if (!t.at_end()) t.fail("/", "unexpected text after \"GenomeEnd\" (one genome per file)");
  return g;
}

/// MultiNEAT's ActivationFunction enum names, for messages.
const char* multineat_activation_name(int f) {
  static const char* const names[] = {
      "SIGNED_SIGMOID", "UNSIGNED_SIGMOID", "TANH",           "TANH_CUBIC", "SIGNED_STEP",
      "UNSIGNED_STEP",  "SIGNED_GAUSS",     "UNSIGNED_GAUSS", "ABS",        "SIGNED_SINE",
      "UNSIGNED_SINE",  "LINEAR",           "RELU",           "SOFTPLUS"};
  return f >= 0 && f < 14 ? names[f] : "unknown";
}

/// The morphodev activation computing MultiNEAT's f(x; A, B), or an InputError.
void set_activation(const MultiNeatNeuron& n, std::size_t i, NeuronGene& out,
                    const std::string& file) {
  auto refuse_shift = [&](const char* name) {
    if (n.b != 0.0) {
      throw InputError(file, neuron_pointer(i, "m_B"),
                       std::string("expected 0: a shifted ") + name +
                           " (m_B != 0) has no exact morphodev equivalent");
    }
  };
  switch (n.activation) {
    case 0:  // (1/(1+exp(-A x - B)) - 0.5) * 2
      refuse_shift("SIGNED_SIGMOID");
      out.activation = Activation::signed_sigmoid;
      out.slope = n.a;
      return;
    case 1:  // 1/(1+exp(-A x - B))
      refuse_shift("UNSIGNED_SIGMOID");
      out.activation = Activation::unsigned_sigmoid;
      out.slope = n.a;
      return;
    case 2:  // tanh(A x); MultiNEAT ignores B
      out.activation = Activation::tanh;
      out.slope = n.a;
      return;
    case 11:  // x + B; MultiNEAT ignores A
      refuse_shift("LINEAR");
      out.activation = Activation::linear;
      out.slope = 1.0;
      return;
    case 12:  // max(0, x)
      out.activation = Activation::relu;
      out.slope = 1.0;
      return;
    default:
      throw InputError(file, neuron_pointer(i, "m_ActFunction"),
                       "expected 0, 1, 2, 11 or 12 (signed or unsigned sigmoid, tanh, linear, "
                       "relu); MultiNEAT's " +
                           std::to_string(n.activation) + " (" +
                           multineat_activation_name(n.activation) +
                           ") has no morphodev equivalent");
  }
}

}  // namespace

MultiNeatGenome parse_multineat_genome(const std::string& text, const std::string& file) {
  if (looks_like_protocol0_pickle(text)) {
    const PickledObject object = read_protocol0_pickle(text, file);
    if (object.module != "MultiNEAT._MultiNEAT" && object.module != "MultiNEAT") {
      throw InputError(file, "/",
                       "expected a pickled MultiNEAT Genome (class MultiNEAT._MultiNEAT.Genome), "
                       "found " +
                           object.module + "." + object.name);
    }
    if (object.name != "Genome") {
      throw InputError(file, "/",
                       "expected a pickled MultiNEAT Genome, found MultiNEAT's " + object.name);
    }
    MultiNeatGenome g = parse_archive(object.state, file);
    g.format = "pickle";
    return g;
  }
  std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text.compare(first, 11, "GenomeStart") == 0) {
    return parse_saved(text, file);
  }
  if (first != std::string::npos && text.compare(first, 2, "22") == 0) {
    return parse_archive(text, file);
  }
  throw InputError(file, "/",
                   "expected a MultiNEAT genome: a Python pickle of MultiNEAT.Genome, a "
                   "boost::serialization text archive (\"22 serialization::archive ...\") or "
                   "Genome::Save() text (\"GenomeStart ...\")");
}

MultiNeatGenome read_multineat_genome(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "/", "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_multineat_genome(text.str(), file.string());
}

Genome to_morphodev_genome(const MultiNeatGenome& source, const MultiNeatImportOptions& options,
                           const std::string& file) {
  // MultiNEAT's network feeds its first m_NumInputs neurons and reads the next m_NumOutputs:
  // the file order must be inputs, the bias input, outputs, then hidden neurons.
  enum Stage { inputs, bias, outputs, hidden };
  Stage stage = inputs;
  int num_inputs = 0;
  int num_outputs = 0;
  Genome g;
  std::vector<NeuronGene> hidden_neurons;
  std::map<int, NeuronType> type_of;
  for (std::size_t i = 0; i < source.neurons.size(); ++i) {
    const MultiNeatNeuron& n = source.neurons[i];
    const std::string type_pointer = neuron_pointer(i, "m_Type");
    if (n.type < 1 || n.type > 4) {
      throw InputError(
          file, type_pointer,
          "expected 1, 2, 3 or 4 (INPUT, BIAS, HIDDEN, OUTPUT), found " + std::to_string(n.type));
    }
    if (n.id < 1) {
      throw InputError(file, neuron_pointer(i, "m_ID"), "expected a neuron id of 1 or more");
    }
    const Stage wanted = n.type == 1 ? inputs : n.type == 2 ? bias : n.type == 4 ? outputs : hidden;
    if (wanted < stage || (wanted == bias && stage == bias)) {
      throw InputError(file, type_pointer,
                       "expected the neurons in MultiNEAT's order: inputs, exactly one bias input "
                       "(the last input), outputs, hidden neurons");
    }
    if (wanted > bias && stage < bias) {
      throw InputError(file, type_pointer,
                       "expected a bias input (MultiNEAT type BIAS) as the last input: morphodev "
                       "genomes have exactly one");
    }
    if (wanted == hidden && num_outputs == 0) {
      throw InputError(file, type_pointer,
                       "expected at least one output neuron before hidden ones");
    }
    stage = wanted;
    NeuronGene out;
    out.id = n.id - 1;
    out.type = n.type == 1   ? NeuronType::input
               : n.type == 2 ? NeuronType::bias
               : n.type == 3 ? NeuronType::hidden
                             : NeuronType::output;
    if (n.type >= 3) {
      set_activation(n, i, out, file);
      out.bias = options.keep_biases ? n.bias : 0.0;
    } else {
      out.activation = Activation::linear;
    }
    if (!type_of.emplace(n.id, out.type).second) {
      throw InputError(file, neuron_pointer(i, "m_ID"),
                       "expected unique neuron ids; " + std::to_string(n.id) + " appears twice");
    }
    num_inputs += n.type <= 2;
    num_outputs += n.type == 4;
    if (n.type == 3) {
      hidden_neurons.push_back(out);
    } else {
      if (!g.neurons().empty() && g.neurons().back().id >= out.id) {
        throw InputError(file, neuron_pointer(i, "m_ID"),
                         "expected input, bias and output ids in increasing order");
      }
      g.add_neuron(out);
    }
  }
  if (stage < outputs) {
    throw InputError(file, "/m_NeuronGenes", "expected inputs, one bias input and outputs");
  }
  if (source.num_inputs >= 0 && source.num_inputs != num_inputs) {
    throw InputError(file, "/m_NumInputs",
                     "expected " + std::to_string(num_inputs) +
                         " (the input and bias neurons in m_NeuronGenes), found " +
                         std::to_string(source.num_inputs));
  }
  if (source.num_outputs >= 0 && source.num_outputs != num_outputs) {
    throw InputError(file, "/m_NumOutputs",
                     "expected " + std::to_string(num_outputs) +
                         " (the output neurons in m_NeuronGenes), found " +
                         std::to_string(source.num_outputs));
  }
  std::sort(hidden_neurons.begin(), hidden_neurons.end(),
            [](const NeuronGene& a, const NeuronGene& b) { return a.id < b.id; });
  for (const NeuronGene& n : hidden_neurons) {
    if (n.id <= g.neurons().back().id) {
      throw InputError(file, "/m_NeuronGenes",
                       "expected hidden neuron ids above the input and output ids (hidden id " +
                           std::to_string(n.id + 1) + ")");
    }
    g.add_neuron(n);
  }

  std::vector<std::size_t> order(source.links.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return source.links[a].innovation < source.links[b].innovation;
  });
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    const MultiNeatLink& l = source.links[i];
    if (k > 0 && source.links[order[k - 1]].innovation == l.innovation) {
      throw InputError(
          file, link_pointer(i, "m_InnovationID"),
          "expected unique innovation ids; " + std::to_string(l.innovation) + " appears twice");
    }
    for (auto [id, field] : {std::pair<int, const char*>{l.from, "m_FromNeuronID"},
                             std::pair<int, const char*>{l.to, "m_ToNeuronID"}}) {
      if (!type_of.count(id)) {
        throw InputError(file, link_pointer(i, field),
                         "expected the id of a neuron of the genome, found " + std::to_string(id));
      }
    }
    const NeuronType target = type_of.at(l.to);
    if (target == NeuronType::input || target == NeuronType::bias) {
      throw InputError(file, link_pointer(i, "m_ToNeuronID"),
                       "expected an output or hidden neuron (a link cannot end at an input)");
    }
    LinkGene out;
    out.innovation = l.innovation;
    out.from = l.from - 1;
    out.to = l.to - 1;
    out.weight = l.weight;
    out.enabled = true;
    out.recurrent = l.recurrent;
    try {
      g.add_link(out);
    } catch (const std::invalid_argument& e) {
      throw InputError(file, link_pointer(i, "m_FromNeuronID"),
                       std::string("expected one link per neuron pair: ") + e.what());
    }
  }
  try {
    g.check();
  } catch (const std::logic_error& e) {
    throw InputError(file, "/", e.what());
  }
  return g;
}

}  // namespace morphodev::neat
