#pragma once

/// @file
/// Exact reuse of evaluation results within a run. The controller is open-loop, so an
/// evaluation is a deterministic function of the joint targets the network sets at every control
/// step (Evaluator::control_targets), the morphology and the experiment's physics, controller,
/// evaluation and fitness settings: a genome whose targets were simulated on the same body
/// before gets the same result bit for bit. Elites (species champions copied unchanged) and
/// children that inherit a parent's phenotype are the usual hits; so are children whose
/// mutations do not reach the outputs (a gene on a path longer than the network's activations
/// per control step) and lineages that come back to earlier targets.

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
/// the joint targets of every control step, as bytes, with their hash.
struct EvaluationKey {
  /// Morphology parameters (name and value) followed by the targets' bytes.
  std::string bytes;
  /// A 64-bit hash of bytes (FNV-1a).
  std::uint64_t hash = 0;
  /// Byte-wise equality (the hash is derived).
  bool operator==(const EvaluationKey& o) const { return bytes == o.bytes; }
};

/// The key of simulating `targets` (Evaluator::control_targets) on the body given by
/// `morphology`.
EvaluationKey evaluation_key(const MorphologyParameters& morphology,
                             const std::vector<double>& targets);

/// A 64-bit FNV-1a hash of the evaluation context: everything an evaluation depends on that is
/// fixed for an experiment (the robot file's text; robot, physics, development, fitness,
/// controller and evaluation settings, plugin and morphodev versions from the resolved
/// experiment as JSON).
std::uint64_t evaluation_context_hash(const nlohmann::json& resolved_experiment,
                                      const std::string& robot_text);

/// Results of one run's recent evaluations, keyed by EvaluationKey. It keeps the entries found
/// or added during the latest `generations_kept` generations (begin_generation() drops the
/// rest), so it holds a few populations' worth of entries and its checkpoint text is bounded.
class FitnessCache {
 public:
  /// How many generations an entry is kept after it was last found or added, by default. In a
  /// NoDev run of the study, 20 simulate 6 % fewer genomes than 5 and 10 % fewer than 1, with a
  /// 1.8 MB checkpoint; 50 save 2 % more for twice the checkpoint (docs/performance.md).
  static constexpr int kGenerationsKept = 20;

  /// An empty cache for evaluations in the given context, keeping entries used in the latest
  /// `generations_kept` (at least 1) generations.
  explicit FitnessCache(std::uint64_t context = 0, int generations_kept = kGenerationsKept);

  /// The result stored for `key`, or nullptr. A hit compares the key's bytes, not only its hash,
  /// and marks the entry as used in the current generation.
  const EvaluationResult* find(const EvaluationKey& key);
  /// Stores a result for `key` (used in the current generation).
  void insert(const EvaluationKey& key, const EvaluationResult& result);
  /// Starts a generation: entries neither found nor inserted during the latest
  /// `generations_kept` generations are dropped.
  void begin_generation();
  /// Entries held.
  std::size_t size() const { return entries_.size(); }
  /// The context this cache's results belong to.
  std::uint64_t context() const { return context_; }

  /// The entries as JSON (context, and per entry the key bytes in hex, fitness, sane, steps and
  /// the generations since it was last used).
  nlohmann::json to_json() const;
  /// A cache saved by to_json(). Entries of another context are not restored (the cache is
  /// empty then), since they would be results of other settings.
  /// @throws morphodev::InputError naming `file` and the JSON pointer on malformed data.
  static FitnessCache from_json(const nlohmann::json& j, std::uint64_t context,
                                const std::string& file = "", const std::string& pointer = "",
                                int generations_kept = kGenerationsKept);

 private:
  struct Entry {
    EvaluationKey key;
    EvaluationResult result;
    int idle = 0;  // generations begun since it was last found or added
  };
  std::uint64_t context_ = 0;
  int generations_kept_ = kGenerationsKept;
  std::vector<Entry> entries_;
  std::unordered_multimap<std::uint64_t, std::size_t> index_;
  void rebuild_index();
};

/// Evaluates a generation's genomes on one robot, in parallel (TBB), using and filling `cache`
/// when it is not nullptr: a genome whose key is in the cache, or equals an earlier genome's of
/// the same generation, is not simulated again (a genome whose targets cannot be computed is
/// simulated, and its failure recorded, as without the cache). `reused` receives the number of genomes not
/// simulated. The results are those of evaluating every genome, whatever the thread count.
std::vector<EvaluationResult> evaluate_generation(const Evaluator& evaluator,
                                                  const std::vector<neat::Genome>& genomes,
                                                  const MorphologyParameters& morphology,
                                                  const RobotInstance& robot,
                                                  FitnessCache* cache, int& reused);

}  // namespace morphodev
