#include <cmath>

#include "morphodev/errors.hpp"
#include "morphodev/neat/population.hpp"

namespace morphodev::neat {
namespace {

/// Finite doubles as numbers, the rest (unset fitness, -infinity) as null.
nlohmann::json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

const nlohmann::json& member(const nlohmann::json& j, const char* key, const std::string& file,
                             const std::string& pointer) {
  if (!j.is_object() || !j.contains(key)) {
    throw InputError(file, pointer, std::string("missing \"") + key + "\"");
  }
  return j[key];
}

long long integer(const nlohmann::json& j, const char* key, const std::string& file,
                  const std::string& pointer, long long lo, long long hi) {
  const nlohmann::json& v = member(j, key, file, pointer);
  if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi) {
    throw InputError(
        file, pointer + "/" + key,
        "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v.get<long long>();
}

double number(const nlohmann::json& v, double if_null, const std::string& file,
              const std::string& pointer) {
  if (v.is_null()) return if_null;
  if (!v.is_number()) throw InputError(file, pointer, "expected a number or null");
  return v.get<double>();
}

}  // namespace

nlohmann::json Population::checkpoint() const {
  nlohmann::json genomes = nlohmann::json::array();
  for (const Genome& g : genomes_) genomes.push_back(g.to_json());
  nlohmann::json fitness = nlohmann::json::array();
  for (double f : fitness_) fitness.push_back(number_or_null(f));
  nlohmann::json species = nlohmann::json::array();
  for (const Species& s : species_) {
    species.push_back({{"id", s.id},
                       {"age", s.age},
                       {"gens_no_improvement", s.gens_no_improvement},
                       {"best_fitness", number_or_null(s.best_fitness)},
                       {"representative", s.representative.to_json()},
                       {"members", s.members}});
  }
  nlohmann::json best = nullptr;
  if (best_ever_generation_ >= 0) {
    best = {{"genome", best_ever_.to_json()},
            {"fitness", best_ever_fitness_},
            {"generation", best_ever_generation_}};
  }
  nlohmann::json out = {{"format", "morphodev-neat-checkpoint"},
          {"version", 1},
          {"parameters", parameters_.to_json()},
          {"num_inputs", num_inputs_},
          {"num_outputs", num_outputs_},
          {"generation", generation_},
          {"evaluations", evaluations_},
          {"compat_threshold", compat_threshold_},
          {"next_species_id", next_species_id_},
          {"rng", rng_.to_json()},
          {"innovations", innovations_.to_json()},
          {"genomes", genomes},
          {"fitness", fitness},
          {"species", species},
          {"best_ever", best}};
  // Only written when it acts, so that checkpoints without it stay as they were.
  if (parameters_.population_stagnation_age > 0) {
    out["population_stagnation"] = population_stagnation_;
  }
  return out;
}

Population Population::restore(const nlohmann::json& j, const std::string& file) {
  if (!j.is_object() || j.value("format", "") != "morphodev-neat-checkpoint") {
    throw InputError(file, "/format", "expected a morphodev-neat-checkpoint object");
  }
  if (integer(j, "version", file, "", 1, 1) != 1) throw InputError(file, "/version", "expected 1");
  Population pop;
  pop.parameters_ =
      NeatParameters::from_json(member(j, "parameters", file, ""), file, "/parameters");
  pop.num_inputs_ = static_cast<int>(integer(j, "num_inputs", file, "", 1, 1 << 20));
  pop.num_outputs_ = static_cast<int>(integer(j, "num_outputs", file, "", 1, 1 << 20));
  pop.generation_ = static_cast<int>(integer(j, "generation", file, "", 0, 1 << 30));
  pop.evaluations_ = integer(j, "evaluations", file, "", 0, 1LL << 60);
  pop.next_species_id_ = static_cast<int>(integer(j, "next_species_id", file, "", 0, 1 << 30));
  pop.compat_threshold_ = number(member(j, "compat_threshold", file, ""),
                                 pop.parameters_.compat_threshold, file, "/compat_threshold");
  pop.rng_ = Rng::from_json(member(j, "rng", file, ""), file, "/rng");
  pop.innovations_ =
      InnovationDatabase::from_json(member(j, "innovations", file, ""), file, "/innovations");
  const auto& genomes = member(j, "genomes", file, "");
  const auto& fitness = member(j, "fitness", file, "");
  if (!genomes.is_array() || !fitness.is_array() || genomes.size() != fitness.size() ||
      genomes.size() != static_cast<std::size_t>(pop.parameters_.population_size)) {
    throw InputError(file, "/genomes",
                     "expected arrays genomes and fitness of population_size entries");
  }
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    const std::string where = "/genomes/" + std::to_string(i);
    pop.genomes_.push_back(Genome::from_json(genomes[i], file, where));
    if (pop.genomes_.back().num_inputs() != pop.num_inputs_ ||
        pop.genomes_.back().num_outputs() != pop.num_outputs_) {
      throw InputError(file, where, "expected num_inputs inputs and num_outputs outputs");
    }
    pop.fitness_.push_back(number(fitness[i], std::numeric_limits<double>::quiet_NaN(), file,
                                  "/fitness/" + std::to_string(i)));
  }
  const auto& species = member(j, "species", file, "");
  if (!species.is_array()) throw InputError(file, "/species", "expected an array");
  std::vector<bool> assigned(pop.genomes_.size(), false);
  for (std::size_t k = 0; k < species.size(); ++k) {
    const std::string where = "/species/" + std::to_string(k);
    const auto& sj = species[k];
    Species s;
    s.id = static_cast<int>(integer(sj, "id", file, where, 0, pop.next_species_id_ - 1));
    s.age = static_cast<int>(integer(sj, "age", file, where, 0, 1 << 30));
    s.gens_no_improvement =
        static_cast<int>(integer(sj, "gens_no_improvement", file, where, 0, 1 << 30));
    s.best_fitness =
        number(member(sj, "best_fitness", file, where), -std::numeric_limits<double>::infinity(),
               file, where + "/best_fitness");
    s.representative = Genome::from_json(member(sj, "representative", file, where), file,
                                         where + "/representative");
    const auto& members = member(sj, "members", file, where);
    if (!members.is_array() || members.empty()) {
      throw InputError(file, where + "/members", "expected a non-empty array of genome indices");
    }
    for (std::size_t m = 0; m < members.size(); ++m) {
      if (!members[m].is_number_unsigned() || members[m].get<std::size_t>() >= assigned.size() ||
          assigned[members[m].get<std::size_t>()]) {
        throw InputError(file, where + "/members/" + std::to_string(m),
                         "expected the index of a genome in no other species");
      }
      assigned[members[m].get<std::size_t>()] = true;
      s.members.push_back(members[m].get<std::size_t>());
    }
    pop.species_.push_back(std::move(s));
  }
  for (std::size_t i = 0; i < assigned.size(); ++i) {
    if (!assigned[i])
      throw InputError(file, "/species", "genome " + std::to_string(i) + " has no species");
  }
  const auto& best = member(j, "best_ever", file, "");
  if (!best.is_null()) {
    pop.best_ever_ =
        Genome::from_json(member(best, "genome", file, "/best_ever"), file, "/best_ever/genome");
    pop.best_ever_fitness_ =
        number(member(best, "fitness", file, "/best_ever"), 0.0, file, "/best_ever/fitness");
    pop.best_ever_generation_ =
        static_cast<int>(integer(best, "generation", file, "/best_ever", 0, 1 << 30));
  }
  if (j.contains("population_stagnation")) {
    pop.population_stagnation_ =
        static_cast<int>(integer(j, "population_stagnation", file, "", 0, 1 << 30));
  }
  return pop;
}

}  // namespace morphodev::neat
