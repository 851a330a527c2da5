#include "morphodev/experiment/fitness_cache.hpp"

#include <optional>

#include <tbb/blocked_range.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "morphodev/errors.hpp"
#include "morphodev/io/number_text.hpp"
#include "morphodev/parallel_for.hpp"

namespace morphodev {
namespace {

std::uint64_t fnv1a(const std::string& bytes, std::uint64_t hash = 0xcbf29ce484222325ull) {
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

std::string to_hex(const std::string& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string hex;
  hex.reserve(bytes.size() * 2);
  for (unsigned char c : bytes) {
    hex += digits[c >> 4];
    hex += digits[c & 15];
  }
  return hex;
}

bool from_hex(const std::string& hex, std::string& bytes) {
  if (hex.size() % 2 != 0) return false;
  auto value = [](char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
  };
  bytes.clear();
  for (std::size_t i = 0; i < hex.size(); i += 2) {
    const int high = value(hex[i]);
    const int low = value(hex[i + 1]);
    if (high < 0 || low < 0) return false;
    bytes += static_cast<char>(high * 16 + low);
  }
  return true;
}

/// parallel_for over [0, n) for one generation of one run. Isolated: a thread waiting for the
/// loop only helps this loop (never starts another run on its stack), and a failure in
/// another run cannot cancel it half-way.
template <typename Body>
void for_each_index(std::size_t n, const Body& body) {
  tbb::this_task_arena::isolate([&] {
    tbb::task_group_context context(tbb::task_group_context::isolated);
    threads::parallel_for(
        tbb::blocked_range<std::size_t>(0, n),
        [&](const tbb::blocked_range<std::size_t>& r) {
          for (std::size_t i = r.begin(); i != r.end(); ++i) body(i);
        },
        context);
  });
}

}  // namespace

EvaluationKey evaluation_key(const MorphologyParameters& morphology,
                             const std::vector<double>& targets) {
  EvaluationKey key;
  key.bytes.reserve(morphology.size() * 24 + 1 + targets.size() * sizeof(double));
  for (const auto& [name, value] : morphology) {
    key.bytes += name;
    key.bytes += '\0';
    key.bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  key.bytes += '\0';
  key.bytes.append(reinterpret_cast<const char*>(targets.data()), targets.size() * sizeof(double));
  key.hash = fnv1a(key.bytes);
  return key;
}

std::uint64_t evaluation_context_hash(const nlohmann::json& resolved, const std::string& robot_text) {
  nlohmann::json context;
  for (const char* part : {"robot", "physics", "development", "fitness", "controller",
                           "evaluation", "morphodev_version"}) {
    if (resolved.contains(part)) context[part] = resolved[part];
  }
  context["cache_key"] = "morphology, control targets";  // what EvaluationKey holds
  return fnv1a(robot_text, fnv1a(context.dump()));
}

FitnessCache::FitnessCache(std::uint64_t context, int generations_kept)
    : context_(context), generations_kept_(generations_kept < 1 ? 1 : generations_kept) {}

const EvaluationResult* FitnessCache::find(const EvaluationKey& key) {
  const auto range = index_.equal_range(key.hash);
  for (auto it = range.first; it != range.second; ++it) {
    Entry& entry = entries_[it->second];
    if (entry.key == key) {
      entry.idle = 0;
      return &entry.result;
    }
  }
  return nullptr;
}

void FitnessCache::insert(const EvaluationKey& key, const EvaluationResult& result) {
  if (find(key) != nullptr) return;
  index_.emplace(key.hash, entries_.size());
  entries_.push_back(Entry{key, result, 0});
}

void FitnessCache::begin_generation() {
  std::vector<Entry> kept;
  for (Entry& entry : entries_) {
    if (++entry.idle > generations_kept_) continue;
    kept.push_back(std::move(entry));
  }
  entries_ = std::move(kept);
  rebuild_index();
}

void FitnessCache::rebuild_index() {
  index_.clear();
  for (std::size_t i = 0; i < entries_.size(); ++i) index_.emplace(entries_[i].key.hash, i);
}

nlohmann::json FitnessCache::to_json() const {
  nlohmann::json entries = nlohmann::json::array();
  for (const Entry& entry : entries_) {
    entries.push_back({{"key", to_hex(entry.key.bytes)},
                       {"fitness", format_double(entry.result.fitness)},
                       {"sane", entry.result.sane},
                       {"physics_steps", entry.result.physics_steps},
                       {"idle", entry.idle}});
  }
  return {{"context", std::to_string(context_)}, {"entries", entries}};
}

FitnessCache FitnessCache::from_json(const nlohmann::json& j, std::uint64_t context,
                                     const std::string& file, const std::string& pointer,
                                     int generations_kept) {
  FitnessCache cache(context, generations_kept);
  if (!j.is_object() || !j.contains("context") || !j["context"].is_string() ||
      !j.contains("entries") || !j["entries"].is_array()) {
    throw InputError(file, pointer, "expected an object with \"context\" and \"entries\"");
  }
  if (j["context"].get<std::string>() != std::to_string(context)) return cache;
  const nlohmann::json& entries = j["entries"];
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const nlohmann::json& e = entries[i];
    const std::string at = pointer + "/entries/" + std::to_string(i);
    Entry entry;
    try {
      if (!from_hex(e.at("key").get<std::string>(), entry.key.bytes)) {
        throw InputError(file, at + "/key", "expected an even number of hex digits");
      }
      entry.result.fitness = std::stod(e.at("fitness").get<std::string>());
      entry.result.sane = e.at("sane").get<bool>();
      entry.result.physics_steps = e.at("physics_steps").get<std::int64_t>();
      entry.idle = e.at("idle").get<int>();
    } catch (const InputError&) {
      throw;
    } catch (const std::exception&) {
      throw InputError(file, at,
                       "expected key (hex), fitness (number text), sane, physics_steps, idle");
    }
    entry.key.hash = fnv1a(entry.key.bytes);
    cache.entries_.push_back(std::move(entry));
  }
  cache.rebuild_index();
  return cache;
}

std::vector<EvaluationResult> evaluate_generation(const Evaluator& evaluator,
                                                  const std::vector<neat::Genome>& genomes,
                                                  const MorphologyParameters& morphology,
                                                  const RobotInstance& robot,
                                                  FitnessCache* cache, int& reused) {
  const std::size_t n = genomes.size();
  std::vector<EvaluationResult> results(n);
  reused = 0;
  if (cache == nullptr) {
    for_each_index(n, [&](std::size_t i) {
      results[i] = evaluator.evaluate_guarded(genomes[i], robot);
    });
    return results;
  }
  cache->begin_generation();
  std::vector<std::optional<EvaluationKey>> keys(n);
  for_each_index(n, [&](std::size_t i) {
    try {
      keys[i] = evaluation_key(morphology, evaluator.control_targets(genomes[i], robot));
    } catch (const std::exception&) {
      // No key: simulated, so that evaluate_guarded() records the failure.
    }
  });
  // source[i]: the genome whose simulation gives i's result (i itself when simulated).
  std::vector<std::size_t> source(n);
  std::vector<bool> cached(n, false);
  std::vector<std::size_t> simulate;
  for (std::size_t i = 0; i < n; ++i) {
    source[i] = i;
    if (!keys[i]) {
      simulate.push_back(i);
      continue;
    }
    if (const EvaluationResult* hit = cache->find(*keys[i])) {
      results[i] = *hit;
      cached[i] = true;
      ++reused;
      continue;
    }
    for (std::size_t s : simulate) {
      if (keys[s] && *keys[s] == *keys[i]) {
        source[i] = s;
        break;
      }
    }
    if (source[i] == i) {
      simulate.push_back(i);
    } else {
      ++reused;
    }
  }
  for_each_index(simulate.size(), [&](std::size_t k) {
    const std::size_t i = simulate[k];
    results[i] = evaluator.evaluate_guarded(genomes[i], robot);
  });
  for (std::size_t i = 0; i < n; ++i) {
    if (cached[i]) continue;
    results[i] = results[source[i]];
    if (source[i] == i && keys[i]) cache->insert(*keys[i], results[i]);
  }
  return results;
}

}  // namespace morphodev
