#pragma once

/// @file
/// Pieces shared by the experiment and suite loaders (internal).

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "morphodev/errors.hpp"
#include "morphodev/experiment/config.hpp"

namespace morphodev::detail {

/// Resolves an experiment document, appending every problem instead of throwing. `file` names
/// the document in messages and anchors its relative paths. The config is meaningful only when
/// no problem was added.
ExperimentConfig parse_experiment_into(const nlohmann::json& document,
                                       const std::filesystem::path& file,
                                       const PluginRegistry& plugins,
                                       std::vector<Problem>* problems);

/// Moves problems reported against `merged_file` to where their value came from: into
/// `patch_file` at patch_prefix + pointer when the patch sets (a prefix of) the pointer, else
/// into `base_file` at base_prefix + pointer. Other problems are kept as they are.
void attribute_problems(std::vector<Problem>* problems, const std::string& merged_file,
                        const nlohmann::json& patch, const std::string& patch_file,
                        const std::string& patch_prefix, const std::string& base_file,
                        const std::string& base_prefix);

/// Problems without exact duplicates, order kept.
std::vector<Problem> unique_problems(const std::vector<Problem>& problems);

}  // namespace morphodev::detail

namespace morphodev::detail {

/// Every problem of a suite document.
std::vector<Problem> check_suite(const nlohmann::json& document, const std::filesystem::path& file,
                                 const PluginRegistry& plugins);

}  // namespace morphodev::detail
