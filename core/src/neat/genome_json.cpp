#include <set>
#include <stdexcept>

#include "morphodev/errors.hpp"
#include "morphodev/neat/genome.hpp"

namespace morphodev::neat {
namespace {

NeuronType type_from_name(const std::string& name) {
  for (NeuronType t :
       {NeuronType::input, NeuronType::bias, NeuronType::hidden, NeuronType::output}) {
    if (name == neuron_type_name(t)) return t;
  }
  throw std::invalid_argument(name);
}

/// Reads fields of one JSON object, rejecting unknown keys.
class Fields {
 public:
  Fields(const nlohmann::json& j, const std::string& file, std::string pointer,
         std::set<std::string> allowed)
      : j_(j), file_(file), pointer_(std::move(pointer)) {
    if (!j.is_object()) throw InputError(file_, pointer_, "expected an object");
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!allowed.count(it.key())) {
        throw InputError(file_, pointer_ + "/" + it.key(), "unknown key");
      }
    }
  }
  const nlohmann::json* get(const char* key, bool required) const {
    auto it = j_.find(key);
    if (it == j_.end()) {
      if (required) throw InputError(file_, pointer_, std::string("missing \"") + key + "\"");
      return nullptr;
    }
    return &*it;
  }
  int integer(const char* key) const {
    const nlohmann::json& v = *get(key, true);
    if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 2147483647LL) {
      throw InputError(file_, where(key), "expected a non-negative integer");
    }
    return v.get<int>();
  }
  double number(const char* key, double fallback) const {
    const nlohmann::json* v = get(key, false);
    if (!v) return fallback;
    if (!v->is_number()) throw InputError(file_, where(key), "expected a number");
    return v->get<double>();
  }
  bool boolean(const char* key, bool fallback) const {
    const nlohmann::json* v = get(key, false);
    if (!v) return fallback;
    if (!v->is_boolean()) throw InputError(file_, where(key), "expected true or false");
    return v->get<bool>();
  }
  std::string text(const char* key, bool required, const std::string& fallback) const {
    const nlohmann::json* v = get(key, required);
    if (!v) return fallback;
    if (!v->is_string()) throw InputError(file_, where(key), "expected a string");
    return v->get<std::string>();
  }
  std::string where(const char* key) const { return pointer_ + "/" + key; }

 private:
  const nlohmann::json& j_;
  const std::string& file_;
  std::string pointer_;
};

}  // namespace

nlohmann::json Genome::to_json() const {
  nlohmann::json neurons = nlohmann::json::array();
  for (const NeuronGene& n : neurons_) {
    nlohmann::json j = {{"id", n.id}, {"type", neuron_type_name(n.type)}};
    if (n.type == NeuronType::hidden || n.type == NeuronType::output) {
      j["bias"] = n.bias;
      j["activation"] = activation_name(n.activation);
      j["slope"] = n.slope;
    }
    neurons.push_back(std::move(j));
  }
  nlohmann::json links = nlohmann::json::array();
  for (const LinkGene& l : links_) {
    nlohmann::json j = {
        {"innovation", l.innovation}, {"from", l.from},       {"to", l.to},
        {"weight", l.weight},         {"enabled", l.enabled}, {"recurrent", l.recurrent}};
    if (l.mutation_num) j["mutation_num"] = *l.mutation_num;
    links.push_back(std::move(j));
  }
  return {{"format", "morphodev-genome"}, {"version", 1}, {"neurons", neurons}, {"links", links}};
}

Genome Genome::from_json(const nlohmann::json& j, const std::string& file,
                         const std::string& pointer) {
  if (!j.is_object()) throw InputError(file, pointer, "expected a genome object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& key = it.key();
    if (key != "$schema" && key != "format" && key != "version" && key != "neurons" &&
        key != "links") {
      throw InputError(file, pointer + "/" + key, "unknown key in a genome");
    }
  }
  for (const char* key : {"neurons", "links"}) {
    if (!j.contains(key) || !j[key].is_array()) {
      throw InputError(file, pointer + "/" + key, "expected an array");
    }
  }
  if (j.contains("format") && j["format"] != "morphodev-genome") {
    throw InputError(file, pointer + "/format", "expected \"morphodev-genome\"");
  }
  if (j.contains("version") && j["version"] != 1) {
    throw InputError(file, pointer + "/version", "expected 1");
  }
  Genome g;
  const auto& neurons = j["neurons"];
  for (std::size_t i = 0; i < neurons.size(); ++i) {
    const std::string where = pointer + "/neurons/" + std::to_string(i);
    Fields f(neurons[i], file, where, {"id", "type", "bias", "activation", "slope"});
    NeuronGene n;
    n.id = f.integer("id");
    const std::string type = f.text("type", true, "");
    try {
      n.type = type_from_name(type);
    } catch (const std::invalid_argument&) {
      throw InputError(file, where + "/type", "expected input, bias, hidden or output");
    }
    const bool computes = n.type == NeuronType::hidden || n.type == NeuronType::output;
    if (computes) {
      n.bias = f.number("bias", 0.0);
      n.slope = f.number("slope", 1.0);
      const std::string act = f.text("activation", false, "unsigned_sigmoid");
      try {
        n.activation = activation_from_name(act);
      } catch (const std::invalid_argument&) {
        throw InputError(file, where + "/activation", "expected a known activation function");
      }
    } else {
      n.activation = Activation::linear;
    }
    if (!g.neurons_.empty() && g.neurons_.back().id >= n.id) {
      throw InputError(file, where + "/id", "expected neuron ids in strictly increasing order");
    }
    g.neurons_.push_back(n);
  }
  const auto& links = j["links"];
  for (std::size_t i = 0; i < links.size(); ++i) {
    const std::string where = pointer + "/links/" + std::to_string(i);
    Fields f(links[i], file, where,
             {"innovation", "from", "to", "weight", "enabled", "recurrent", "mutation_num"});
    LinkGene l;
    l.innovation = f.integer("innovation");
    l.from = f.integer("from");
    l.to = f.integer("to");
    if (!f.get("weight", true)->is_number()) {
      throw InputError(file, where + "/weight", "expected a number");
    }
    l.weight = f.number("weight", 0.0);
    l.enabled = f.boolean("enabled", true);
    l.recurrent = f.boolean("recurrent", false);
    if (f.get("mutation_num", false)) l.mutation_num = f.number("mutation_num", 0.0);
    if (!g.links_.empty() && g.links_.back().innovation >= l.innovation) {
      throw InputError(file, where + "/innovation",
                       "expected innovations in strictly increasing order");
    }
    g.links_.push_back(l);
  }
  try {
    g.check();
  } catch (const std::logic_error& e) {
    throw InputError(file, pointer, e.what());
  }
  return g;
}

}  // namespace morphodev::neat
