#pragma once

/// @file
/// The innovation database shared by a population: the same structural change (a link between
/// the same two neurons, a split of the same link) gets the same number in every genome.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace morphodev::neat {

/// Innovation numbers of links and ids of split neurons, kept (with innovations_forever) for
/// the whole run. Ordered maps only: nothing here depends on hash order.
class InnovationDatabase {
 public:
  /// An empty database; new hidden neurons get ids from first_hidden_id on.
  explicit InnovationDatabase(int first_hidden_id = 0);
  /// The innovation number of link from -> to: the recorded one, or a new one (recorded).
  /// Recurrent links of parallel_recurrent_links are recorded apart (recurrent = true).
  int link_innovation(int from, int to, bool recurrent = false);
  /// The id of the neuron made by splitting link from -> to: the first recorded one for which
  /// taken(id) is false, or a new one (recorded).
  int split_neuron(int from, int to, const std::function<bool(int)>& taken);
  /// Forgets the recorded innovations but keeps counting (for innovations_forever = false).
  void clear();
  /// The weight the first link from -> to (recorded apart if recurrent) added in this
  /// generation drew, if one was.
  std::optional<double> generation_link_weight(int from, int to, bool recurrent = false) const;
  /// Records the weight of a link from -> to added in this generation (the first one counts).
  void record_generation_link_weight(int from, int to, bool recurrent, double weight);
  /// Forgets the generation's link weights. They are not part of checkpoints or equality:
  /// reproduction starts with this call, and a checkpoint is written between generations.
  void start_generation() { link_weights_.clear(); }
  /// The next new innovation number.
  int next_innovation() const { return next_innovation_; }
  /// The next new hidden neuron id.
  int next_neuron_id() const { return next_neuron_id_; }
  /// Recorded link innovations.
  std::size_t num_links() const { return links_.size() + recurrent_links_.size(); }
  /// The database as JSON (for checkpoints).
  nlohmann::json to_json() const;
  /// A database from to_json()'s output. @throws morphodev::InputError on malformed data.
  static InnovationDatabase from_json(const nlohmann::json& j, const std::string& file = "",
                                      const std::string& pointer = "");
  /// Equality of contents and counters.
  bool operator==(const InnovationDatabase& o) const {
    return next_innovation_ == o.next_innovation_ && next_neuron_id_ == o.next_neuron_id_ &&
           links_ == o.links_ && recurrent_links_ == o.recurrent_links_ && splits_ == o.splits_;
  }

 private:
  int next_innovation_ = 0;
  int next_neuron_id_ = 0;
  std::map<std::pair<int, int>, int> links_;
  std::map<std::pair<int, int>, int> recurrent_links_;  // parallel_recurrent_links only
  std::map<std::pair<int, int>, std::vector<int>> splits_;
  std::map<std::tuple<int, int, bool>, double> link_weights_;
};

}  // namespace morphodev::neat
