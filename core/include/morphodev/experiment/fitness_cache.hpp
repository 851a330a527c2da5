#pragma once

/// @file
/// Exact reuse of evaluation results within a run. An evaluation is a deterministic function of
/// the network's phenotype, the morphology and the experiment's physics, controller, evaluation
/// and fitness settings, so a genome whose phenotype was evaluated on the same body before gets
/// the same result bit for bit. Elites (species champions copied unchanged) and children that
/// inherit a parent's phenotype are the usual hits.

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "morphodev/development.hpp"
#include "morphodev/experiment/evaluator.hpp"
#include "morphodev/neat/genome.hpp"

namespace morphodev {

/// What an evaluation depends on besides the experiment's fixed settings: the morphology and
/// the network's phenotype, as bytes, with their hash.
struct EvaluationKey {
  /// Morphology parameters (name and value) followed by neat::Network::phenotype().
  std::string bytes;
  /// A 64-bit hash of bytes (FNV-1a).
  std::uint64_t hash = 0;
  /// Byte-wise equality (the hash is derived).
  bool operator==(const EvaluationKey& o) const { return bytes == o.bytes; }
};

/// The key of evaluating `genome` on the body given by `morphology`, with the network built as
/// the evaluator builds it (`neuron_bias`: NeatParameters::neuron_bias_in_activation).
EvaluationKey evaluation_key(const MorphologyParameters& morphology, const neat::Genome& genome,
                             bool neuron_bias = true);

/// A 64-bit FNV-1a hash of the evaluation context: everything an evaluation depends on that is
/// fixed for an experiment (the robot file's text; robot, physics, development, fitness,
/// controller and evaluation settings, plugin and morphodev versions from the resolved
/// experiment as JSON).
std::uint64_t evaluation_context_hash(const nlohmann::json& resolved_experiment,
                                      const std::string& robot_text);

/// Results of one run's recent evaluations, keyed by EvaluationKey. It keeps the entries found
/// or added during the latest generation (begin_generation() drops the rest), so it holds at
/// most two populations' worth of entries and a checkpoint stays small; older phenotypes
/// almost never come back (a lineage that survives unchanged is in every generation).
class FitnessCache {
 public:
  /// An empty cache for evaluations in the given context.
  explicit FitnessCache(std::uint64_t context = 0) : context_(context) {}

  /// The result stored for `key`, or nullptr. A hit compares the key's bytes, not only its hash,
  /// and marks the entry as used in the current generation.
  const EvaluationResult* find(const EvaluationKey& key);
  /// Stores a result for `key` (used in the current generation).
  void insert(const EvaluationKey& key, const EvaluationResult& result);
  /// Starts a generation: entries neither found nor inserted since the previous call are dropped.
  void begin_generation();
  /// Entries held.
  std::size_t size() const { return entries_.size(); }
  /// The context this cache's results belong to.
  std::uint64_t context() const { return context_; }

  /// The entries as JSON (context, and per entry the key bytes in hex, fitness, sane, steps).
  nlohmann::json to_json() const;
  /// A cache saved by to_json(). Entries of another context are not restored (the cache is
  /// empty then), since they would be results of other settings.
  /// @throws morphodev::InputError naming `file` and the JSON pointer on malformed data.
  static FitnessCache from_json(const nlohmann::json& j, std::uint64_t context,
                                const std::string& file = "", const std::string& pointer = "");

 private:
  struct Entry {
    EvaluationKey key;
    EvaluationResult result;
    bool used = true;
  };
  std::uint64_t context_ = 0;
  std::vector<Entry> entries_;
  std::unordered_multimap<std::uint64_t, std::size_t> index_;
  void rebuild_index();
};

/// Evaluates a generation's genomes on one robot, in parallel (TBB), using and filling `cache`
/// when it is not nullptr: a genome whose key is in the cache, or equals an earlier genome's of
/// the same generation, is not simulated again. `reused` receives the number of genomes not
/// simulated. The results are those of evaluating every genome, whatever the thread count.
std::vector<EvaluationResult> evaluate_generation(const Evaluator& evaluator,
                                                  const std::vector<neat::Genome>& genomes,
                                                  const MorphologyParameters& morphology,
                                                  const RobotInstance& robot,
                                                  FitnessCache* cache, int& reused);

}  // namespace morphodev
