#include "morphodev/neat/innovation_database.hpp"

#include "morphodev/errors.hpp"

namespace morphodev::neat {

InnovationDatabase::InnovationDatabase(int first_hidden_id) : next_neuron_id_(first_hidden_id) {}

int InnovationDatabase::link_innovation(int from, int to, bool recurrent) {
  auto& links = recurrent ? recurrent_links_ : links_;
  const auto key = std::make_pair(from, to);
  auto it = links.find(key);
  if (it != links.end()) return it->second;
  links.emplace(key, next_innovation_);
  return next_innovation_++;
}

int InnovationDatabase::split_neuron(int from, int to, const std::function<bool(int)>& taken) {
  std::vector<int>& ids = splits_[std::make_pair(from, to)];
  for (int id : ids) {
    if (!taken(id)) return id;
  }
  ids.push_back(next_neuron_id_);
  return next_neuron_id_++;
}

std::optional<double> InnovationDatabase::generation_link_weight(int from, int to,
                                                                 bool recurrent) const {
  auto it = link_weights_.find(std::make_tuple(from, to, recurrent));
  if (it == link_weights_.end()) return std::nullopt;
  return it->second;
}

void InnovationDatabase::record_generation_link_weight(int from, int to, bool recurrent,
                                                        double weight) {
  link_weights_.emplace(std::make_tuple(from, to, recurrent), weight);
}

void InnovationDatabase::clear() {
  links_.clear();
  recurrent_links_.clear();
  splits_.clear();
}

nlohmann::json InnovationDatabase::to_json() const {
  auto list = [](const std::map<std::pair<int, int>, int>& m) {
    nlohmann::json links = nlohmann::json::array();
    for (const auto& [key, innovation] : m) links.push_back({key.first, key.second, innovation});
    return links;
  };
  nlohmann::json splits = nlohmann::json::array();
  for (const auto& [key, ids] : splits_) splits.push_back({key.first, key.second, ids});
  nlohmann::json j = {{"next_innovation", next_innovation_},
                      {"next_neuron_id", next_neuron_id_},
                      {"links", list(links_)},
                      {"splits", splits}};
  if (!recurrent_links_.empty()) j["recurrent_links"] = list(recurrent_links_);
  return j;
}

InnovationDatabase InnovationDatabase::from_json(const nlohmann::json& j, const std::string& file,
                                                 const std::string& pointer) {
  auto integer = [&](const nlohmann::json& v, const std::string& where) {
    if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 2147483647LL) {
      throw InputError(file, where, "expected a non-negative integer");
    }
    return v.get<int>();
  };
  if (!j.is_object()) throw InputError(file, pointer, "expected an innovation database object");
  for (const char* key : {"next_innovation", "next_neuron_id", "links", "splits"}) {
    if (!j.contains(key)) throw InputError(file, pointer, std::string("missing \"") + key + "\"");
  }
  InnovationDatabase db;
  db.next_innovation_ = integer(j["next_innovation"], pointer + "/next_innovation");
  db.next_neuron_id_ = integer(j["next_neuron_id"], pointer + "/next_neuron_id");
  auto read_links = [&](const char* key, std::map<std::pair<int, int>, int>& into) {
    const auto& links = j[key];
    const std::string at = pointer + "/" + key;
    if (!links.is_array()) throw InputError(file, at, "expected an array");
    for (std::size_t i = 0; i < links.size(); ++i) {
      const std::string where = at + "/" + std::to_string(i);
      if (!links[i].is_array() || links[i].size() != 3) {
        throw InputError(file, where, "expected [from, to, innovation]");
      }
      const int innovation = integer(links[i][2], where + "/2");
      if (innovation >= db.next_innovation_) {
        throw InputError(file, where + "/2", "expected an innovation below next_innovation");
      }
      into[{integer(links[i][0], where + "/0"), integer(links[i][1], where + "/1")}] = innovation;
    }
  };
  read_links("links", db.links_);
  if (j.contains("recurrent_links")) read_links("recurrent_links", db.recurrent_links_);
  const auto& splits = j["splits"];
  if (!splits.is_array()) throw InputError(file, pointer + "/splits", "expected an array");
  for (std::size_t i = 0; i < splits.size(); ++i) {
    const std::string where = pointer + "/splits/" + std::to_string(i);
    if (!splits[i].is_array() || splits[i].size() != 3 || !splits[i][2].is_array()) {
      throw InputError(file, where, "expected [from, to, [neuron ids]]");
    }
    std::vector<int> ids;
    for (std::size_t k = 0; k < splits[i][2].size(); ++k) {
      const int id = integer(splits[i][2][k], where + "/2/" + std::to_string(k));
      if (id >= db.next_neuron_id_) {
        throw InputError(file, where + "/2/" + std::to_string(k),
                         "expected a neuron id below next_neuron_id");
      }
      ids.push_back(id);
    }
    db.splits_[{integer(splits[i][0], where + "/0"), integer(splits[i][1], where + "/1")}] = ids;
  }
  return db;
}

}  // namespace morphodev::neat
